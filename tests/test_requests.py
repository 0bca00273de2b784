"""The paper's dialogue outcomes: ask back, report an unknown referent, explain why not."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kejia.grammar.errors import KejiaError
from kejia.kb.world import load_world
from kejia.planner.outcomes import Culprit, Infeasible, NoPlanWithin, Plan
from kejia.workbench.cli import main
from kejia.workbench.dialogue.outcomes import Clarification, RequestError, UnknownReferent
from kejia.workbench.dialogue.request import plan_request

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SERVICE = EXAMPLES / "general_service"


def request(transformer, task, answer=None, teach=(), world=SERVICE):
    return plan_request(transformer, load_world(world), task, teach, answer, max_steps=10)


def test_a_definite_with_two_matches_is_asked_back(transformer):
    outcome = request(transformer, "Bring me the can.")
    assert isinstance(outcome, Clarification) and outcome.candidates == ("can1", "can2")
    assert "can1 (red)" in outcome.question and "can2 (green)" in outcome.question


@pytest.mark.parametrize(("answer", "can"), [("the red one", "can1"), ("green", "can2"),
                                             ("can2", "can2")])
def test_the_answer_picks_the_can_that_is_brought(transformer, answer, can):
    outcome = request(transformer, "Bring me the can.", answer)
    assert isinstance(outcome, Plan)
    assert f"pick_up({can})" in [s.action for s in outcome.steps]


def test_an_answer_that_fits_none_asks_again(transformer):
    outcome = request(transformer, "Bring me the can.", "the blue one")
    assert isinstance(outcome, Clarification) and "means none of them" in outcome.question


def test_an_indefinite_takes_any_match(transformer):
    assert isinstance(request(transformer, "Bring me a can."), Plan)


def test_a_description_with_no_match_is_reported(transformer):
    outcome = request(transformer, "Bring me the blue can.")
    assert isinstance(outcome, UnknownReferent) and outcome.reason == "there is no blue can here"


def test_too_few_for_a_number(transformer):
    outcome = request(transformer, "Fetch three cans.")
    assert isinstance(outcome, UnknownReferent) and "only 2" in outcome.reason


def test_an_impossible_task_is_explained_with_its_culprit(transformer):
    outcome = request(transformer, "Give Jim the fridge.")
    assert isinstance(outcome, Infeasible)
    assert outcome.reason == ("I cannot give Jim the fridge: only small objects can be picked "
                              "up, and the fridge is large.")
    assert outcome.culprits == (Culprit(f"{SERVICE / 'world.yaml'}:16",
                                        fact="size(fridge1,large)"),)


def test_a_prohibition_that_blocks_the_way_is_named(transformer):
    outcome = request(transformer, "Go to the kitchen.", teach=("Do not open the kitchen door.",),
                      world=EXAMPLES / "two_beers")
    assert isinstance(outcome, Infeasible) and "kitchen door is closed" in outcome.reason
    assert Culprit("--teach", sentence="Do not open the kitchen door.") in outcome.culprits


@pytest.mark.parametrize("forbidding", ["Do not open anything.", "Never open anything."])
def test_a_prohibition_of_anything_blocks_the_way_too(transformer, forbidding):
    # ':- occurs(open(X),T).' restricts nothing: the feasibility check once failed to ground
    # it (unsafe variable) and planning stopped with an error
    outcome = request(transformer, "Go to the kitchen.", teach=(forbidding,),
                      world=EXAMPLES / "two_beers")
    assert isinstance(outcome, Infeasible) and "kitchen door is closed" in outcome.reason
    assert Culprit("--teach", sentence=forbidding) in outcome.culprits
    opened = request(transformer, "Go to the kitchen.", teach=("Do not open the fridge.",),
                     world=EXAMPLES / "two_beers")
    assert isinstance(opened, Plan) and "open(kitchen_door)" in [s.action for s in opened.steps]

def test_no_plan_within_the_horizon_is_not_called_impossible(transformer):
    outcome = plan_request(transformer, load_world(EXAMPLES / "two_beers"),
                           "Fetch two beers from the dining room.", max_steps=3)
    assert isinstance(outcome, NoPlanWithin) and outcome.reason == "no plan within 3 steps"


def test_plan_json_carries_question_and_candidates(capsys):
    with pytest.raises(SystemExit) as exited:
        main(["plan", "--world", str(SERVICE), "--json", "Bring me the can."])
    data = json.loads(capsys.readouterr().out)
    assert exited.value.code == 1
    assert data["schema"] == 1 and data["status"] == "clarify"
    assert data["candidates"] == ["can1", "can2"] and data["question"].startswith("Which")


ARENA = EXAMPLES / "gpsr_arena"


def test_telling_goes_to_the_listener_and_tells_the_topic(transformer):
    outcome = request(transformer, "Tell me how many crackers there are on the counter",
                      world=ARENA)
    actions = [s.action for s in outcome.steps]
    assert isinstance(outcome, Plan)
    assert actions[-1] == "tell(user,how_many(crackers,on,counter))"


def test_answering_a_question_needs_a_person_nearby(transformer):
    outcome = request(transformer, "Look for Skyler in the corridor and answer a question",
                      world=ARENA)
    assert isinstance(outcome, Plan) and outcome.steps[-1].action == "answer(skyler)"
    assert any("Skyler is in the corridor" in a for a in outcome.assumed)


def test_a_commands_place_overrides_the_world_and_is_said(transformer):
    outcome = request(transformer, "Bring me the sprite from the side table", world=ARENA)
    assert isinstance(outcome, Plan)
    assert outcome.assumed == ("taking it, as you said, that the sprite is on the side table",)
    assert outcome.steps[0].action == "goto(side_table)"  # where the sprite is, as said


@pytest.mark.parametrize(("task", "message"), [
    ("Grasp the kitchen and deliver it to me", "'the kitchen' is a place, but 'grasp' needs "
     "a thing as its theme"),
    ("Take the cloth to cup", "'cup' is a thing, but 'take' needs a person or a place"),
    ("Get James from the side table and bring it to the sink", "'James' is a person"),
])
def test_incongruent_commands_name_the_mismatch(transformer, task, message):
    outcome = request(transformer, task, world=ARENA)
    assert isinstance(outcome, RequestError) and message in outcome.reason


@pytest.mark.parametrize(("task", "asked"), [
    ("Go and find the fruits", "Where should I go?"),
    ("Take the fruits from the dining table and carry it to Jennifer at the corridor",
     "Which one do you mean by 'the fruits'"),
])
def test_incomplete_commands_ask_what_is_missing(transformer, task, asked):
    outcome = request(transformer, task, world=ARENA)
    assert isinstance(outcome, Clarification) and outcome.question.startswith(asked)


def test_guiding_takes_the_person_along(transformer):
    outcome = request(transformer, "Guide Mary from the couch to the kitchen", world=ARENA)
    assert isinstance(outcome, Plan)
    assert "holds(at(mary,kitchen))" in outcome.final_state
    assert all(s.action.startswith(("goto", "accompany")) for s in outcome.steps)


def test_only_guiding_tasks_move_people(transformer):
    outcome = request(transformer, "Give Jim a beer.", world=EXAMPLES / "two_beers")
    assert not any(s.action.startswith("accompany") for s in outcome.steps)


def test_people_of_unknown_whereabouts_are_asked_for(transformer):
    assert request(transformer, "Find Mary", world=ARENA).question == "Where is Mary?"
    outcome = request(transformer, "Find a person and answer a question", world=ARENA)
    assert outcome.question == "Where should I look for a person?"


def test_a_person_said_to_be_somewhere_is_someone_there(transformer):
    outcome = request(transformer, "Look for a person in the bedroom and say the time",
                      world=ARENA)
    assert isinstance(outcome, Plan)
    assert outcome.assumed == ("taking it, as you said, that someone is in the bedroom",)


def test_telling_after_a_search_goes_to_the_one_found(transformer):
    outcome = request(transformer, "Go to the kitchen, find a person and tell the time",
                      world=ARENA)
    assert outcome.steps[-1].action == "tell(someone_1,time)"
    assert outcome.assumed == ("taking it that someone is in the kitchen, where you sent me",)


def test_talking_to_a_thing_is_a_mismatch(transformer):
    outcome = request(transformer, "Look for a paprika in the dining room and speak what day "
                      "is today", world=ARENA)
    assert isinstance(outcome, RequestError)
    assert outcome.reason == "'a paprika' is a thing, but 'speak' needs a person as its recipient"


def test_a_room_as_destination_asks_where_in_it(transformer):
    outcome = request(transformer, "Get the orange from the dining table and take it to the "
                      "living room", world=ARENA)
    assert isinstance(outcome, Clarification)
    assert outcome.question == ("Where in the living room should I put it: on the bookcase "
                                "or the end table?")
    assert outcome.candidates == ("bookcase", "end_table")


def test_culprits_are_a_minimal_core_of_the_taught_sentences(transformer):
    outcome = request(transformer, "Go to the kitchen.", world=EXAMPLES / "two_beers",
                      teach=("Do not push the button.", "Do not open the kitchen door.",
                             "Nothing may fall."))
    assert isinstance(outcome, Infeasible)
    taught = [c.sentence for c in outcome.culprits if c.sentence]
    assert taught == ["Do not open the kitchen door."]


@pytest.mark.parametrize("taught", ["Bring me the can.", "Where is the can?"])
def test_a_task_or_question_given_as_knowledge_is_refused(transformer, taught):
    # Before, "--teach 'Bring me the can.'" became a second goal and the plan delivered a
    # can nobody asked for, with exit 0.
    with pytest.raises(KejiaError, match="not knowledge: --teach takes information"):
        request(transformer, "Give Jim the green can.", teach=[taught])


def test_two_task_sentences_are_both_done(transformer):
    """Side by side, two sentences' goal rules would be met by either: both are asked for."""
    found = request(transformer, "Bring me the sponge. Put the apple on the desk.",
                    world=EXAMPLES / "gpsr_arena")
    assert isinstance(found, Plan), found
    final = set(found.final_state)
    assert "holds(with(sponge,user))" in final and "holds(on(apple,desk))" in final, final
