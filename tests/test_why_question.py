"""``Why?`` after a question: the sentences without which the answer would differ.

One program answers for every sentence at once (why_question.py); what it says must be
what asking the question again without each sentence says.
"""

from __future__ import annotations

import re

import pytest

from kejia.kb.store import open_kb
from kejia.transform.engine import Transformer
from kejia.workbench.dialogue import why_question
from kejia.workbench.dialogue.session import Session, builtin_world

TAUGHT = ("The green can is on the table.", "The door is not open.",
          "There is a red cup on the table.", "Nothing may fall.", "The red can is heavy.",
          "There is a blue cup on the board.")
QUESTIONS = ("Where is the green can?", "Is the door open?", "What is on the table?",
             "Is the red can heavy?", "Where is the red cup?", "What is on the board?",
             "Is the green can on the table?")


@pytest.fixture()
def session(tmp_path, transformer: Transformer):
    made = Session(open_kb(tmp_path / "kb", None, builtin_world()), transformer)
    for sentence in TAUGHT:
        assert made.say(sentence).kind == "learned"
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


@pytest.mark.parametrize("question", QUESTIONS)
def test_why_after_a_question_names_what_asking_without_each_sentence_finds(
        session, question) -> None:
    expected = _asked_without_each(session, question)
    answer = session.say(question)
    why = session.say("Why?")
    assert why.kind == "explanation" and why.text.startswith(answer.text)
    named = dict(re.findall(r"\[(\d+)\] .*?  \(without it: (.*)\)$", why.text, re.M))
    assert {int(i): text for i, text in named.items()} == expected
    assert "I checked" not in why.text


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
    calls = []
    real = why_question.dependence

    def dependence(*arguments, **keywords):  # type: ignore[no-untyped-def]
        calls.append(real(*arguments, **keywords))
        return calls[-1]

    monkeypatch.setattr(why_question, "dependence", dependence)
    monkeypatch.setattr(Session, "bounded", lambda self, call, limits=None: call())
    session.say("Is the red can heavy?")
    why = session.say("Why?")
    heavy = next(e.id for e in session.kb.active if e.text == "The red can is heavy.")
    assert f"[{heavy}] The red can is heavy.  (without it: Not as far as I know.)" in why.text
    assert heavy in calls[0].without and heavy not in asked_again
    moved = next(e.id for e in session.kb.active if e.text.startswith("The green can"))
    assert asked_again == [moved]  # the one that moved a thing the world file placed
