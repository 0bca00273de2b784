"""A task's "the door of the microwave" means the door the world says is the microwave's.

The lexicon gives "door" its relation (``door: {of: door_of}``) and the world says whose
door is whose (``door_of(microwave_door,microwave1)`` in breakfast.yaml's facts): the
referent is the door of that relation, not any door of the world (there is a room's door
too). A world that states the relation of no door of the kind (a room's door has no
door_of) leaves the noun's things as they were: which one is asked back.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.kb.world import load_world
from kejia.planner.outcomes import Plan
from kejia.transform.engine import Transformer
from kejia.transform.ruleset import load_rules
from kejia.workbench.dialogue.outcomes import Clarification
from kejia.workbench.dialogue.referents import candidates
from kejia.workbench.dialogue.request import plan_request
from kejia.workbench.world_words import rules_for

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
MICROWAVE = EXAMPLES / "microwave" / "breakfast.yaml"
KETTLE = EXAMPLES / "kettle" / "world.yaml"


def _planned(world_file: Path, task: str):  # type: ignore[no-untyped-def] # an outcome
    world = load_world(world_file)
    return plan_request(Transformer(rules_for(load_rules([]), world)), world, task)


@pytest.mark.parametrize(("world_file", "task", "opened"), [
    (MICROWAVE, "Open the door of the microwave.", "open(microwave_door)"),
    (KETTLE, "Open the lid of the kettle.", "open(kettle_lid)"),
])
def test_the_door_of_the_appliance_is_the_one_door(world_file: Path, task: str,
                                                    opened: str) -> None:
    outcome = _planned(world_file, task)
    assert isinstance(outcome, Plan), outcome
    assert [s.action for s in outcome.steps] == ["goto(counter1)", opened]


def test_closing_the_door_of_the_microwave_is_nothing_to_do() -> None:
    # the world has the microwave's door closed (not open): that holds already
    outcome = _planned(MICROWAVE, "Close the door of the microwave.")
    assert isinstance(outcome, Plan), outcome
    assert outcome.steps == ()


def test_the_candidates_of_the_door_of_the_microwave() -> None:
    world = load_world(MICROWAVE)
    rules = rules_for(load_rules([]), world)
    drs = Transformer(rules).drs("Open the door of the microwave.")[0]
    door = next(name for name, r in drs.referents.items() if r.phrase.startswith("the door"))
    microwave = next(name for name, r in drs.referents.items() if r.phrase == "the microwave")
    found = candidates(rules, drs, world, [door, microwave], False)
    assert found == {door: {"microwave_door"}, microwave: {"microwave1"}}
    # the noun alone still fits both doors of the world
    plain = Transformer(rules).drs("Open the door.")[0]
    name = next(iter(plain.referents))
    assert candidates(rules, plain, world, [name], False)[name] == {
        "door_living_room_kitchen", "microwave_door"}


def test_a_door_the_world_says_is_of_nothing_is_asked_back_as_before() -> None:
    # the kitchen's door is between two rooms: no door_of says it is the kitchen's
    outcome = _planned(MICROWAVE, "Open the door of the kitchen.")
    assert isinstance(outcome, Clarification), outcome
    assert set(outcome.candidates) == {"door_living_room_kitchen", "microwave_door"}


def test_kejia_ask_plans_the_door_of_the_microwave_without_asking_back(cli) -> None:  # type: ignore[no-untyped-def]
    done = cli("ask", "--kb", "kb", "--world", str(MICROWAVE), "Open the door of the microwave.")
    assert done.returncode == 0, done.stdout + done.stderr
    assert done.stdout.splitlines() == ["Plan of 2 steps:", "  1. goto(counter1)",
                                        "  2. open(microwave_door)"]


def test_in_chinese_the_door_of_the_microwave_is_the_one_door_too(cli) -> None:  # type: ignore[no-untyped-def]
    done = cli("ask", "--kb", "kb", "--world", str(MICROWAVE), "打开微波炉的门。")
    assert done.returncode == 0, done.stdout + done.stderr
    assert "open(microwave_door)" in done.stdout and "Which one" not in done.stdout


def test_where_is_the_door_of_the_microwave_answers_about_the_door(tmp_path: Path,
                                                                   transformer) -> None:
    """The thing asked about is the door, not the microwave its "of" names; the door is
    placed elsewhere in the world here, so an answer about the microwave would be wrong."""
    from kejia.kb.store import open_kb
    from kejia.workbench.dialogue.session import Session, builtin_world

    text = MICROWAVE.read_text(encoding="utf-8").replace(
        "{id: microwave_door, sort: door, size: large, on: microwave1}",
        "{id: microwave_door, sort: door, size: large, on: table1}")
    assert "on: table1}" in text
    world = tmp_path / "world.yaml"
    world.write_text(text, encoding="utf-8")
    session = Session(open_kb(tmp_path / "kb", world, builtin_world()), transformer)
    try:
        reply = session.say("Where is the door of the microwave?")
        assert reply.kind == "answer" and reply.answers == ["table1"], reply.text
        assert reply.text.startswith("The door of the microwave is on the table"), reply.text
    finally:
        session.close()
