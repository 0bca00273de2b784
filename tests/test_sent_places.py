"""Where a command sends the robot first is where it looks for what it is to find."""

from __future__ import annotations

from pathlib import Path

from kejia.kb.world import load_world
from kejia.planner.outcomes import Plan
from kejia.workbench.dialogue.request import plan_request

SECOND_ARENA = Path(__file__).resolve().parent.parent / "examples" / "gpsr_arena_2"


def planned(transformer, task):
    world = load_world(SECOND_ARENA)
    outcome = plan_request(transformer, world, task, (), None, max_steps=10)
    assert isinstance(outcome, Plan), outcome
    return [s.action for s in outcome.steps], set(outcome.final_state), outcome.assumed, world


def test_the_drink_is_looked_for_at_the_bookcase_i_was_sent_to(transformer):
    # The second arena keeps the chocolate drink on the end table; the command says where
    # to look, and the reply says what was taken as so.
    actions, final, assumed, _ = planned(
        transformer, "Go to the bookcase, locate the chocolate drink, and bring it to me.")
    assert actions[:3] == ["goto(bookcase)", "look(bookcase)", "pick_up(chocolate_drink)"]
    assert "holds(with(chocolate_drink,user))" in final
    assert any("chocolate drink is on the bookcase, where you sent me" in a for a in assumed)


def test_a_person_found_is_one_in_the_room_i_was_sent_to(transformer):
    actions, _, _, world = planned(
        transformer, "Navigate to the dining room, find a person, and say the time.")
    told = [a for a in actions if a.startswith("tell(")]
    assert len(told) == 1
    person = told[0][len("tell("):].split(",")[0]
    where = world.whereabouts(person)
    assert where is not None and world.room_of(where[1]) == "dining_room"
    assert actions.index(told[0]) > next(i for i, a in enumerate(actions) if a.startswith("look("))


def test_someone_known_elsewhere_is_taken_to_be_where_i_was_sent(transformer):
    actions, _, assumed, _ = planned(
        transformer, "Navigate to the corridor, locate Robin, and tell what day is tomorrow.")
    assert actions == ["goto(corridor)", "look(corridor)", "tell(robin,day(tomorrow))"]
    assert any("Robin is in the corridor, where you sent me" in a for a in assumed)


def test_a_place_the_command_says_wins_over_where_i_was_sent(transformer):
    actions, final, assumed, _ = planned(transformer,
                                         "Go to the kitchen, find the apple on the bookcase.")
    looks = [a for a in actions if a.startswith("look(")]
    assert looks and looks[-1] in ("look(bookcase)", "look(living_room)")
    assert "holds(seen(apple))" in final
    assert any("as you said, that the apple is on the bookcase" in a for a in assumed)


def test_nothing_fits_where_i_was_sent_is_said_plainly(transformer):
    world = load_world(SECOND_ARENA)
    outcome = plan_request(transformer, world, "Go to the kitchen, look for the blue sponge, "
                           "and bring it to me.", (), None, max_steps=10)
    assert outcome.status.value == "unknown_referent"  # it was an internal error (KeyError)
    assert "there is no blue sponge here" in outcome.said
