"""A world file's ``facts:`` and numbers are checked for what they can do in clingo.

Each case was accepted before: intervals and pools grounded into millions of facts (over
60 s, 2.7 GB for ``big(1..100000000).``), a 40-digit number became ``p(-834729262)``,
terms 3,000 deep and ``hands: 2.0`` crashed with exit 3, and ``holds/2`` facts let a file
put a thing in two places.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from kejia.kb.world import WorldError, load_world

WORLD = """\
schema: 1
rooms: [kitchen]
robot: {at: kitchen, hands: 2}
user: {at: kitchen}
objects:
  - {id: can1, sort: can, at: kitchen}
facts: |
  heavy(can1).
  %s
"""


def _load(tmp_path: Path, text: str):
    (tmp_path / "world.yaml").write_text(text, encoding="utf-8")
    return load_world(tmp_path)


@pytest.mark.parametrize(("fact", "message"), [
    ("big(1..100000000).", "an interval"),
    ("q(1;2).", "a pool"),
    ("p(1234567890123456789012345678901234567890).", "beyond clingo's range"),
    ("p(" + "f(" * 3000 + "1" + ")" * 3000 + ").", "nested more than 20 deep"),
    ("holds(on(can1,can1),0).", "where things are is said with on:, in: and at:"),
    ("holds(lit(lamp1),3).", "what holds at time 0 only"),
    ("occurs(goto(kitchen),1).", "occurs/2 is the planner's own predicate"),
    ("kejia_goal_reachable.", "the planner's own predicate"),
])
def test_facts_that_could_blow_up_or_lie_are_refused_with_their_line(tmp_path, fact, message):
    with pytest.raises(WorldError) as caught:
        _load(tmp_path, WORLD % fact)
    assert "world.yaml:9:" in str(caught.value) and message in str(caught.value)


def test_plain_facts_and_numbers_in_range_pass(tmp_path):
    world = _load(tmp_path, WORLD % "weight(can1,2147483647). part(can1,lid(red)). "
                  "holds(lit(can1),0).")
    asp = world.asp()
    assert "weight(can1,2147483647)." in asp and "part(can1,lid(red))." in asp
    assert "holds(lit(can1),0)." in asp  # a substrate's own fluent has no key


@pytest.mark.parametrize("hands", ["2.0", "true", "'2'"])
def test_hands_that_are_no_whole_number_are_exit_2(tmp_path, cli, hands):
    text = textwrap.dedent(f"""\
        schema: 1
        rooms: [kitchen]
        robot: {{at: kitchen, hands: {hands}}}
        user: {{at: kitchen}}
        """)
    (tmp_path / "world.yaml").write_text(text, encoding="utf-8")
    done = cli("world", "show", str(tmp_path))
    assert done.returncode == 2, done.stderr
    assert "world.yaml:3: 'hands' must be 1 or 2" in done.stderr
