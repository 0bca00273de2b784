"""Incremental planning: shortest plans, one trip for related goals, doors and hands."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from kejia.kb.world import load_world
from kejia.planner.compose import compose
from kejia.planner.incremental import IncrementalPlanner
from kejia.planner.outcomes import NoPlanWithin, Plan
from kejia.workbench.cli import main

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "two_beers"


def plan(transformer, world, task: str, teach: tuple[str, ...] = (), max_steps: int = 14):
    translations = [t for s in (*teach, task) for t in transformer.translate(s)]
    return IncrementalPlanner(world, compose(translations), max_steps).plan()


def room_of(state: tuple[str, ...], thing: str) -> str | None:
    """Where a thing is in a final state: on the floor, held, or with a person."""
    facts = " ".join(state)
    if found := re.search(rf"holds\(at\({thing},(\w+)\)\)", facts):
        return found.group(1)
    if found := re.search(rf"holds\(with\({thing},(\w+)\)\)", facts):
        return room_of(state, found.group(1))
    if f"holds(holding({thing}))" in facts:
        return room_of(state, "agent")
    return None


def test_two_beers_in_one_trip(transformer):
    world = load_world(EXAMPLE)
    result = plan(transformer, world, "Fetch two beers from the dining room.")
    actions = [s.action for s in result.steps]
    assert isinstance(result, Plan)
    assert actions.count("goto(table1)") == 1  # one trip: both cans at once
    assert room_of(result.final_state, "beer1") == room_of(result.final_state, "beer2") \
        == "living_room"


def test_the_plan_is_shortest(transformer):
    world = load_world(EXAMPLE)
    best = plan(transformer, world, "Fetch two beers from the dining room.")
    shorter = plan(transformer, world, "Fetch two beers from the dining room.",
                   max_steps=len(best.steps) - 1)
    assert isinstance(shorter, NoPlanWithin) and "no plan within" in shorter.reason


def test_one_hand_means_two_trips(transformer, tmp_path):
    text = (EXAMPLE / "world.yaml").read_text(encoding="utf-8").replace("hands: 2", "hands: 1")
    (tmp_path / "world.yaml").write_text(text, encoding="utf-8")
    result = plan(transformer, load_world(tmp_path), "Fetch two beers from the dining room.")
    actions = [s.action for s in result.steps]
    assert isinstance(result, Plan) and actions.count("goto(table1)") == 2


def test_a_closed_door_is_opened_on_the_way(transformer):
    result = plan(transformer, load_world(EXAMPLE), "Go to the kitchen.")
    actions = [s.action for s in result.steps]
    assert actions.index("open(kitchen_door)") < actions.index("goto(kitchen)")


def test_a_prohibition_shapes_the_plan(transformer):
    result = plan(transformer, load_world(EXAMPLE), "Go to the kitchen.",
                  teach=("Do not open the kitchen door.",), max_steps=8)
    assert isinstance(result, NoPlanWithin)


def test_only_small_things_can_be_carried(transformer):
    result = plan(transformer, load_world(EXAMPLE), "Bring me the fridge.", max_steps=8)
    assert isinstance(result, NoPlanWithin)


def test_plan_cli_json_and_exit_codes(capsys):
    with pytest.raises(SystemExit) as exited:
        main(["plan", "--world", str(EXAMPLE), "--json", "Fetch two beers from the dining room."])
    data = json.loads(capsys.readouterr().out)
    assert exited.value.code == 0
    assert data["schema"] == 1 and data["status"] == "plan" and data["length"] == 6
    assert data["steps"][0] == {"t": 1, "action": "goto(table1)"}
    with pytest.raises(SystemExit) as exited:
        main(["plan", "--world", str(EXAMPLE), "--max-steps", "4", "Bring me the fridge."])
    out = capsys.readouterr().out
    assert exited.value.code == 1 and "I cannot bring you the fridge" in out
    with pytest.raises(SystemExit) as exited:
        main(["plan", "--world", str(EXAMPLE), "The book is on the table."])
    assert exited.value.code == 2 and "is not a task" in capsys.readouterr().err


BALANCE = EXAMPLE.parent / "balance"
FALLING = ("An object will fall if it is on the sticking-out end of a board and there is "
           "nothing on the other end of the board.")


def test_balance_board_without_the_taught_rule_takes_the_green_can_at_once(transformer):
    result = plan(transformer, load_world(BALANCE), "Put the green can on the table.")
    assert [s.action for s in result.steps] == ["pick_up(green_can)",
                                                 "put_on(green_can,table1)"]


def test_balance_board_after_teaching_moves_the_red_can_first(transformer):
    result = plan(transformer, load_world(BALANCE), "Put the green can on the table.",
                  teach=(FALLING, "Nothing may fall."))
    assert [s.action for s in result.steps] == [
        "pick_up(red_can)", "put_on(red_can,table1)", "pick_up(green_can)",
        "put_on(green_can,table1)"]


def test_the_falling_rule_alone_does_not_forbid_falling(transformer):
    result = plan(transformer, load_world(BALANCE), "Put the green can on the table.",
                  teach=(FALLING,))
    assert len(result.steps) == 2  # the red can falls: nobody said it must not


def test_two_indefinites_are_two_beers(transformer):
    result = plan(transformer, load_world(EXAMPLE), "Give Jim a beer and bring me a beer.")
    picked = [s.action for s in result.steps if s.action.startswith("pick_up")]
    assert sorted(picked) == ["pick_up(beer1)", "pick_up(beer2)"]


def test_planning_can_be_cancelled_from_another_thread(transformer):
    import threading
    import time

    translations = transformer.translate("Bring me the fridge.")  # unreachable: no plan
    planner = IncrementalPlanner(load_world(EXAMPLE), compose(translations), max_steps=200,
                                 time_limit=60)
    threading.Timer(0.2, planner.cancel).start()
    start = time.perf_counter()
    result = planner.plan()
    assert isinstance(result, NoPlanWithin) and result.cancelled and result.reason == "cancelled"
    assert time.perf_counter() - start < 10
