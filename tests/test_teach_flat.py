"""Teaching one sentence costs the same in a KB of any size (issue 14, point 4).

The work of a turn is counted in Python calls, in one process (the request's worker's
part too): a KB ten times larger must not add a call per sentence it holds.
"""

from __future__ import annotations

import cProfile
import pstats
from pathlib import Path

import pytest

from kejia.kb import atomic
from kejia.kb._errors import KnowledgeBaseError
from kejia.kb.store import TaughtRule, open_kb
from kejia.workbench.bench import costs
from kejia.workbench.dialogue.session import Session, builtin_world, open_session

SMALL, LARGE = 20, 200


def _calls(session: Session, sentence: str) -> int:
    """The Python calls of teaching `sentence` and taking it back (after one warm-up)."""
    for _ in range(2):
        assert session.say(sentence).kind == "learned"
        session.undo()
    profile = cProfile.Profile()
    profile.enable()
    reply = session.say(sentence)
    session.items()  # the list of sentences in force after the change, as the next turn
    session.undo()
    session.items()
    profile.disable()
    assert reply.kind == "learned", reply.text
    return int(pstats.Stats(profile).total_calls)  # type: ignore[attr-defined]


@pytest.mark.parametrize("sentence", costs.PROBES)
def test_a_taught_sentence_costs_no_more_calls_in_a_kb_ten_times_larger(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, sentence: str) -> None:
    monkeypatch.setattr("kejia.planner.worker._inside", True)  # the worker's part here too
    session = open_session(tmp_path / "kb", time_limit=600)
    try:
        made = costs.generated(LARGE)
        costs._filled(session, made[:SMALL])
        small = _calls(session, sentence)
        costs._filled(session, made[SMALL:])
        large = _calls(session, sentence)
    finally:
        session.close()
    # going through the KB once costs at least a call per sentence
    assert large - small < LARGE - SMALL, (small, large)


def test_the_kb_lists_stay_right_when_a_save_fails(tmp_path: Path,
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    """The sentences in force, shown and by id, kept as entries change, also on a rollback."""
    kb = open_kb(tmp_path / "kb", None, builtin_world())
    rule = [TaughtRule("bench_fact(1).", "bench", "")]
    first, second = (kb.add(f"Fact {n}.", "assertion/state", rule, {}) for n in (1, 2))
    kb.set_status(first.id, "off", "off")
    assert [e.id for e in kb.active] == [second.id]
    assert [e.id for e in kb.shown] == [first.id, second.id]

    def full(*_: object, **__: object) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(atomic, "write_atomic_parts", full)
    with pytest.raises(KnowledgeBaseError):
        kb.add("Fact 3.", "assertion/state", rule, {})
    with pytest.raises(KnowledgeBaseError):
        kb.set_status(first.id, "active", "on")
    with pytest.raises(KnowledgeBaseError):
        kb.undo()
    assert [e.id for e in kb.active] == [second.id]
    assert [e.id for e in kb.shown] == [first.id, second.id]
    with pytest.raises(KnowledgeBaseError, match="no taught sentence 3"):
        kb.entry(3)
    monkeypatch.undo()
    third = kb.add("Fact 3b.", "assertion/state", rule, {})
    assert third.id == 3 and kb.entry(3).text == "Fact 3b."
    kb.set_status(first.id, "active", "on")  # back in force, in the order taught
    assert [e.id for e in kb.active] == [first.id, second.id, third.id]
    kb.undo()
    kb.undo()
    assert [e.id for e in kb.active] == [second.id]
    assert [e.text for e in kb.shown] == ["Fact 1.", "Fact 2."]
    kb.close()
    again = open_kb(tmp_path / "kb", None, builtin_world())
    assert [e.id for e in again.active] == [second.id]
    again.close()
