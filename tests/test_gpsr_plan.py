"""GPSR manipulation commands planned in the arena (a CI sample; the bench runs 500)."""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.kb.world import load_world
from kejia.workbench.bench import gpsr_plan

ROOT = Path(__file__).resolve().parent.parent
GPSR = ROOT.parent / "shared" / "gpsr"
ARENA = ROOT / "examples" / "gpsr_arena"


def test_the_check_fails_when_the_object_ends_elsewhere(transformer):
    item = {"command": "Put the coke on the desk", "values": {"object": ["coke"],
                                                             "placement": ["desk"]}}
    assert gpsr_plan.check(item, transformer, load_world(ARENA)) is None
    wrong = {**item, "values": {"object": ["coke"], "placement": ["sink"]}}
    assert gpsr_plan.check(wrong, transformer, load_world(ARENA)) == "coke not on sink"


def test_delivery_to_a_named_person_at_a_beacon(transformer):
    item = {"command": "Grasp the cereal from the dining table and deliver it to Mary at the bed",
            "values": {"object": ["cereal"], "name": ["Mary"], "beacon": ["bed"]}}
    assert gpsr_plan.check(item, transformer, load_world(ARENA)) is None


@pytest.mark.skipif(not (GPSR / "gpsr_gen.py").is_file(), reason="../shared/gpsr not present")
def test_a_sample_of_generated_manipulation_commands(transformer, monkeypatch):
    monkeypatch.chdir(ROOT)
    result = gpsr_plan.run(GPSR, transformer, seeds=(11,), n=24)
    assert result["manipulation"] >= 4 and result["failures"] == []
