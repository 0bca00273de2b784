"""The dialogue session without the UI: teaching, planning, questions, Why, retraction."""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.kb.store import open_kb
from kejia.planner.outcomes import Plan
from kejia.transform.engine import Transformer
from kejia.workbench.dialogue.session import Session, builtin_world

RULE = ("An object will fall if it is on the sticking-out end of a board and there is nothing "
        "on the other end of the board.")
NORM = "Nothing may fall."
TASK = "Put the green can on the table."
PAPER_PLAN = ["pick_up(red_can)", "put_on(red_can,table1)", "pick_up(green_can)",
              "put_on(green_can,table1)"]
ON_END2 = "The green can is on end2, an end of board1."
EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


@pytest.fixture()
def start(tmp_path: Path, transformer: Transformer):
    """Open a session on a KB folder (created with a world the first time)."""
    opened: list[Session] = []

    def open_session(world: Path | None = None, name: str = "kb") -> Session:
        for session in opened:
            session.close()
        session = Session(open_kb(tmp_path / name, world, builtin_world()), transformer)
        opened.append(session)
        return session

    yield open_session
    for session in opened:
        session.close()


def actions(reply) -> list[str]:
    assert reply.kind == "plan", reply.text
    assert isinstance(reply.outcome, Plan)
    return [step.action for step in reply.outcome.steps]


def test_the_paper_balance_session_survives_a_restart_and_undo(start) -> None:
    session = start()
    assert actions(session.say(TASK)) == PAPER_PLAN[2:]
    assert session.say(RULE).kind == "learned"
    assert session.say(NORM).kind == "learned"
    assert actions(session.say(TASK)) == PAPER_PLAN
    reopened = start()
    assert [e.text for e in reopened.kb.active] == [RULE, NORM]
    assert actions(reopened.say(TASK)) == PAPER_PLAN
    undone = reopened.say("Forget the last sentence.")
    assert undone.kind == "forgotten" and NORM in undone.text
    assert actions(reopened.say(TASK)) == PAPER_PLAN[2:]
    assert start().kb.active[0].text == RULE  # the undo was saved too


def test_a_contradiction_is_refused_with_its_sentences_and_facts_and_loses_nothing(start) -> None:
    session = start()
    session.say(RULE)
    session.say(NORM)
    session.say("There is a red can on the table.")  # unrelated: not a culprit
    refused = session.say("The green can is on the table.")
    assert refused.kind == "refused" and refused.exit_code == 1
    assert [c["id"] for c in refused.conflicts if c["sentence"]] == [1, 2]
    facts = [c["fact"] for c in refused.conflicts if c["fact"]]
    assert facts == ["holds(on(red_can,end1),0)"]
    assert "world.yaml:15" in refused.text  # the red can's line in the world file
    assert len(session.kb.active) == 3
    assert "contradicts" in session.say("Why?").text
    assert session.say("Where is the green can?").text == ON_END2


def test_teaching_where_a_thing_is_moves_it_and_forgetting_moves_it_back(start) -> None:
    session = start()
    learned = session.say("The green can is on the table.")
    assert learned.kind == "learned"
    assert [(p.thing, p.relation, p.place) for p in learned.entries[0].placements] == [
        ("green_can", "on", "table1")]
    assert session.say("Where is the green can?").text == "The green can is on the table (table1)."
    assert session.say("Is the green can on the table?").text == "Yes."
    assert session.say("What is on the table?").text == "On the table: green can."
    assert session.say("Forget that the green can is on the table.").kind == "forgotten"
    assert session.say("Where is the green can?").text == ON_END2
    assert session.say("Is the green can on the table?").text == "Not as far as I know."
    assert session.say("What is on the board?").text == "On the board: green can and red can."
    assert session.say("Where is the red can?").text == (
        "The red can is on end1, the sticking-out end of board1.")
    missing = session.say("Forget that the red can is on the table.")
    assert missing.kind == "nothing" and "I was not told that" in missing.text


