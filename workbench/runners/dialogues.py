"""Example dialogues: turns said to a fresh KB, and what each should give.

    world: world.yaml
    turns:
      - say: Nothing may fall.
        expect: {kind: learned}
      - restart: true                      # close the KB and open it again
      - read: manual.txt                   # kejia read of a file beside dialogue.yaml
        expect: {kind: learned, text: "learned 5 sentences"}
      - say: Put the green can on the table.
        expect: {kind: plan, actions: [...], text: "a part of the reply",
                 conflicts: [1, 2]}        # ids of the taught sentences named

`kejia run examples/NAME` runs an example's dialogue.yaml after its scenario.yaml, in a
temporary KB folder, and then each dialogue of another language beside it
(``dialogue.zh.yaml``: the same turns said in Chinese); tests/test_examples.py and
tests/test_zh_dialogues.py run them in CI.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from kejia.grammar._yaml import Checker, load_yaml_file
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
    read: Path | None = None  # a manual to read (kejia read) instead of a sentence


def dialogue_files(folder: Path) -> list[Path]:
    """An example folder's dialogues: dialogue.yaml first, then dialogue.LANG.yaml."""
    main = [folder / DIALOGUE] if (folder / DIALOGUE).is_file() else []
    return main + sorted(p for p in folder.glob("dialogue.*.yaml") if p.is_file())


def load_dialogue(folder: Path, name: str = DIALOGUE) -> tuple[Path, list[Turn]]:
    """The world file and the turns of an example folder's dialogue (dialogue.yaml)."""
    path = folder / name
    check = Checker(str(path), KejiaError)
    document = check.mapping(load_yaml_file(path), 1, "a dialogue", ("world", "turns"),
                             ("turns",), example="{world: world.yaml, turns: [...]}")
    turns = []
    for spec, line in check.items(document["turns"], document.line_of("turns"), "'turns'"):
        where = f"{path}:{line}"
        spec = check.mapping(spec, line, "a turn", example="{say: …, expect: {kind: plan}} or "
                             "{restart: true}")
        if "restart" in spec:
            check.keys(spec, "a restart", ("restart",))
            check.choice(spec["restart"], spec.line_of("restart"), "'restart'", (True,))
            turns.append(Turn(where, None, {}))
            continue
        if "read" in spec:
            check.keys(spec, "a reading", ("read", "expect"), ("read",))
            name = check.text(spec["read"], spec.line_of("read"), "'read'")
            if not (folder / name).is_file():
                raise KejiaError(f"{path}:{spec.line_of('read')}: 'read': no file {name!r} "
                                 f"in {folder} (the manual is read from beside {DIALOGUE})")
            turns.append(Turn(where, f"(read {name})", _expected(check, spec),
                              folder / name))
            continue
        check.keys(spec, "a turn", ("say", "expect"), ("say",))
        turns.append(Turn(where, check.text(spec["say"], spec.line_of("say"), "'say'"),
                          _expected(check, spec)))
    world = check.text(document.get("world", "world.yaml"), document.line_of("world"), "'world'")
    return folder / world, turns


def _expected(check: Checker, spec: Any) -> dict[str, Any]:
    expect = spec.get("expect") or {}
    if expect:
        check.mapping(expect, spec.line_of("expect"), "'expect'", _EXPECT, noun="expectation")
    return dict(expect)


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
                elif turn.read is not None:
                    results.append((turn, _read(session, turn.read)))
                else:
                    results.append((turn, session.say(turn.say)))
        finally:
            session.close()
    return results


def _read(session: Session, manual: Path) -> Reply:
    """A reading of the manual as one turn: learned, or refused if a sentence was."""
    from kejia.workbench.read_command import read_manual

    reading = read_manual(session, manual)
    return Reply("refused" if reading.refused else "learned", reading.text(),
                 f"(read {manual.name})",
                 entries=[session.kb.entry(x.entry) for x in reading.learned
                          if x.entry is not None])
