"""Costs that stay flat: long batches and large KBs keep nothing they do not need."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from kejia.kb.store import Placement
from kejia.kb.world import load_world
from kejia.transform.validation import Validator
from kejia.workbench.bench import costs
from kejia.workbench.cli import main
from kejia.workbench.dialogue.session import builtin_world, open_session


def test_the_validation_control_does_not_keep_the_sentences_it_was_given() -> None:
    """After a thousand sentences the Control holds a few dozen, not all of them.

    Grounding a part costs more the more parts a Control holds, so keeping them all
    made a long ``transform --file`` slower with every line.
    """
    validator = Validator()
    for n in range(1000):
        assert validator.check(f"fact_{n}(a).", "test") == []
    control = validator._control
    assert control is not None
    held = sum(1 for _ in control.symbolic_atoms)
    assert 0 < held <= 64


def test_a_refused_sentence_after_a_long_batch_still_names_its_error() -> None:
    """The replaced Controls still refuse what clingo refuses, with its message."""
    validator = Validator()
    for n in range(100):
        validator.check(f"fact_{n}(a).", "test")
    messages = validator.check("p(X) :- not q(X).", "test")
    assert any("unsafe" in m for m in messages)
    assert validator.check("fact(b).", "test") == []


def _things(folder: Path, count: int = 1000) -> Path:
    """A world of a book and `count - 1` cups on one table."""
    lines = ["schema: 1", "rooms: [living_room, kitchen]", "robot: {at: living_room, hands: 2}",
             "user: {at: living_room}", "furniture:",
             "  - {id: table1, sort: table, at: kitchen}", "objects:",
             "  - {id: book1, sort: book, size: small, on: table1}",
             *(f"  - {{id: cup{i}, sort: cup, color: blue, size: small, on: table1}}"
               for i in range(count - 1))]
    path = folder / f"things{count}.yaml"
    path.write_text("\n".join(lines) + "\n")
    return path


def _teach(capsys: pytest.CaptureFixture[str], *arguments: str) -> tuple[int, str, float]:
    start = time.monotonic()
    with pytest.raises(SystemExit) as exited:
        main(["teach", *arguments])
    out, err = capsys.readouterr()
    return int(exited.value.code or 0), out + err, time.monotonic() - start


def test_teaching_a_large_kb_is_bounded_by_the_time_limit(tmp_path, capsys) -> None:
    """Teaching into a world of a thousand things answers within --time-limit, untaught."""
    kb = ["--kb", str(tmp_path / "kb")]
    assert _teach(capsys, *kb, "--world", str(_things(tmp_path)), "Undo.")[0] == 1  # made
    code, out, took = _teach(capsys, *kb, "--time-limit", "1", "There is a red cup on the table.")
    assert code == 1 and "no answer within 1 s" in out and "Nothing was changed." in out
    code, out, opening = _teach(capsys, *kb, "Undo.")  # the cost of opening the KB alone
    assert code == 1 and "nothing to undo" in out.lower()
    assert took < opening + 1 + 10  # before: 33 s, and taught (the margin is for a busy machine)


def test_many_moves_at_once_make_the_world_that_one_after_the_other_makes() -> None:
    """World.placed (one build of the facts) equals the moves applied one by one."""
    base = load_world(builtin_world())
    moves = [Placement("cup_1", "on", "table1", ("cup", "red")),
             Placement("green_can", "on", "table1"),
             Placement("cup_2", "on", "end2", ("cup",)),
             Placement("cup_1", "on", "end1")]  # moved again: the last move counts
    one_by_one = base
    for move in moves:
        one_by_one = move.applied(one_by_one)
    at_once = base.placed([(m.thing, m.place, m.sorts) for m in moves])
    assert at_once.asp() == one_by_one.asp()
    assert "holds(on(cup_1,end1),0)." in at_once.asp()
    assert (at_once.things, at_once.unary, at_once.unplaced) == \
        (one_by_one.things, one_by_one.unary, one_by_one.unplaced)


@pytest.mark.slow  # filling the KB takes a while
def test_a_contradiction_in_a_large_kb_is_refused_naming_its_sentences(tmp_path) -> None:
    """Among 300 sentences the two that conflict are named, within the turn's limit.

    Before, finding them grounded the KB once per taught sentence, past the limit.
    """
    session = open_session(tmp_path / "kb", time_limit=20)
    try:
        others = [s for s in costs.generated(900) if "fall" not in s and " can " not in s][:300]
        costs._filled(session, [costs.RELEVANT[0], *others, costs.RELEVANT[1]])
        refused = session.say("The green can is on the table.")
        assert refused.kind == "refused", refused.text
        named = [c["sentence"] for c in refused.conflicts if c["sentence"]]
        assert named == list(costs.RELEVANT)
        assert len(session.kb.active) == 302
    finally:
        session.close()