def test_questions_about_people_rooms_and_doors(start) -> None:
    session = start(EXAMPLES / "two_beers")
    assert session.say("Who is in the living room?").text == "In the living room: jim."
    assert session.say("Where is Jim?").text == "Jim is in the living room."
    assert session.say("Where is the beer?").text == "The beer is on the table (table1)."
    assert session.say("Is the kitchen door open?").text == "Not as far as I know."
    assert session.say("The kitchen door is open.").kind == "learned"
    assert session.say("Is the kitchen door open?").text == "Yes."


def test_contradicting_an_earlier_sentence_names_it(start) -> None:
    session = start(EXAMPLES / "two_beers")
    assert session.say("The kitchen door is open.").kind == "learned"
    refused = session.say("The kitchen door is not open.")
    assert refused.kind == "refused"
    assert [c["sentence"] for c in refused.conflicts] == ["The kitchen door is open."]


def test_why_names_the_sentences_that_shape_the_plan_and_not_the_others(start) -> None:
    session = start()
    for sentence in (RULE, "There is a red can on the table.", NORM):
        session.say(sentence)
    session.say(TASK)
    why = session.say("Why?")
    assert why.kind == "explanation"
    assert "[1]" in why.text and "[3]" in why.text and "[2]" not in why.text
    assert "without it: pick_up(green_can), put_on(green_can,table1)" in why.text


def test_a_question_back_is_answered_by_the_next_turn_even_after_a_restart(start) -> None:
    session = start(EXAMPLES / "general_service")
    asked = session.say("Bring me the can.")
    assert asked.kind == "clarify" and "can1 (red) or can2 (green)" in asked.text
    answered = start().say("the red one")
    assert "pick_up(can1)" in actions(answered)


def test_an_impossible_task_is_explained(start) -> None:
    session = start(EXAMPLES / "general_service")
    reply = session.say("Give Jim the fridge.")
    assert reply.kind == "infeasible"
    assert "only small objects can be picked up, and the fridge is large" in reply.text
    assert "only small objects" in session.say("Why?").text


def test_a_prohibition_that_makes_a_task_impossible_is_named_by_its_kb_id(start) -> None:
    session = start(EXAMPLES / "two_beers")
    assert session.say("Do not open the kitchen door.").kind == "learned"  # a prohibition
    reply = session.say("Go to the kitchen.")
    assert reply.kind == "infeasible"
    assert [c.get("id") for c in reply.conflicts if c["sentence"]] == [1]
    assert "closed(kitchen_door)" in [c["fact"] for c in reply.conflicts]
    session.say("Forget that do not open the kitchen door.")
    assert session.say("Go to the kitchen.").kind == "plan"


def test_switching_a_sentence_off_and_on(start) -> None:
    session = start()
    session.say(RULE)
    session.say(NORM)
    assert session.switch(2, False).kind == "switched"
    assert actions(session.say(TASK)) == PAPER_PLAN[2:]
    assert session.switch(2, True).kind == "switched"
    assert actions(session.say(TASK)) == PAPER_PLAN


def test_switching_on_a_sentence_that_now_contradicts_is_refused(start) -> None:
    session = start()
    session.say(RULE)
    session.say(NORM)
    session.switch(2, False)
    session.say("The green can is on the table.")
    refused = session.switch(2, True)
    assert refused.kind == "refused"
    assert session.kb.entry(2).status == "off"


def test_invented_constants_get_fresh_names_across_sentences(start) -> None:
    session = start()
    first = session.say("There is a red can on the table.")
    second = session.say("There is a red can on the board.")
    assert "red_can_1" in first.entries[0].asp
    assert "red_can_2" in second.entries[0].asp and "red_can_1" not in second.entries[0].asp
    assert session.say("There is a red can on the table.").kind == "known"


@pytest.mark.parametrize("text, where", [
    ("Put the tabel on it", "1:9: unknown word 'tabel'"),
    ("#script (python) import os #end.", "unexpected character '#'"),
    ("The can is", "1:"),
    ("Nothing may fall.\x07", "1:"),
    ("x " * 2500, "characters; one turn takes at most"),
    ("   ", "say a sentence"),
])
def test_bad_input_is_an_error_that_teaches_nothing(start, text: str, where: str) -> None:
    session = start()
    reply = session.say(text)
    assert reply.kind == "error" and reply.exit_code == 2
    assert where in reply.text
    assert session.kb.entries == []


