"""Every kind of task outcome gives the same schema-1 JSON: keys, values and their order.

The JSON in tests/golden/outcomes.json was written by the code before outcomes became
types; the measured time and the checkout's path are the only parts left out.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from kejia.kb.store import open_kb
from kejia.kb.world import load_world
from kejia.transform.engine import Transformer
from kejia.workbench.dialogue.request import plan_request
from kejia.workbench.dialogue.session import Session, builtin_world

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
GOLDEN = Path(__file__).parent / "golden" / "outcomes.json"
SERVICE, BEERS, ARENA = "general_service", "two_beers", "gpsr_arena"

# name: (example, task, taught sentences, answer to a question back, horizon)
CASES: dict[str, tuple[str, str, tuple[str, ...], str | None, int]] = {
    "plan": (SERVICE, "Bring me the can.", (), "the red one", 10),
    "plan with nothing to do": (BEERS, "Go to the living room.", (), None, 10),
    "clarify which one": (SERVICE, "Bring me the can.", (), None, 10),
    "clarify again": (SERVICE, "Bring me the can.", (), "the blue one", 10),
    "clarify a missing role": (SERVICE, "Go and find the fruits", (), None, 10),
    "clarify where a person is": (ARENA, "Find Mary", (), None, 10),
    "clarify where in a room": (ARENA, "Get the orange from the dining table and take it to "
                                "the living room", (), None, 10),
    "plan with assumptions": (ARENA, "Bring me the sprite from the side table", (), None, 10),
    "unknown referent": (SERVICE, "Bring me the blue can.", (), None, 10),
    "too few": (SERVICE, "Fetch three cans.", (), None, 10),
    "infeasible by a fact": (SERVICE, "Give Jim the fridge.", (), None, 10),
    "infeasible by a sentence": (BEERS, "Go to the kitchen.",
                                 ("Do not open the kitchen door.",), None, 10),
    "no plan within": (BEERS, "Fetch two beers from the dining room.", (), None, 3),
    "error: wrong kind": (SERVICE, "Grasp the kitchen.", (), None, 10),
    "error: a gesture": (SERVICE, "Find the waving.", (), None, 10),
    "error: no person to follow": (SERVICE, "Find a can and follow her.", (), None, 10),
}


def portable(data: Any) -> Any:
    """The JSON with the measured time and the checkout's path taken out."""
    text = json.dumps(data).replace(str(EXAMPLES), "examples")
    found = json.loads(text)
    if isinstance(found, dict) and "time_s" in found:
        assert isinstance(found["time_s"], float)
        found["time_s"] = "measured" if found["time_s"] else 0.0
    return found


def outcome_json(transformer: Transformer, name: str) -> Any:
    example, task, teach, answer, horizon = CASES[name]
    world = load_world(EXAMPLES / example)
    return portable(plan_request(transformer, world, task, teach, answer,
                                 max_steps=horizon).to_json())


def session_json(transformer: Transformer, folder: Path) -> Any:
    """A KB's taught culprit is named by its entry: the JSON of a session's turn."""
    session = Session(open_kb(folder, EXAMPLES / BEERS, builtin_world()), transformer)
    try:
        session.say("Do not open the kitchen door.")
        reply = session.say("Go to the kitchen.")
    finally:
        session.close()
    data = reply.to_json()
    assert data["conflicts"] == data["outcome"]["culprits"]  # what the turn says it conflicts with
    return portable(data["outcome"])


def expected() -> dict[str, Any]:
    return dict(json.loads(GOLDEN.read_text("utf-8")))


@pytest.mark.parametrize("name", list(CASES))
def test_each_outcome_kind_keeps_its_schema_1_json(transformer, name):
    pinned = expected()[name]
    found = outcome_json(transformer, name)
    assert list(found.items()) == list(pinned.items())  # the order of the keys too


def test_a_sessions_infeasible_outcome_names_the_kb_entry(transformer, tmp_path):
    pinned = expected()["session: infeasible by an entry"]
    found = session_json(transformer, tmp_path / "kb")
    found["culprits"] = [{**c, "source": c["source"].replace(str(tmp_path), "TMP")}
                         for c in found["culprits"]]
    assert list(found.items()) == list(pinned.items())
    assert [list(c) for c in found["culprits"]] == [list(c) for c in pinned["culprits"]]


def test_every_status_of_schema_1_is_pinned():
    statuses = {case["status"] for case in expected().values()}
    assert statuses == {"plan", "clarify", "unknown_referent", "infeasible", "unknown", "error"}
