"""every, each, all in a small home: every thing the task names is moved, and each claimed.

The world (tests/fixtures/quantifiers/world.yaml) has two cups, two cans, a book and a
mug, four of them with a place they belong at. Before issue 10 "Put every cup in the
dishwasher." was read as some cup, and planned one cup away.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.kb.store import open_kb
from kejia.kb.world import World, WorldError, load_world
from kejia.planner.compose import compose
from kejia.planner.outcomes import Plan
from kejia.transform.engine import Transformer
from kejia.workbench.dialogue.outcomes import UnknownReferent
from kejia.workbench.dialogue.request import plan_request
from kejia.workbench.dialogue.session import Session, builtin_world

WORLD = Path(__file__).resolve().parent / "fixtures" / "quantifiers" / "world.yaml"
THINGS = ("cup1", "cup2", "can1", "can2", "book1", "mug1")


@pytest.fixture(scope="module")
def world() -> World:
    """The small home of this file."""
    return load_world(WORLD)


def planned(transformer: Transformer, world: World, task: str) -> Plan:
    """The plan of a task; anything else fails the test with the outcome."""
    result = plan_request(transformer, world, task, max_steps=16, time_limit=60)
    assert isinstance(result, Plan), result
    return result


def moved(plan: Plan) -> set[str]:
    """The things some step of the plan picks up."""
    return {s.action[len("pick_up("):-1] for s in plan.steps if s.action.startswith("pick_up(")}


def test_every_cup_ends_in_the_dishwasher(transformer, world):
    plan = planned(transformer, world, "Put every cup in the dishwasher.")
    final = set(plan.final_state)
    assert {"holds(in(cup1,dishwasher1))", "holds(in(cup2,dishwasher1))"} <= final
    assert moved(plan) == {"cup1", "cup2"}  # the cans and the book stay where they are
    assert len(plan.steps) == 7  # two hands: fetch both, one trip to the kitchen


def test_with_one_hand_both_cups_still_go(transformer, world, tmp_path):
    one_hand = tmp_path / "world.yaml"
    one_hand.write_text(WORLD.read_text(encoding="utf-8").replace("hands: 2", "hands: 1"),
                        encoding="utf-8")
    plan = planned(transformer, load_world(one_hand), "Put each cup in the dishwasher.")
    assert {"holds(in(cup1,dishwasher1))", "holds(in(cup2,dishwasher1))"} <= set(
        plan.final_state)
    assert [s.action for s in plan.steps].count("goto(dishwasher1)") == 2  # a trip each


def test_all_the_cans_are_brought_to_the_kitchen(transformer, world):
    plan = planned(transformer, world, "Bring all the cans to the kitchen.")
    final = set(plan.final_state)
    for can in ("can1", "can2"):  # anywhere in the kitchen: on the counter or in the dishwasher
        assert {f"holds(on({can},counter1))", f"holds(in({can},dishwasher1))"} & final, can
    assert moved(plan) == {"can1", "can2"}


def test_every_cup_is_handed_to_me(transformer, world):
    plan = planned(transformer, world, "Bring me every cup.")
    assert {"holds(with(cup1,user))", "holds(with(cup2,user))"} <= set(plan.final_state)


@pytest.mark.parametrize("task", ["Put each thing where it belongs.", "Put everything back."])
def test_each_thing_goes_where_it_belongs(transformer, world, task):
    plan = planned(transformer, world, task)
    final = set(plan.final_state)
    assert {"holds(in(cup1,dishwasher1))", "holds(in(cup2,dishwasher1))",
            "holds(on(can1,counter1))", "holds(on(book1,shelf1))"} <= final
    # can2 belongs nowhere and the mug is already home: neither is touched
    assert moved(plan) == {"cup1", "cup2", "can1", "book1"}
    assert "holds(on(can2,shelf1))" in final and "holds(on(mug1,counter1))" in final


def test_every_fruit_of_the_arena_is_a_category_member(transformer):
    """A category is every member here: the three fruits of the GPSR arena, not one."""
    arena = load_world(Path(__file__).resolve().parent.parent / "examples" / "gpsr_arena")
    plan = planned(transformer, arena, "Put every fruit on the dining table.")
    final = set(plan.final_state)
    assert {f"holds(on({f},dining_table))" for f in ("apple", "orange", "paprika")} <= final
    assert moved(plan) == {"apple", "orange", "paprika"}


def test_one_thing_put_back(transformer, world):
    plan = planned(transformer, world, "Put the book back.")
    assert [s.action for s in plan.steps] == ["goto(table1)", "pick_up(book1)",
                                              "goto(shelf1)", "put_on(book1,shelf1)"]


def test_the_cups_are_offered_as_relevant_not_everything(transformer):
    """The universal goal reads on(X,Y) negated; the negated needs make the cups relevant."""
    parts = compose(transformer.translate("Put every cup in the dishwasher."))
    assert "relevant(X) :- cup(X)." in parts.base
    assert "everything." not in parts.base
    assert any(r.startswith("cup_not_in_dishwasher(t) :-") for r in parts.state)
    assert parts.check[0] == "goal(t) :- not cup_not_in_dishwasher(t)."


def test_the_things_that_belong_somewhere_are_relevant(transformer):
    parts = compose(transformer.translate("Put each thing where it belongs."))
    assert "relevant(X) :- belongs(X,Y), object(X)." in parts.base
    assert "everything." not in parts.base


def test_every_cup_is_found(transformer, world):
    """seen is read negated in the auxiliary: its need (sought) still lets the robot look."""
    plan = planned(transformer, world, "Find every cup.")
    assert [s.action for s in plan.steps] == ["look(living_room)"]
    assert {"holds(seen(cup1))", "holds(seen(cup2))"} <= set(plan.final_state)


def test_no_such_things_is_said(transformer, world):
    result = plan_request(transformer, world, "Put every bottle in the dishwasher.")
    assert isinstance(result, UnknownReferent)
    assert result.reason == "there is no bottle here"


def test_a_claim_about_every_cup_places_each_of_them(transformer, tmp_path):
    session = Session(open_kb(tmp_path / "kb", WORLD, builtin_world()), transformer)
    try:
        reply = session.say("Every cup is on the table.")
        assert reply.kind == "learned"
        assert "cup1 is now on table1" in reply.text and "cup2 is now on table1" in reply.text
        assert session.say("Is the blue cup on the table?").text == "Yes."
        plan = session.say("Put every cup in the dishwasher.").outcome
        assert isinstance(plan, Plan)
        assert plan.steps[0].action == "goto(table1)"  # both are on the table now
    finally:
        session.close()


def test_it_never_points_back_to_every_cup(transformer, tmp_path):
    session = Session(open_kb(tmp_path / "kb", WORLD, builtin_world()), transformer)
    try:
        assert isinstance(session.say("Put every cup in the dishwasher.").outcome, Plan)
        reply = session.say("Bring it to me.")
        assert "as cup" not in reply.text and "Which one do you mean" not in reply.text
    finally:
        session.close()


def test_the_drs_marks_what_is_every_one(transformer):
    drs = transformer.drs("Put every red cup on the table.")[0].to_json()
    referents = drs["box"]["referents"]
    assert referents[0] == {"name": "x1", "phrase": "red cup", "definite": False,
                            "universal": True}
    assert "universal" not in referents[1]  # the table is one thing


def test_belongs_must_name_furniture(tmp_path):
    bad = tmp_path / "world.yaml"
    bad.write_text(WORLD.read_text(encoding="utf-8").replace("belongs: counter1}",
                                                             "belongs: kitchen}"),
                   encoding="utf-8")
    with pytest.raises(WorldError, match=r"world.yaml:17: 'can1' belongs on or in 'kitchen', "
                       "which is no furniture"):
        load_world(bad)


def test_every_thing_of_the_world_has_its_belongs_fact(world):
    facts = {str(f) for f in world.facts}
    assert {"belongs(cup1,dishwasher1)", "belongs(cup2,dishwasher1)", "belongs(can1,counter1)",
            "belongs(book1,shelf1)", "belongs(mug1,counter1)"} <= facts
    assert not any(f.startswith("belongs(can2,") for f in facts)
