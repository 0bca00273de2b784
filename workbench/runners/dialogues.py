"""Example dialogues: turns said to a fresh KB, and what each should give.

    world: world.yaml
    turns:
      - say: Nothing may fall.
        expect: {kind: learned}
      - restart: true                      # close the KB and open it again
      - say: Put the green can on the table.
        expect: {kind: plan, actions: [...], text: "a part of the reply",
                 conflicts: [1, 2]}        # ids of the taught sentences named

`kejia run examples/NAME` runs an example's dialogue.yaml after its scenario.yaml, in a
temporary KB folder; tests/test_examples.py runs every one in CI.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from kejia.grammar._yaml import LineDict, LineList, load_yaml_file
from kejia.grammar.errors import KejiaError
from kejia.kb.store import open_kb
from kejia.planner.outcomes import Plan
from kejia.transform.engine import Transformer
from kejia.workbench.dialogue.session import Reply, Session, builtin_world

DIALOGUE = "dialogue.yaml"
_EXPECT = ("kind", "actions", "text", "conflicts")


@dataclass(frozen=True)
class Turn:
    """One turn of an example dialogue: what is said (or a restart) and what to expect."""

    source: str
    say: str | None
    expect: dict[str, Any]


def load_dialogue(folder: Path) -> tuple[Path, list[Turn]]:
    """The world file and the turns of an example folder's dialogue.yaml."""
    path = folder / DIALOGUE
    document = load_yaml_file(path)
    if not isinstance(document, LineDict) or not isinstance(document.get("turns"), LineList):
        raise KejiaError(f"{path}:1: a dialogue has 'world' and a list of 'turns'")
    turns = []
    for spec, line in zip(document["turns"], document["turns"].item_lines, strict=True):
        where = f"{path}:{line}"
        if isinstance(spec, LineDict) and spec.get("restart") is True and len(spec) == 1:
            turns.append(Turn(where, None, {}))
            continue
        if not isinstance(spec, LineDict) or not isinstance(spec.get("say"), str):
            raise KejiaError(f"{where}: a turn is 'say: …' (with 'expect: {{…}}') or "
                             "'restart: true'")
        expect = spec.get("expect") or {}
        unknown = [k for k in expect if k not in _EXPECT]
        if not isinstance(expect, dict) or unknown:
            raise KejiaError(f"{where}: unknown expectation {unknown[:1]}; known: "
                             + ", ".join(_EXPECT))
        turns.append(Turn(where, spec["say"], dict(expect)))
    return folder / str(document.get("world", "world.yaml")), turns


def differences(turn: Turn, reply: Reply) -> list[str]:
    """What the reply gets wrong against the turn's expectations (empty: all met)."""
    expect = turn.expect
    found = []
    if "kind" in expect and reply.kind != expect["kind"]:
        found.append(f"kind {reply.kind}, expected {expect['kind']}: {reply.text}")
    if "actions" in expect:
        plan = reply.outcome
        actions = [s.action for s in plan.steps] if isinstance(plan, Plan) else []
        if actions != list(expect["actions"]):
            found.append(f"actions {actions}, expected {list(expect['actions'])}")
    if "text" in expect and str(expect["text"]) not in reply.text:
        found.append(f"reply {reply.text!r} lacks {expect['text']!r}")
    if "conflicts" in expect:
        named = [c.get("id") for c in reply.conflicts if c.get("sentence")]
        if named != list(expect["conflicts"]):
            found.append(f"conflicting sentences {named}, expected {list(expect['conflicts'])}")
    return found


def run_dialogue(transformer: Transformer, world_file: Path, turns: list[Turn]
                 ) -> list[tuple[Turn, Reply | None]]:
    """Say each turn to a fresh KB in a temporary folder; restarts reopen it."""
    results: list[tuple[Turn, Reply | None]] = []
    with tempfile.TemporaryDirectory(prefix="kejia-dialogue-") as folder:
        kb_folder = Path(folder) / "kb"
        session = Session(open_kb(kb_folder, world_file, builtin_world()), transformer)
        try:
            for turn in turns:
                if turn.say is None:
                    session.close()
                    session = Session(open_kb(kb_folder, None, builtin_world()), transformer)
                    results.append((turn, None))
                else:
                    results.append((turn, session.say(turn.say)))
        finally:
            session.close()
    return results
