"""RoboCup@home GPSR Category I commands transform into goal programs (a CI sample;
`kejia bench gpsr` measures the full 500)."""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.workbench.bench.suites import bench_gpsr, gpsr_commands

GPSR = Path(__file__).resolve().parent.parent.parent / "shared" / "gpsr"


@pytest.mark.skipif(not (GPSR / "gpsr_gen.py").is_file(), reason="../shared/gpsr not present")
def test_a_seed_of_category_one_commands_all_transform(transformer):
    commands = gpsr_commands(GPSR, seeds=(7,), n=100)
    assert len(commands) == 100
    result = bench_gpsr(transformer, commands)
    assert result["failures"] == []


@pytest.mark.skipif(not (GPSR / "gpsr_gen.py").is_file(), reason="../shared/gpsr not present")
def test_category_two_and_three_mostly_transform_and_failures_are_grouped(transformer):
    from kejia.workbench.bench.suites import failure_groups

    two = bench_gpsr(transformer, gpsr_commands(GPSR, "category2", seeds=(7,), n=100))
    three = bench_gpsr(transformer, gpsr_commands(GPSR, "category3", seeds=(7,), n=100))
    assert two["share"] >= 0.95
    assert three["share"] >= 0.85
    groups = failure_groups([{"command": "a", "error": "1:5: unknown word 'meet'"},
                             {"command": "b", "error": "1:9: unknown word 'Meet'"},
                             {"command": "c", "error": "2:1: unexpected 'the'"}])
    assert [(g["error"], g["count"]) for g in groups] == [("unknown word 'meet'", 2),
                                                          ("unexpected 'the'", 1)]
