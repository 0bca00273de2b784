"""``kejia read FILE``: learn from a manual, sentence by sentence (issue 12).

A manual is plain text or Markdown: headings (``# …``, ``Title`` underlined, or a line
ending in ``:``), numbered or bulleted steps, notes (``Note:``, ``WARNING:``), tables
(``| Button | Function |``) and paragraphs whose lines wrap. Each sentence is said to the
KB as ``kejia teach`` says it — the same parser, the same checks for contradictions —
with the file and line it was read from as its provenance (``manual.txt:12``, shown by
``kejia kb show`` and "Why?"). A line that teaches nothing is listed for review with the
reason and its line number, never dropped: a heading, a specification, a warning the
language cannot say, a task (a manual's imperative is not obeyed), a dialogue command
("Undo."), a sentence refused as a contradiction.

Numbered steps under a heading such as "To heat food:" form one procedure, said to the KB
as one sentence of the LSNL ("To heat food, open the door …, … and press the start
button.", `procedure_sentence`) with the heading's line as its provenance: learned as a
procedure (rules/transform/procedures.yaml), or listed for review with the parser's
reason; its steps are never carried out.

Text never becomes code: every sentence goes through the LSNL grammar and the
transformation rules, nothing else.
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import sys
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from kejia.grammar.errors import KejiaError
from kejia.workbench.exits import EXIT_NEGATIVE, EXIT_OK
from kejia.workbench.input_lines import read_lines

_HEADING = re.compile(r"^\s{0,3}#{1,6}\s+(?P<text>.*?)\s*#*\s*$")
_UNDERLINE = re.compile(r"^\s*(=+|-{3,})\s*$")
_NUMBERED = re.compile(r"^\s*(?:step\s+)?(?P<number>\d{1,3})[.):]\s+(?P<text>.+)$", re.I)
# [zh] １． 1、 一、 第一步 （1）: a Chinese manual's numbered steps (no space needed after)
_NUMBERED_ZH = re.compile(r"^\s*(?:第(?P<nth>[一二三四五六七八九十]{1,3}|\d{1,3})步[：:，,、]?"
                          r"|[（(](?P<paren>[0-9０-９]{1,3})[)）]"
                          r"|(?P<number>[0-9０-９]{1,3}|[一二三四五六七八九十]{1,3})[.．、:：)）])"
                          r"\s*(?P<text>\S.*)$")
_HEADING_ZH = re.compile(r"^\s*【(?P<text>[^】]+)】\s*$")  # [zh] 【安全注意事项】
_STEPS_ZH = re.compile(r"(步骤|方法)$")  # [zh] 加热步骤： names the steps of a task
_BULLET = re.compile(r"^\s*[-*+\u2022]\s+(?P<text>.+)$")
_TABLE = re.compile(r"^\s*\|.*\|\s*$")
_TABLE_RULE = re.compile(r"^\s*\|?[\s:|-]*-[\s:|-]*\|?\s*$")
_NOTE = re.compile(r"^(?P<label>note|notes|tip|warning|caution|danger|important|attention"
                   r"|注意|警告|提示|小心|危险|重要)"  # [zh]
                   r"\s*[:!\-：！]\s*(?P<text>.*)$", re.I)
# [zh] 要加热食物
_PROCEDURE = re.compile(r"^(to|how to|steps? to)\s+\w+|^(要|为了|如何|怎样)\S", re.I)
_SENTENCE_END = re.compile(r"(?<=[.!?])\s+(?=[A-Z\"'(])|(?<=[。！？])\s*(?=\S)")  # [zh] 。
_ENDS = (".", "!", "?", ":", "。", "！", "？", "：")
_WHERE = re.compile(r"^\d+:(?P<column>\d+): (?P<what>.*)$")
_QUOTE = re.compile(r"^\s{0,3}>\s?")
_LABEL = re.compile(r"^(\*\*|__)(?P<label>[^*_]+?)\1\s*(?P<rest>.*)$")
_EMPHASIS = re.compile(r"(\*\*|__|`)(?P<text>[^*_`]+?)\1")


@dataclass
class Line:
    """A line of the manual for review, or a sentence read from it."""

    line: int
    text: str
    kind: str  # heading, sentence, step, bullet, note, table, procedure
    reason: str = ""
    entry: int | None = None  # the KB id it was taught as
    rules: list[str] = field(default_factory=list)
    lines: list[int] = field(default_factory=list)  # a procedure's steps

    def to_json(self) -> dict[str, Any]:
        """The line as plain data (``kejia read --json``)."""
        data: dict[str, Any] = {"line": self.line, "text": self.text, "kind": self.kind}
        if self.reason:
            data["reason"] = self.reason
        if self.entry is not None:
            data["id"], data["rules"] = self.entry, self.rules
        if self.lines:
            data["lines"] = self.lines
        return data


@dataclass
class Reading:
    """What reading a manual gave: the sentences learned and the lines for review."""

    file: str
    dry_run: bool
    learned: list[Line] = field(default_factory=list)
    review: list[Line] = field(default_factory=list)
    refused: int = 0

    def to_json(self) -> dict[str, Any]:
        """The reading as JSON, schema 1: counts, learned sentences, lines for review."""
        return {"schema": 1, "file": self.file, "dry_run": self.dry_run,
                "counts": {"learned": len(self.learned), "review": len(self.review),
                           "refused": self.refused},
                "learned": [x.to_json() for x in self.learned],
                "review": [x.to_json() for x in self.review]}

    def summary(self) -> str:
        """One line: how many sentences were learned and how many lines left for review."""
        verb = "would learn" if self.dry_run else "learned"
        learned, review = len(self.learned), len(self.review)
        return (f"{self.file}: {verb} {learned} sentence{'s' * (learned != 1)}, "
                f"{review} line{'s' * (review != 1)} for review")

    def text(self) -> str:
        """The reading for a person: each sentence learned with its ASP, each line for review."""
        head = "Would learn (dry run, the KB is unchanged):" if self.dry_run else "Learned:"
        out = [head] if self.learned else []
        for x in self.learned:
            ident = f"[{x.entry}] " if x.entry is not None and not self.dry_run else ""
            out.append(f"  {self.file}:{x.line}  {ident}{x.text}")
            out.extend(f"      {rule}" for rule in x.rules)
        if self.review:
            out.append("For review (not learned):")
        for x in self.review:
            where = (f"{x.line}-{x.lines[-1]}" if x.lines and x.lines[-1] != x.line
                     else str(x.line))
            out.append(f"  {self.file}:{where}  {x.text}")
            out.append(f"      {x.kind}: {x.reason}")
        out.append(self.summary())
        return "\n".join(out)


@dataclass
class _Piece:
    line: int
    text: str
    kind: str
    steps: list[tuple[int, str]] = field(default_factory=list)


def pieces(path: Path | str) -> Iterator[_Piece]:
    """The manual's headings, sentences, steps, notes, table cells and procedures.

    Raises:
        KejiaError: the file cannot be read, is not UTF-8 text, or has a line too long
            (naming the file and line).
    """
    origin = str(path)
    lines = list(read_lines(path))
    for number, line in lines:
        if "\x00" in line or any(ord(c) < 32 and c not in "\t\f\v" for c in line):
            raise KejiaError(f"{origin}:{number}: not text (control characters: a binary "
                             "file?); kejia read takes a plain-text or Markdown manual")
    index = 0
    paragraph: _Piece | None = None
    while index < len(lines):
        number, raw = lines[index]
        raw = _QUOTE.sub("", raw)  # a Markdown block quote ("> IMPORTANT: …")
        text = " ".join(raw.split())
        following = lines[index + 1][1] if index + 1 < len(lines) else ""
        index += 1
        if not text or _TABLE_RULE.match(raw) and "|" in raw or _UNDERLINE.match(raw):
            if paragraph is not None:
                yield paragraph
                paragraph = None
            continue
        heading = _HEADING.match(raw) or _HEADING_ZH.match(raw)
        if heading is None and _UNDERLINE.match(following) and following.strip():
            heading = re.match(r"(?P<text>.*)", text)
            index += 1  # the underline
        if heading is not None or (text.endswith((":", "：")) and not _BULLET.match(raw)
                                   and not _step(raw) and not _TABLE.match(raw)):
            if paragraph is not None:
                yield paragraph
                paragraph = None
            title = heading.group("text").strip() if heading is not None else text
            steps: list[tuple[int, str]] = []
            after = index
            while after < len(lines) and not lines[after][1].strip():
                after += 1
            while after < len(lines) and (step := _step(lines[after][1])):
                steps.append((lines[after][0], " ".join(step.group("text").split())))
                after += 1
                index = after
            if steps:
                marked = title.endswith((":", "：")) or bool(_PROCEDURE.match(title))
                yield _Piece(number, title, "procedure" if marked else "steps", steps)
            else:
                yield _Piece(number, title, "heading")
            continue
        if _TABLE.match(raw):
            if paragraph is not None:
                yield paragraph
                paragraph = None
            cells = [" ".join(c.split()) for c in raw.strip().strip("|").split("|")]
            yield _Piece(number, " | ".join(cells), "table")
            continue
        for pattern, kind in ((_step, "step"), (_BULLET.match, "bullet")):
            item = pattern(raw)
            if item is not None:
                if paragraph is not None:
                    yield paragraph
                paragraph = _Piece(number, _plain(" ".join(item.group("text").split())),
                                   kind)
                break
        else:
            note = _NOTE.match(text)
            if note is not None:
                if paragraph is not None:
                    yield paragraph
                paragraph = _Piece(number, _plain(note.group("text")), "note")
            elif paragraph is not None and not paragraph.text.endswith(_ENDS):
                paragraph.text = _plain(paragraph.text + " " + text)  # a wrapped line
            else:
                if paragraph is not None:
                    yield paragraph
                paragraph = _Piece(number, _plain(text), "sentence")
    if paragraph is not None:
        yield paragraph


def _step(line: str) -> re.Match[str] | None:
    """A numbered step: "1. Open …", or in a line of Chinese "１．打开…", "一、…", "第一步…"."""
    from kejia.grammar.language import detect_language

    found = _NUMBERED.match(line)
    if found is None and detect_language(line) == "zh":  # [zh] not "10.5 kg" in English
        found = _NUMBERED_ZH.match(line)
    return found


def _plain(text: str) -> str:
    """Markdown's inline marks taken away: ``**bold**``, ``__bold__``, ```code```.

    A short bold label before a sentence ("**Start/Re-heat.** If you press …", as a
    table's name cell) names what the sentence is about and is left out; a label that
    is a sentence itself ("**The oven does not start.** Check …") is read as one.
    """
    label = _LABEL.match(text)
    if label is not None and label.group("rest"):
        words = label.group("label").strip()
        said = words.endswith((".", "!", "?")) and len(words.split()) > 2
        rest = label.group("rest")
        text = f"{words} {rest}" if said else rest
    return _EMPHASIS.sub(lambda m: m.group("text"), text)


def sentences(text: str) -> list[str]:
    """The sentences of a paragraph (split after . ! ? before a capital)."""
    return [s.strip() for s in _SENTENCE_END.split(text) if s.strip()]


def read_manual(session: Any, path: Path, dry_run: bool = False) -> Reading:
    """Read the manual at `path` into the session's KB (see the module docstring)."""
    from kejia.workbench.dialogue.dialogue_acts import read_act

    reading = Reading(path.name, dry_run)
    for piece in list(pieces(path)):
        if piece.kind == "heading":
            reading.review.append(Line(piece.line, piece.text, "heading",
                                       "a section heading: it names what follows"))
            continue
        if piece.kind == "steps":  # numbered under a heading: a procedure if they are tasks
            if _tasks(session, piece.steps[0][1]):
                piece.kind = "procedure"
            else:
                reading.review.append(Line(piece.line, piece.text, "heading",
                                           "a section heading: it names what follows"))
                for number, step in piece.steps:
                    for sentence in sentences(step):
                        _sentence(session, reading, number, sentence, "step", read_act)
                continue
        if piece.kind == "procedure":
            _sentence(session, reading, piece.line, procedure_sentence(piece), "procedure",
                      read_act, [n for n, _ in piece.steps])
            continue
        if piece.kind == "table":
            _table_row(session, reading, piece, read_act)
            continue
        for sentence in sentences(piece.text):
            _sentence(session, reading, piece.line, sentence, piece.kind, read_act)
    return reading


def procedure_sentence(piece: _Piece) -> str:
    """A procedure as one LSNL sentence: its heading, then its steps joined in order.

    "To heat food:" and the steps "Open the door of the microwave.", …, "Press the start
    button." say "To heat food, open the door of the microwave, …, close the door and press
    the start button." (the grammar's procedure); "How to heat food" and "Steps to heat
    food" say "To heat food". A heading without 'To' ("Heating") is
    kept as it is and the sentence refused with the parser's message. [zh] 加热食物： and
    如何加热食物： say 要加热食物，…; a heading that names the steps (加热步骤：, 加热食物的步骤：)
    stays before a colon (加热步骤：打开…，…，然后按开始键。); 加热： says 要加热，…, refused
    as "Heating" is.
    """
    from kejia.grammar.language import detect_language

    if detect_language(piece.text) == "zh":  # [zh] 要加热食物，打开…，…，然后按开始键。
        title = piece.text.rstrip(":：").strip()
        said = [s.strip().rstrip("。！.!").strip() for _, s in piece.steps]
        said = [s for s in said if s]
        tail = said[-1] if len(said) == 1 else "，".join(said[:-1]) + "，然后" + said[-1]
        if _STEPS_ZH.search(title):  # 加热步骤：, 加热食物的步骤： (the grammar's heading)
            return f"{title}：{tail}。"
        title = re.sub(r"^(如何|怎样)", "要", title)
        title = title if title.startswith(("要", "为了")) else "要" + title
        return f"{title}，{tail}。"
    heading = piece.text.rstrip(":").strip()
    # "How to heat food", "Steps to heat food" (加热食物的步骤) say "To heat food"
    heading = re.sub(r"^(how|steps?)\s+to\b", "To", heading, flags=re.I)
    steps = [s.strip().rstrip(".!").strip() for _, s in piece.steps]
    steps = [s[:1].lower() + s[1:] for s in steps if s]
    joined = steps[0] if len(steps) == 1 else ", ".join(steps[:-1]) + " and " + steps[-1]
    return f"{heading}, {joined}."


def _tasks(session: Any, step: str) -> bool:
    """Whether a step is a task of the LSNL ("Open the door.": numbered steps of a procedure)."""
    from kejia.workbench.dialogue.dialogue_acts import is_knowledge

    try:
        structures = session.transformer.drs(step)
    except KejiaError:
        return False
    return bool(structures) and not any(is_knowledge(d) for d in structures)


def _table_row(session: Any, reading: Reading, piece: _Piece, read_act: Any) -> None:
    cells = [c for c in piece.text.split(" | ") if c]
    said = [c for c in cells if c.endswith((".", "!", "?")) and len(c.split()) > 2
            or c.endswith(("。", "！", "？")) and len(c) > 3]  # [zh] a sentence has no spaces
    if not said:
        reading.review.append(Line(piece.line, piece.text, "table",
                                   "a table row without a sentence (a specification, a "
                                   "name or a header): nothing to learn from it"))
        return
    for cell in said:
        for sentence in sentences(cell):
            _sentence(session, reading, piece.line, sentence, "table", read_act)


def _sentence(session: Any, reading: Reading, number: int, sentence: str, kind: str,
              read_act: Any, lines: list[int] | None = None) -> None:
    """Say `sentence` to the KB with its line; `lines`: a procedure's steps' lines."""
    steps = list(lines or [])
    if read_act(sentence).kind != "say":
        reading.review.append(Line(number, sentence, kind, "a command about the dialogue "
                                   "(forget, undo, why): a manual is read, not obeyed"))
        return
    with session.kb.read_from(f"{reading.file}:{number}"):
        reply = session.say(sentence, knowledge_only=True)
    if reply.kind in ("learned", "known", "switched"):
        for entry in reply.entries or [None]:
            reading.learned.append(Line(
                number, sentence, kind, "" if reply.kind == "learned" else reply.text,
                entry.id if entry is not None else None,
                [r.asp for r in entry.rules if not r.auxiliary] if entry is not None else [],
                lines=steps))
        return
    if reply.kind == "refused":
        reading.refused += 1
    reading.review.append(Line(number, sentence, kind, _reason(reply.text, sentence),
                               lines=steps))


def _reason(said: str, sentence: str) -> str:
    """A reply's message on one line: what went wrong, at which column, and the hint.

    The parser's messages show the sentence and a caret under the word; here the
    sentence is shown already.
    """
    lines = [line.strip() for line in said.removeprefix(f"{sentence!r}: ").splitlines()]
    first = _WHERE.match(lines[0]) if lines else None
    if first is None:
        return " ".join(" ".join(lines).split())
    hints = [line for line in lines[1:] if line and line != sentence and set(line) != {"^"}]
    return "; ".join([f"{first.group('what')} (column {first.group('column')})", *hints])


def _dry_copy(arguments: argparse.Namespace, scratch: Path) -> argparse.Namespace:
    """The arguments with the KB copied into `scratch` (a dry run changes the copy)."""
    from kejia.kb.store import default_folder

    folder = arguments.kb or default_folder()
    copy = argparse.Namespace(**vars(arguments))
    copy.kb = scratch / "kb"
    if (folder / "knowledge.yaml").is_file():
        shutil.copytree(folder, copy.kb, symlinks=False)
    return copy


def run_read(arguments: argparse.Namespace) -> int:
    """Read a manual into the KB; exit 0, 1 when a sentence was refused, 2 bad input."""
    from kejia.workbench.kb_commands import _session

    path = arguments.file
    if not path.is_file():
        what = "no such file" if not path.exists() else "not a file"
        raise KejiaError(f"{path}: {what}; kejia read takes a manual (plain text or Markdown)")
    list(pieces(path))  # a bad file is refused before the KB is opened
    from kejia.kb.store import KNOWLEDGE, default_folder

    folder = arguments.kb or default_folder()
    new = not (folder / KNOWLEDGE).exists()
    with tempfile.TemporaryDirectory(prefix="kejia-read-") as scratch:
        opened = _dry_copy(arguments, Path(scratch)) if arguments.dry_run else arguments
        try:
            session = _session(opened)
        except KejiaError as error:
            if new or getattr(arguments, "world", None) is None \
                    or "keeps its world" not in str(error):
                raise
            said = str(error).replace(str(opened.kb), str(folder))  # the user's KB, not the copy
            raise KejiaError(f"{said}; to read {path.name} for that world, read it into a "
                             f"new KB: kejia read --kb NEW_DIR --world {arguments.world} "
                             f"{path}") from None
        try:
            reading = read_manual(session, path, arguments.dry_run)
            world = session.kb.origin
        finally:
            session.close()
    if arguments.json:
        data = reading.to_json()
        data["world"] = world
        print(json.dumps(data, ensure_ascii=False))
    else:
        from kejia.workbench.kb_commands import visible

        for line in reading.text().splitlines():
            print(visible(line))
    if new and getattr(arguments, "world", None) is None:
        print(default_world_note(folder, path, world), file=sys.stderr)
    return EXIT_NEGATIVE if reading.refused else EXIT_OK


def default_world_note(folder: Path, path: Path, world: str) -> str:
    """What to do when a new KB was started on the default world by reading a manual.

    A KB keeps the world it was started with, so a manual for an appliance read into a
    new KB without --world cannot later be asked about in the appliance's world.
    """
    return (f"kejia read: the new KB {folder} was started on the default world "
            f"({Path(world).name}), and a KB keeps its world: to plan with this manual in "
            f"another world, read it into a new KB with that world: kejia read --kb NEW_DIR "
            f"--world WORLD {path}")

