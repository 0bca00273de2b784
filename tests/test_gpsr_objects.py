"""GPSR commands about objects in the arena: categories, counts, superlatives, pour, relations.

Each test plans a real command on an arena layout and reads the plan against it: the
member found is in the named room, the told answer is the heaviest by the world's weights,
three distinct drinks are seen, the bowl is poured into by the robot holding the cereal.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.kb.world import World, WorldError, load_world
from kejia.planner.outcomes import Plan
from kejia.workbench.dialogue.outcomes import Clarification, RequestError, UnknownReferent
from kejia.workbench.dialogue.request import plan_request

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
ARENA, ARENA_2 = EXAMPLES / "gpsr_arena", EXAMPLES / "gpsr_arena_2"


def outcome_of(transformer, task, world=ARENA):
    return plan_request(transformer, load_world(world), task, (), None, max_steps=10)


def planned(transformer, task, world=ARENA):
    outcome = outcome_of(transformer, task, world)
    assert isinstance(outcome, Plan), outcome
    return [s.action for s in outcome.steps], set(outcome.final_state), outcome


def objects(world: World) -> list[dict]:
    return [dict(spec) for spec in world.data["objects"]]


def room_of(world: World, spec: dict) -> str:
    return world.located[spec["on"]] if "on" in spec else spec["at"]


def seen(final: set[str], things) -> list[str]:
    return [t for t in things if f"holds(seen({t}))" in final]


@pytest.mark.parametrize("layout", [ARENA, ARENA_2])
@pytest.mark.parametrize("room", ["living_room", "kitchen"])
def test_the_snacks_in_a_room_is_any_snack_found_there(transformer, layout, room):
    world = load_world(layout)
    snacks = [o for o in objects(world) if o.get("category") == "snack"]
    words = room.replace("_", " ")
    actions, final, outcome = planned(transformer, f"Look for the snacks in the {words}", layout)
    found = seen(final, [o["id"] for o in snacks])
    assert found, actions
    assert any(a in (f"look({room})",) or a.startswith("look(") and
               world.located.get(a[5:-1]) == room for a in actions)
    there = [o["id"] for o in snacks if room_of(world, o) == room]
    if there:  # the world has snacks in that room: one of them is found, nothing assumed
        assert set(found) & set(there) and not outcome.assumed
    else:  # none there by the world's defaults: the robot still goes and looks, and says so
        assert any("snack" in a and room.replace("_", " ") in a for a in outcome.assumed)


def test_a_category_without_a_place_still_asks_which_one(transformer):
    outcome = outcome_of(transformer, "Bring me the snacks")
    assert isinstance(outcome, Clarification) and "the snacks" in outcome.question


@pytest.mark.parametrize("layout", [ARENA, ARENA_2])
def test_three_drinks_are_three_distinct_drinks_seen(transformer, layout):
    world = load_world(layout)
    drinks = [o["id"] for o in objects(world) if o.get("category") == "drink"]
    actions, final, _ = planned(transformer, "Find three drinks in the living room", layout)
    assert len(set(seen(final, drinks))) >= 3
    assert any(a.startswith("look(") for a in actions)


def _extreme(world: World, place: str, key: str, most: bool, category: str | None = None,
             n: int = 1) -> list[str]:
    things = [o for o in objects(world) if o.get("on") == place
              and (category is None or o.get("category") == category)]
    return [o["id"] for o in sorted(things, key=lambda o: o[key], reverse=most)[:n]]


@pytest.mark.parametrize(("command", "layout", "place", "key", "most", "category"), [
    ("Tell me what's the heaviest object on the bookcase", ARENA, "bookcase", "weight",
     True, None),
    ("Tell me what's the heaviest fruit on the bookcase", ARENA, "bookcase", "weight", True,
     "fruit"),
    ("Tell me what's the largest object on the counter", ARENA, "counter", "volume", True,
     None),
    ("Tell me what's the thinnest object on the storage table", ARENA, "storage_table",
     "width", False, None),
    ("Tell me what's the lightest object on the desk", ARENA_2, "desk", "weight", False, None),
])
def test_the_told_superlative_is_the_worlds_after_a_look_there(transformer, command, layout,
                                                               place, key, most, category):
    actions, _, _ = planned(transformer, command, layout)
    answer = _extreme(load_world(layout), place, key, most, category)
    tells = [i for i, a in enumerate(actions) if a.startswith("tell(user,")]
    assert [actions[i] for i in tells] == [f"tell(user,{answer[0]})"]
    assert f"look({place})" in actions[:tells[0]]


def test_the_three_biggest_objects_are_the_three_of_greatest_volume(transformer):
    actions, _, _ = planned(transformer, "Tell me which are the three biggest objects on the "
                            "bookcase")
    told = {a[len("tell(user,"):-1] for a in actions if a.startswith("tell(user,")}
    assert told == set(_extreme(load_world(ARENA), "bookcase", "volume", True, n=3))


@pytest.mark.parametrize(("command", "key", "most"), [
    ("Could you give me the left most object from the side table", "position", False),
    ("Bring me the right most object from the side table", "position", True),
    ("Bring me the lightest object from the end table", "weight", False),
])
def test_the_superlative_thing_is_handed_to_me(transformer, command, key, most):
    place = "side_table" if "side table" in command else "end_table"
    wanted = _extreme(load_world(ARENA), place, key, most)[0]
    actions, final, _ = planned(transformer, command)
    assert actions[-1] == f"hand_over({wanted},user)" and f"holds(with({wanted},user))" in final


def test_left_of_is_decided_by_the_positions(transformer):
    world = load_world(ARENA)
    row = sorted((o for o in objects(world) if o.get("on") == "bookcase"),
                 key=lambda o: o["position"])
    ids = [o["id"] for o in row]
    left = ids[ids.index("pringles") - 1]
    actions, _, _ = planned(transformer, "Bring me the object at the left of the pringles "
                            "from the bookcase")
    assert actions[-1] == f"hand_over({left},user)"


@pytest.mark.parametrize("relation", ["above", "behind", "on top of"])
def test_a_relation_the_world_cannot_decide_is_named(transformer, relation):
    outcome = outcome_of(transformer, f"Bring me the object {relation} the pringles from the "
                         "bookcase")
    assert isinstance(outcome, UnknownReferent)
    assert f"what is {relation} the pringles" in outcome.reason


def test_the_object_ranges_over_things_only(transformer):
    outcome = outcome_of(transformer, "Bring me the object from the living room")
    assert isinstance(outcome, Clarification)
    assert "bookcase" not in outcome.candidates and "user" not in outcome.candidates
    assert "pringles" in outcome.candidates


def test_pour_the_cereal_into_the_bowl(transformer):
    actions, final, _ = planned(transformer, "Pour some cereals into the bowl")
    assert actions.index("pick_up(cereal)") < actions.index("pour(cereal,bowl)")
    assert actions[actions.index("pour(cereal,bowl)") - 1] == "goto(storage_table)"
    assert "holds(poured(cereal,bowl))" in final


@pytest.mark.parametrize(("command", "verb", "phrase"), [
    ("Lead the cleaning stuff from the dishwasher to the entrance", "lead", "the cleaning stuff"),
    ("Escort the tableware from the exit to the entrance", "escort", "the tableware"),
])
def test_guiding_a_thing_is_a_kind_mismatch(transformer, command, verb, phrase):
    outcome = outcome_of(transformer, command)
    assert isinstance(outcome, RequestError)
    assert f"'{phrase}' is a thing, but '{verb}' needs a person" in outcome.reason


def test_a_measure_must_be_a_whole_number(tmp_path):
    text = (ARENA / "world.yaml").read_text().replace("weight: 50,", "weight: heavy,", 1)
    (tmp_path / "world.yaml").write_text(text)
    with pytest.raises(WorldError, match=r"world.yaml:\d+: .*'weight'"):
        load_world(tmp_path)


def test_a_superlative_on_an_empty_placement_looks_and_tells_what_it_finds(transformer):
    actions, _, outcome = planned(transformer, "Tell me what's the heaviest object on the desk")
    assert actions.index("look(desk)") < actions.index("tell(user,something_1)")
    assert any("on the desk" in a and "I know of none" in a for a in outcome.assumed)
