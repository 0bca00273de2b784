"""Teaching checks what a sentence reaches, not the whole KB (issue 14, point 4).

A sentence taught into a KB known to be consistent grounds only the constraints it can
make fail and what they read: the same handful of rules in a KB of 10 sentences as in
one of 200. Contradictions are still found, and the answer is the whole check's.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.planner import worker
from kejia.workbench.bench import costs
from kejia.workbench.dialogue import reach, snapshot
from kejia.workbench.dialogue.session import open_session

FALL = ("An object will fall if it is on the sticking-out end of a board and there is "
        "nothing on the other end of the board.")


@pytest.fixture
def in_process(monkeypatch: pytest.MonkeyPatch) -> None:
    """Run the check in this process, so what it grounded can be read here."""
    monkeypatch.setattr(worker, "_inside", True)


def _grounded_teaching(folder: Path, size: int, sentence: str) -> dict[str, int]:
    session = open_session(folder, time_limit=120)
    try:
        costs._filled(session, costs.generated(size, costs._unrelated))  # no other can
        assert session.say("The red can is on the board.").kind == "learned"  # known now
        reply = session.say(sentence)
        assert reply.kind == "learned", reply.text
        return dict(reach.last_check)
    finally:
        session.close()


@pytest.mark.usefixtures("in_process")
def test_a_move_grounds_the_same_few_rules_in_a_small_and_a_large_kb(tmp_path) -> None:
    small = _grounded_teaching(tmp_path / "small", 10, "The green can is on the table.")
    large = _grounded_teaching(tmp_path / "large", 200, "The green can is on the table.")
    assert large["program"] > small["program"] + 300  # the KB did grow
    assert large["rules"] == small["rules"] <= 5  # the board-end rule and what it reads


@pytest.mark.usefixtures("in_process")
def test_a_causal_rule_no_constraint_reads_grounds_nothing(tmp_path) -> None:
    found = _grounded_teaching(tmp_path / "kb", 100,
                               "A heavy red cup will break if it is on a table.")
    assert found["constraints"] == 0 and found["rules"] == 0


@pytest.mark.usefixtures("in_process")
def test_a_contradiction_is_still_found_by_what_the_move_reaches(tmp_path) -> None:
    session = open_session(tmp_path / "kb", time_limit=120)
    try:
        for sentence in (FALL, "Nothing may fall."):
            assert session.say(sentence).kind == "learned"
        reply = session.say("The green can is on the table.")  # the counterweight goes
        assert reply.kind == "refused", reply.text
        assert "Nothing may fall." in reply.text and reach.last_check["constraints"] >= 1
        assert session.say("The red can is on the table.").kind == "learned"
    finally:
        session.close()


def test_the_reached_check_agrees_with_the_whole_check_on_every_move(tmp_path) -> None:
    """Each thing of the balance world put on each place: both checks give one answer."""
    session = open_session(tmp_path / "kb", time_limit=120)
    try:
        for sentence in (FALL, "Nothing may fall."):
            assert session.say(sentence).kind == "learned"
        world = session.world()
        taught = [k for _, k in session.items()]
        assert snapshot.satisfiable(world, [k.translation for k in taught])
        from kejia.kb.store import Placement

        tried = 0
        for thing in ("red_can", "green_can"):
            for place in ("table1", "end1", "end2", "board1"):
                if place not in world.things:
                    continue
                placed = Placement(thing, *world.placement(thing, place))
                moved = placed.applied(world)
                whole = snapshot.satisfiable(moved, [k.translation for k in taught])
                fast = reach.still_consistent(moved, [k.translation for k in taught], [],
                                              placed.signatures())
                assert fast == whole, (thing, place)
                tried += 1
        assert tried >= 2
    finally:
        session.close()