def test_undo_with_nothing_to_undo(start) -> None:
    assert start().say("Undo.").kind == "nothing"


def test_a_kb_keeps_its_world(start) -> None:
    start(EXAMPLES / "two_beers")
    with pytest.raises(Exception, match="keeps its world"):
        start(EXAMPLES / "general_service")


def test_forgetting_what_keeps_the_knowledge_consistent_is_refused(start) -> None:
    session = start()
    for sentence in (RULE, NORM, "The red can is on the table.", "The green can is on the table."):
        assert session.say(sentence).kind == "learned", sentence
    refused = session.say("Forget that the red can is on the table.")
    assert refused.kind == "refused"  # the red can would be back on the end, and fall
    assert "I cannot forget [3]" in refused.text
    assert [c["id"] for c in refused.conflicts if c["sentence"]] == [1, 2, 4]
    assert session.kb.entry(3).active
    assert session.switch(3, False).kind == "refused"


def test_a_sentence_that_moved_a_thing_is_named_as_the_culprit(start) -> None:
    session = start(EXAMPLES / "two_beers")
    session.say("Jim is in the kitchen.")
    refused = session.say("Jim is not in the kitchen.")
    assert refused.kind == "refused"
    assert [c["id"] for c in refused.conflicts if c["sentence"]] == [1]
    assert not [c for c in refused.conflicts if c["fact"]]  # not the world file's line


def test_one_turn_invents_distinct_names_and_teaches_a_sentence_once(start) -> None:
    session = start()
    two = session.say("There is a cup on the table. There is a cup on the board.")
    assert [e.asp.split(")")[0] for e in two.entries] == ["cup(cup_1", "cup(cup_2"]
    assert len(session.say("Nothing may fall. Nothing may fall.").entries) == 1


def test_saying_a_switched_off_sentence_again_switches_it_on(start) -> None:
    session = start()
    session.say(NORM)
    session.switch(1, False)
    again = session.say(NORM)
    assert again.kind == "switched" and [e.id for e in session.kb.active] == [1]


def test_forget_the_last_sentence_forgets_and_undo_reverts_the_last_change(start) -> None:
    session = start()
    session.say(RULE)
    session.say(NORM)
    assert session.say("Forget that nothing may fall.").kind == "forgotten"
    last = session.say("Forget the last sentence.")
    assert last.kind == "forgotten" and RULE in last.text
    assert session.say("Undo.").kind == "undone"
    assert [e.id for e in session.kb.active] == [1]
    assert "asked me to" in session.say("Why?").text
    again = session.say("Forget that nothing may fall.")
    assert again.kind == "nothing" and "already forgotten" in again.text


def test_a_turn_is_taken_in_the_order_said(start) -> None:
    session = start()
    reply = session.say("Where is the green can? The green can is on the table.")
    assert reply.text.splitlines()[0] == ON_END2
    assert "Learned [1]" in reply.text


def test_furniture_stays_and_a_thing_is_only_put_where_it_fits(start) -> None:
    session = start(EXAMPLES / "general_service")
    for sentence in ("The counter is in the living room.", "The red can is in the fridge.",
                     "The red can is on the green can."):
        reply = session.say(sentence)
        assert reply.kind == "learned" and reply.entries[0].placements == (), sentence
    assert session.say("Where is the red can?").text == "The red can is on the counter (counter1)."


def test_a_negative_answer_exits_1(start) -> None:
    session = start()
    assert session.say("Is the green can on the table?").exit_code == 1
    assert session.say("Is the green can on the board?").exit_code == 0
    where = session.say("Where is the green can?")
    assert where.answers == ["end2"]


def test_information_about_nothing_in_the_world_says_so(start) -> None:
    reply = start().say("The door is open.")
    assert reply.kind == "learned" and "nothing in this world is the door" in reply.text


