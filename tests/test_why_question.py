"""``Why?`` after a question: the sentences without which the answer would differ.

One program answers for every sentence at once (why_question.py); what it says must be
what asking the question again without each sentence says.
"""

from __future__ import annotations

import re

import pytest

from kejia.kb.store import open_kb
from kejia.transform.engine import Transformer
from kejia.workbench.dialogue import snapshot, why_question
from kejia.workbench.dialogue.session import Session, builtin_world

TAUGHT = ("The green can is on the table.", "The door is not open.",
          "There is a red cup on the table.", "Nothing may fall.", "The red can is heavy.",
          "There is a blue cup on the board.")
QUESTIONS = ("Where is the green can?", "Is the door open?", "What is on the table?",
             "Is the red can heavy?", "Where is the red cup?", "What is on the board?",
             "Is the green can on the table?")


# without "The red can is heavy." the red can falls: the knowledge has no answer set
BALANCED = ("The red can is heavy.",
            "A can will fall if it is on the sticking-out end of a board and it is not heavy.",
            "Nothing may fall.", "There is a blue cup on the board.",
            "There is a box on the table.", "There is a red cup in the box.")
BALANCED_QUESTIONS = ("Is the red can on the board?", "What is on the board?",
                      "Is the red can heavy?", "Where is the red can?", "What is in the box?",
                      "What is on the table?")
# two answer sets at time 0 (with every sentence, or without the first): the one search
# cannot decide, each sentence is asked again
CYCLES = (("A can is heavy if it is not light.", "A can is light if it is not heavy.",
           "There is a blue cup on the table."),
          ("A can is heavy.", "A can is heavy if it is not light.",
           "A can is light if it is not heavy.", "There is a blue cup on the table."))


def _taught(tmp_path, transformer: Transformer, sentences: tuple[str, ...]) -> Session:
    made = Session(open_kb(tmp_path / "kb", None, builtin_world()), transformer)
    for sentence in sentences:
        assert made.say(sentence).kind == "learned", sentence
    return made


@pytest.fixture()
def session(tmp_path, transformer: Transformer):
    made = _taught(tmp_path, transformer, TAUGHT)
    yield made
    made.close()


def _asked_without_each(session: Session, question: str) -> dict[int, str]:
    """The answers that differ when the question is asked again without each sentence."""
    drs = session.transformer.drs(question)[0]
    first = session.ask(drs).text
    differ = {}
    for entry in session.kb.active:
        session.hidden = entry.id
        try:
            other = session.ask(drs).text
        finally:
            session.hidden = None
        if other != first:
            differ[entry.id] = other
    return differ


def _named_by_why(session: Session, question: str) -> dict[int, str]:
    answer = session.say(question)
    why = session.say("Why?")
    assert why.kind == "explanation" and why.text.startswith(answer.text)
    assert "I checked" not in why.text
    named = dict(re.findall(r"\[(\d+)\] .*?  \(without it: (.*)\)$", why.text, re.M))
    return {int(i): text for i, text in named.items()}


@pytest.mark.parametrize("question", QUESTIONS)
def test_why_after_a_question_names_what_asking_without_each_sentence_finds(
        session, question) -> None:
    assert _named_by_why(session, question) == _asked_without_each(session, question)


def test_why_names_a_sentence_without_which_the_knowledge_has_no_answer(
        tmp_path, transformer: Transformer) -> None:
    # without "The red can is heavy." the red can would fall, which may not be: the
    # knowledge without it has no answer set, and the answer is the one given from none
    session = _taught(tmp_path, transformer, BALANCED)
    try:
        heavy = next(e.id for e in session.kb.active if e.text == BALANCED[0])
        for question in BALANCED_QUESTIONS:
            expected = _asked_without_each(session, question)
            assert _named_by_why(session, question) == expected, question
        assert heavy in _asked_without_each(session, "What is on the board?")
    finally:
        session.close()


def _recorded_dependence(monkeypatch) -> list:  # type: ignore[no-untyped-def]
    """why_question.dependence's results, recorded as Why? computes them."""
    calls = []
    real = why_question.dependence

    def dependence(*arguments, **keywords):  # type: ignore[no-untyped-def]
        calls.append(real(*arguments, **keywords))
        return calls[-1]

    monkeypatch.setattr(why_question, "dependence", dependence)
    return calls


@pytest.mark.parametrize("taught", CYCLES)
def test_knowledge_with_two_answer_sets_is_asked_again_without_each_sentence(
        tmp_path, transformer: Transformer, monkeypatch, taught) -> None:
    session = _taught(tmp_path, transformer, taught)
    calls = _recorded_dependence(monkeypatch)
    monkeypatch.setattr(Session, "bounded", lambda self, call, limits=None: call())
    try:
        for question in ("Is the red can heavy?", "Is the red can light?",
                         "What is on the table?"):
            expected = _asked_without_each(session, question)
            assert _named_by_why(session, question) == expected, question
        assert sorted(calls[-1].again) == sorted(e.id for e in session.kb.active)
    finally:
        session.close()


def test_the_world_without_a_sentence_is_the_world_it_would_be_made_from(session) -> None:
    # a sentence's new things taken out of the world now, not the world made again
    items = session.items()
    base = session.kb.base_world
    introduced = {e.id: {p.thing for p in k.placements} for e, k in items if k.placements
                  and all(p.thing not in base.things for p in k.placements)}
    assert {"red_cup_1"} in introduced.values()  # "There is a red cup on the table."
    for ident, things in introduced.items():
        made = snapshot.world_of(session.kb.base_world, [k for e, k in items if e.id != ident])
        without = session.world().without_things(things)
        assert without.asp() == made.asp() and without.things == made.things
        assert without.unary == made.unary


def test_a_sentence_of_rules_is_decided_by_the_one_program(session, monkeypatch) -> None:
    # "The red can is heavy." moves nothing: it is switched off in the grounded program,
    # not asked again; the sentences that moved things are asked again
    asked_again: list[int] = []
    original = Session.ask

    def ask(self: Session, drs):  # type: ignore[no-untyped-def]
        if self.hidden is not None:
            asked_again.append(self.hidden)
        return original(self, drs)

    monkeypatch.setattr(Session, "ask", ask)
    calls = _recorded_dependence(monkeypatch)
    monkeypatch.setattr(Session, "bounded", lambda self, call, limits=None: call())
    session.say("Is the red can heavy?")
    why = session.say("Why?")
    heavy = next(e.id for e in session.kb.active if e.text == "The red can is heavy.")
    assert f"[{heavy}] The red can is heavy.  (without it: Not as far as I know.)" in why.text
    assert heavy in calls[0].without and heavy not in asked_again
    moved = next(e.id for e in session.kb.active if e.text.startswith("The green can"))
    assert asked_again == [moved]  # the one that moved a thing the world file placed
