"""GPSR commands about people, planned in the arena: meet, follow, guide, describe, ask."""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.grammar.errors import KejiaError
from kejia.kb.world import load_world
from kejia.planner.outcomes import Plan
from kejia.transform.ruleset import load_rules
from kejia.workbench.dialogue.outcomes import Clarification, RequestError
from kejia.workbench.dialogue.request import plan_request

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
ARENA = EXAMPLES / "gpsr_arena"
SECOND = EXAMPLES / "gpsr_arena_2"  # people placed, some with a gender, pose or gesture


def outcome_of(transformer, task, world=ARENA):
    return plan_request(transformer, load_world(world), task, max_steps=12, time_limit=10.0)


def planned(transformer, task, world=ARENA):
    outcome = outcome_of(transformer, task, world)
    assert isinstance(outcome, Plan), outcome
    return [s.action for s in outcome.steps], set(outcome.final_state)


def test_following_someone_met_at_a_place_is_a_follow_step(transformer):
    actions, _ = planned(transformer, "Meet Robin at the end table and follow her.")
    assert actions == ["goto(end_table)", "follow(robin)"]


def test_after_following_the_robot_goes_on_alone(transformer):
    actions, _ = planned(transformer, "Meet Robin at the bookcase, follow him, and go to the "
                                      "kitchen.")
    assert actions == ["goto(bookcase)", "follow(robin)", "goto(kitchen)"]


def test_follow_to_a_room_ends_both_there(transformer):
    actions, final = planned(transformer, "Meet Mary at the entrance and follow her to the "
                                          "kitchen.")
    assert actions == ["goto(entrance)", "accompany(mary,kitchen)"]
    assert {"holds(at(mary,kitchen))", "holds(at(agent,kitchen))"} <= final


def test_taking_a_person_to_a_beacon_guides_them_there(transformer):
    actions, final = planned(transformer, "Meet Alex at the sink and take him to the entrance.")
    assert actions == ["goto(sink)", "accompany(alex,entrance)"]
    assert "holds(at(alex,entrance))" in final


def test_guiding_to_furniture_from_where_the_appended_clause_says(transformer):
    actions, final = planned(transformer, "Guide Michael to the dining table, you can find "
                                          "him at the exit.")
    assert actions == ["goto(exit)", "accompany(michael,dining_table)"]
    assert "holds(at(michael,dining_table))" in final


def test_lead_from_one_place_to_another(transformer):
    actions, _ = planned(transformer, "Lead John from the bed to the end table.")
    assert actions == ["goto(bed)", "accompany(john,end_table)"]


def test_guiding_back_brings_the_person_to_where_they_were_met(transformer):
    actions, final = planned(transformer, "Meet Patricia at the couch, follow her, and guide "
                                          "her back.")
    assert actions == ["goto(couch)", "follow(patricia)", "accompany(patricia,couch)"]
    assert "holds(at(patricia,couch))" in final


def test_following_someone_of_unknown_whereabouts_asks_where(transformer):
    outcome = outcome_of(transformer, "Follow Jennifer.")
    assert isinstance(outcome, Clarification) and "Where is Jennifer?" in outcome.said


def test_leading_a_thing_names_the_mismatch(transformer):
    outcome = outcome_of(transformer, "Lead the food from the desk to the bed.")
    assert isinstance(outcome, RequestError)
    assert "'the food' is a thing, but 'lead' needs a person" in outcome.said


def test_taking_a_thing_to_a_beacon_still_carries_it(transformer):
    outcome = outcome_of(transformer, "Take Alex from the sink and deliver it to me.")
    assert isinstance(outcome, RequestError) and "'take' needs a thing" in outcome.said


def test_a_question_is_answered_to_the_person_where_the_command_says(transformer):
    actions, _ = planned(transformer, "Answer a question to John at the dining table.")
    assert actions == ["goto(dining_table)", "answer(john)"]


def test_a_gesture_nobody_stated_fits_anyone_there(transformer):
    actions, _ = planned(transformer, "Go to the kitchen, look for a person pointing to the "
                                      "left, and answer a question.")
    assert actions == ["goto(kitchen)", "look(kitchen)", "answer(someone_1)"]


def test_a_person_stated_sitting_is_not_the_standing_one(transformer):
    # In the bedroom: Elizabeth lies, Linda sits, Skyler's pose is unknown.
    actions, final = planned(transformer, "Give the coke to the standing person in the "
                                          "bedroom.", SECOND)
    assert actions[-1] == "hand_over(coke,skyler)" and "holds(with(coke,skyler))" in final


def test_a_woman_is_anyone_whose_gender_is_unknown_or_female(transformer):
    actions, _ = planned(transformer, "Find a woman in the bedroom and answer a question.",
                         SECOND)
    world = load_world(SECOND)
    looked = [a[len("look("):-1] for a in actions if a.startswith("look(")]
    assert looked and world.room_of(looked[-1]) == "bedroom"  # the room, or a place in it
    assert actions[-1] in ("answer(elizabeth)", "answer(linda)", "answer(skyler)")


def test_the_name_of_the_person_at_furniture_is_learnt_there(transformer):
    actions, _ = planned(transformer, "Tell me the name of the person at the end table.",
                         SECOND)
    assert actions == ["goto(end_table)", "look(end_table)", "goto(bedroom)",
                       "tell(user,name(patricia))"]


def test_the_person_in_a_room_is_whoever_is_there(transformer):
    actions, _ = planned(transformer, "Tell me the name of the person in the bedroom.", SECOND)
    places = {"elizabeth": "bed", "linda": "desk", "skyler": "side_table"}  # the bedroom's
    person = actions[-1].removeprefix("tell(user,name(").removesuffix("))")
    assert person in places, actions  # nobody is asked which one
    assert f"look({places[person]})" in actions  # looked at them, from where they are


def test_an_unnamed_person_is_told_as_a_marked_placeholder(transformer):
    actions, _ = planned(transformer, "Tell me the gender of the person at the sink.")
    assert actions == ["goto(sink)", "look(sink)", "goto(living_room)",
                       "tell(user,gender(someone_1))"]


def test_a_sense_of_its_own_kinds_is_checked_like_a_verbs(tmp_path):
    (tmp_path / "mine.yaml").write_text(
        "lexicon: 1\nverbs:\n  usher:\n    senses:\n"
        "      - {frame: [theme], kinds: {theme: ghost}, goal: [\"accompanied(Theme)\"]}\n")
    with pytest.raises(KejiaError, match=r"mine.yaml:5: 'kinds' of 'theme'"):
        load_rules([tmp_path])