def test_a_thing_said_to_exist_can_be_found_and_fetched_until_forgotten(start) -> None:
    session = start(EXAMPLES / "general_service")
    learned = session.say("There is a red cup on the counter.")
    assert learned.entries[0].placements[0].sorts == ("cup", "red")
    assert session.say("Where is the cup?").text == "The cup is on the counter (counter1)."
    assert "pick_up(red_cup_1)" in actions(session.say("Bring me the cup."))
    start()  # a restart keeps it
    session = start()
    assert "pick_up(red_cup_1)" in actions(session.say("Bring me the cup."))
    session.say("Forget that there is a red cup on the counter.")
    assert session.say("Bring me the cup.").kind == "unknown_referent"


def test_a_cancelled_plan_is_said_so_and_why_does_not_plan_again(start) -> None:
    import threading

    session = start(EXAMPLES / "gpsr_arena")
    replies = []
    task = ("Put the cloth on the dining table and put the sponge on the bookcase and put the "
            "fork on the side table and put the apple on the desk.")
    worker = threading.Thread(target=lambda: replies.append(session.say(task)))
    worker.start()
    while not session.busy.is_set() and worker.is_alive():  # wait until it solves
        threading.Event().wait(0.01)
    session.cancel()
    worker.join(timeout=30)
    assert replies[0].kind == "unknown" and "ancelled" in replies[0].text
    why = session.say("Why?")
    assert why.kind == "explanation" and "You cancelled" in why.text and why.time_s < 1


def test_why_after_no_plan_within_the_limits_says_so_and_does_not_plan_again(start) -> None:
    session = start(EXAMPLES / "gpsr_arena")
    session.max_steps = 2  # the chips need four steps
    assert session.say("Bring me the potato chips.").kind == "unknown"
    why = session.say("Why?")
    assert why.kind == "explanation" and why.time_s < 1
    assert "no plan within 2 steps" in why.text and "does not prove there is none" in why.text


def test_a_pronoun_takes_its_meaning_from_the_turn_before(start) -> None:
    session = start(EXAMPLES / "general_service")
    session.say("There is a red cup on the counter.")
    fetched = session.say("Bring it to me.")
    assert fetched.text.startswith("(taking 'it' as the red cup)")
    assert "pick_up(red_cup_1)" in actions(fetched)
    session.say("Where is Jim?")
    given = session.say("Bring him the green can.")
    assert given.text.startswith("(taking 'him' as Jim)")
    assert "pick_up(can2)" in actions(given)
    taught = session.say("The red can is on the counter. It may not fall.")
    assert [e.text for e in taught.entries] == ["The red can is on the counter.",
                                                "The red can may not fall."]
    again = session.say("Bring it to me.")  # the turn before, as understood
    assert again.text.startswith("(taking 'it' as the red can)")


def test_a_pronoun_with_nothing_before_it_stays_an_error(start) -> None:
    reply = start().say("Bring it to me.")
    assert reply.kind == "error" and "has nothing to refer to" in reply.text


def test_a_thing_brought_to_someone_is_handed_to_them_not_to_whoever_is_near(start) -> None:
    session = start(EXAMPLES / "general_service")
    assert actions(session.say("Give Jim the green can."))[-1] == "hand_over(can2,jim)"
    assert actions(session.say("Bring me the red can."))[-1] == "hand_over(can1,user)"


def test_why_names_a_taught_thing_the_task_needs_and_not_one_beside_it(start) -> None:
    session = start(EXAMPLES / "general_service")
    for sentence in ("There is a red cup on the counter.", "There is a blue cup on the counter.",
                     "Do not open the fridge."):
        assert session.say(sentence).kind == "learned"
    assert "pick_up(red_cup_1)" in actions(session.say("Bring me the red cup."))
    why = session.say("Why?")
    assert "[1]" in why.text and "without it: there is no red cup here" in why.text
    assert "[2]" not in why.text and "[3]" not in why.text  # beside it; not in the way


def test_why_does_not_name_causal_rules_the_plan_does_not_depend_on(start) -> None:
    # without the norm, nothing forbids the fall: the rules conclude, but nothing reads it
    session = start()
    session.say(RULE)
    session.say("A heavy red cup will fall if it is on the sticking-out end of a board.")
    session.say(TASK)
    why = session.say("Why?")
    assert why.kind == "explanation" and "needs none of the sentences" in why.text
