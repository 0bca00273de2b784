"""``Why?`` after a plan through a taught procedure, from one program (why_task.py).

A plan through a procedure that is as short as the flat planner's is a shortest plan, so
the guarded program explains it as it does a flat one: what it cites must be what
planning again without each sentence finds, and it plans the task once (the plan
itself), not once more for each sentence. What the task comes to without a sentence
the plan relied on (the pause rule: no plan within the steps; the start button's rule:
the milk cannot be made hot) is found in the same program; a taught rule that concludes
in a step (``ends(heating(X),t)``) counts as one the plan relied on.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from kejia.planner.outcomes import Plan
from kejia.workbench.dialogue.session import Session, open_session
from tests.microwave_case import EFFECT, HOT, ONLY_IF, PAUSE, PROCEDURE, WORLD

OPEN_WHILE = "Do not open the microwave while it is heating."
BREAKFAST = "Heat the milk and bring it to me."


def _taught(folder: Path, *sentences: str) -> Session:
    session = open_session(folder, WORLD)
    for sentence in sentences:
        assert session.say(sentence).kind == "learned", sentence
    return session


def _cited(text: str) -> dict[int, str]:
    """The sentences a Why? cites, each with its "without it" (or how the plan follows it)."""
    return {int(ident): said for ident, said in
            re.findall(r"^  \[(\d+)\] .*\n      (?:without it[:,] )?(.*)$", text, re.M)}


def _planned_again(session: Session, task: str, plan: Plan) -> dict[int, object]:
    """Planned again without each sentence: those whose outcome is no plan as short."""
    found: dict[int, object] = {}
    for entry, _ in session.items():
        other = session.plan(task, without=entry.id)
        if not isinstance(other, Plan) or len(other.steps) != len(plan.steps):
            found[entry.id] = other
    return found


def _counted(monkeypatch: pytest.MonkeyPatch) -> list[int | None]:
    """The sentences Session.plan leaves out from now on (None: the plan itself), in process."""
    calls: list[int | None] = []
    real = Session.plan

    def plan(self: Session, task: str, answer: str | None = None,
             without: int | None = None) -> object:
        calls.append(without)
        return real(self, task, answer, without)

    monkeypatch.setattr(Session, "plan", plan)
    monkeypatch.setattr(Session, "bounded", lambda self, call, limits=None: call())
    return calls


def test_why_after_a_plan_through_a_procedure_cites_what_planning_again_finds(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    session = _taught(tmp_path / "kb", OPEN_WHILE, EFFECT, PAUSE, ONLY_IF, HOT, PROCEDURE)
    plan = session.say(BREAKFAST).outcome
    assert isinstance(plan, Plan) and plan.procedures and plan.lower_bound == len(plan.steps)
    again = _planned_again(session, BREAKFAST, plan)
    calls = _counted(monkeypatch)
    why = session.say("Why?")
    assert calls == [None]  # the plan itself, and the task not planned again without one
    cited = _cited(why.text)
    procedure = next(e.id for e, _ in session.items() if e.text == PROCEDURE)
    assert cited.pop(procedure).startswith("the plan follows it for heat(milk1)")
    again.pop(procedure, None)  # without it 'heat' has no steps: cited as followed instead
    assert sorted(cited) == sorted(again)
    for ident, other in again.items():
        if isinstance(other, Plan):  # a shorter plan: one as short as planning again finds
            assert len(cited[ident].split("), ")) == len(other.steps), ident
        else:  # the outcome's own words: the reason, or no plan within the steps
            assert cited[ident] == other.reason, ident  # type: ignore[attr-defined]
    texts = {e.id: e.text for e, _ in session.items()}
    assert {texts[i] for i in cited} == {EFFECT, PAUSE, ONLY_IF, HOT}
    pause = next(i for i in cited if texts[i] == PAUSE)
    assert cited[pause] == "no plan within 30 steps"
    session.close()


def test_a_flat_plan_names_the_rule_that_ends_the_heating(tmp_path: Path) -> None:
    # without the procedure the plan is the flat planner's: the pause rule concludes
    # ends(heating(…),t) in a step, and without it the door never opens again
    session = _taught(tmp_path / "kb", EFFECT, PAUSE, ONLY_IF, HOT)
    task = "Make the milk hot and bring it to me."
    plan = session.say(task).outcome
    assert isinstance(plan, Plan) and plan.method == "flat"
    assert "push(pause_cancel_button)" in [s.action for s in plan.steps]
    cited = _cited(session.say("Why?").text)
    texts = {e.id: e.text for e, _ in session.items()}
    assert {texts[i]: said for i, said in cited.items()}[PAUSE] == "no plan within 30 steps"
    assert sorted(texts[i] for i in cited) == sorted([EFFECT, PAUSE, ONLY_IF, HOT])
    session.close()


def test_the_horizons_without_a_relied_on_sentence_stop_at_the_planners_last(
        tmp_path: Path) -> None:
    session = _taught(tmp_path / "kb", EFFECT, PAUSE, ONLY_IF, HOT, PROCEDURE)
    session.max_steps = 14  # --max-steps 14: the pause rule's "without it" says so
    assert isinstance(session.say(BREAKFAST).outcome, Plan)
    cited = _cited(session.say("Why?").text)
    texts = {e.id: e.text for e, _ in session.items()}
    assert {texts[i]: said for i, said in cited.items()}[PAUSE] == "no plan within 14 steps"
    session.close()
