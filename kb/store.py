"""The knowledge base folder: what was taught, the ASP it became, and where it came from.

    KB/
      knowledge.yaml   format_version, the world, every taught sentence with its rules,
                       their provenance (template rule, file:line, rule-file versions,
                       time) and status (active | off | forgotten); the undo stack
      world.yaml       a copy of the world the KB was started with
      history.jsonl    append-only: one line per change, never rewritten
      dialogue.yaml    the dialogue's state (a question waiting for its answer)

knowledge.yaml is replaced atomically on every change (kb/atomic.py), so a crash keeps
the previous state; its last line marks its end, so a file cut short is noticed, and the
history cross-checks it (kb/history.py; ``kejia kb recover`` rebuilds it from there).
Nothing is ever deleted: forgetting marks a sentence forgotten, and undo gives it back.
One process holds a KB at a time: an operating-system lock (flock) on the folder itself,
held while the KB is open. Files in the folder must be regular files, never links.
"""

from __future__ import annotations

import bisect
import contextlib
import json
import os
import re
import shutil
from collections.abc import Callable, Iterator, Sequence
from collections.abc import Set as AbstractSet
from dataclasses import dataclass, field, replace
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import yaml

from kejia.grammar._yaml import Checker, LineDict, load_yaml_text, plain
from kejia.grammar.errors import KejiaError
from kejia.kb import atomic
from kejia.kb._errors import KnowledgeBaseError, reason
from kejia.kb.folder import (
    _RECOVER,
    DIALOGUE,
    END,
    HISTORY,
    KNOWLEDGE,
    WORLD,
    check_files,
    knowledge_text,
    lock_folder,
    parse_knowledge,
)
from kejia.kb.history import read_events, since_recovery, taught_ids
from kejia.kb.world import World, load_world, signature, world_path

FORMAT_VERSION = 2  # 2: the end line; version 1 files (without it) are read too
STATUSES = ("active", "off", "forgotten")
RELATIONS = ("on", "in", "at")
_IDENT = re.compile(r"[a-z][a-z0-9_]*")
_HEADER = ("# KeJia knowledge base: each taught sentence, the ASP it became and where that\n"
           "# came from. Written by kejia (kejia kb show|history|forget|undo|export).\n")


@dataclass(frozen=True)
class Placement:
    """Where a sentence put a thing at time 0 ("The green can is on the table.").

    With `sorts`, the thing is new: the sentence introduced it ("There is a red cup on the
    table." → cup_1, sorts cup and red).
    """

    thing: str
    relation: str  # on | in | at
    place: str
    sorts: tuple[str, ...] = ()

    def to_json(self) -> dict[str, Any]:
        """The placement as plain data."""
        data: dict[str, Any] = {"thing": self.thing, "relation": self.relation,
                                "place": self.place}
        if self.sorts:
            data["sorts"] = list(self.sorts)
        return data

    def applied(self, world: World) -> World:
        """The world with this placement made."""
        if self.sorts and self.thing not in world.things:
            return world.with_object(self.thing, self.sorts, self.place)
        return world.relocated(self.thing, self.place)


    def signatures(self) -> set[tuple[str, str]]:
        """The signatures of the world facts this placement changes (see World.asp_of).

        Where things are (holds of at, on, in: the old place goes, the new comes), and for a
        new thing the facts `World.with_object` gives it: portable, its sorts, its size.
        """
        where = {("holds/2", f"{r}/2") for r in RELATIONS}
        if not self.sorts:
            return where
        made = World.new_object_facts(self.thing, self.sorts)
        return where | {signature(f) for f in made}


@dataclass(frozen=True)
class TaughtRule:
    """One ASP rule of a taught sentence and the template rule that made it."""

    asp: str
    rule: str
    source: str
    auxiliary: bool = False

    def to_json(self) -> dict[str, Any]:
        """The rule and its provenance as plain data."""
        data: dict[str, Any] = {"asp": self.asp, "rule": self.rule, "source": self.source}
        if self.auxiliary:
            data["auxiliary"] = True
        return data


@dataclass(frozen=True)
class Entry:
    """A taught sentence in the KB."""

    id: int
    text: str
    shape: str
    rules: tuple[TaughtRule, ...]
    taught: str  # ISO time
    status: str = "active"
    versions: dict[str, str] = field(default_factory=dict)  # rule file → content hash
    placements: tuple[Placement, ...] = ()
    origin: str = ""  # where it was read ("manual.txt:12", kejia read); "": said or taught

    @property
    def active(self) -> bool:
        """Whether the sentence is in force (not switched off, not forgotten)."""
        return self.status == "active"

    @property
    def cited(self) -> str:
        """The sentence, with the file and line it was read from when it was read."""
        return f"{self.text}  ({self.origin})" if self.origin else self.text

    @property
    def asp(self) -> str:
        """The rules alone, one per line."""
        return "\n".join(rule.asp for rule in self.rules)

    def to_json(self) -> dict[str, Any]:
        """The entry as plain data (also its form in knowledge.yaml)."""
        data: dict[str, Any] = {"id": self.id, "text": self.text, "status": self.status,
                                "taught": self.taught, "shape": self.shape,
                                "rules": [r.to_json() for r in self.rules],
                                "versions": dict(self.versions)}
        if self.placements:
            data["placements"] = [p.to_json() for p in self.placements]
        if self.origin:  # absent in KBs of before, which still open
            data["from"] = self.origin
        return data


@dataclass(frozen=True)
class Change:
    """One undoable change: an entry's status before and after (before "new": taught)."""

    id: int
    before: str
    after: str


def now() -> str:
    """The current time, as stored in the KB."""
    return datetime.now(UTC).isoformat(timespec="seconds")


class KnowledgeBase:
    """An open knowledge base folder (see the module docstring)."""

    def __init__(self, folder: Path, origin: str, entries: list[Entry], changes: list[Change],
                 next_id: int, lock: int, rules: tuple[str, ...] = (),
                 substrate: str | None = None) -> None:
        self.folder = folder
        self.origin = origin  # the world file the KB was started with
        self.rules = rules  # the --rules folders it was started with (absolute paths)
        self.substrate = substrate  # its --substrate folder (absolute); None: the household
        self.entries = entries
        self.changes = changes
        self.next_id = next_id
        self.reading = ""  # the file:line a sentence being taught was read from
        self._lock = lock  # a descriptor on the folder, flock-ed
        self.base_world = load_world(folder / WORLD)
        self._world: World | None = None
        self._yaml: dict[int, tuple[Entry, str]] = {}  # id → (the entry, its YAML)
        self.dialogue_problem: str | None = None  # why a saved dialogue state was dropped
        self._constants: tuple[int, set[str]] | None = None  # (entries read, their names)
        self.revision = 0  # counts the changes made in this process (a cache's key)
        # knowledge.yaml's sentences and changes as saved last, kept as bytes so that a save
        # writes them again without going through every entry (see `save`)
        self._saved_text = {"sentences": _Saved(), "changes": _Saved()}
        # kept as entries change, so that a large KB is not gone through for each sentence
        self._active = _View(entries, lambda e: e.active)
        self._shown = _View(entries, lambda e: e.status != "forgotten")
        self._at = {e.id: i for i, e in enumerate(entries)}  # id → index in `entries`

    # --- reading -----------------------------------------------------------------------
    def entry(self, ident: int) -> Entry:
        """The entry with this id."""
        index = self._at.get(ident)
        if index is not None:
            return self.entries[index]
        known = ", ".join(str(e.id) for e in self.entries if e.status != "forgotten")
        raise KnowledgeBaseError(f"{self.folder}: no taught sentence {ident} "
                                 f"(known: {known or 'none'})")

    @property
    def active(self) -> list[Entry]:
        """The sentences in force, in the order taught (a new list: the caller's own)."""
        return list(self._active.items)

    @property
    def shown(self) -> list[Entry]:
        """The sentences a listing shows: in force or switched off (a new list)."""
        return list(self._shown.items)

    def world(self) -> World:
        """The world now: the world file with the active sentences' placements applied."""
        if self._world is None:
            self._world = self.base_world.placed(
                [(p.thing, p.place, p.sorts) for e in self.active for p in e.placements])
        return self._world

    def constants(self) -> AbstractSet[str]:
        """Every constant name in any taught rule (forgotten ones too: ids stay unique).

        Kept and grown as sentences are taught (an entry's rules never change), so a
        large KB is not read through for each new sentence; the set itself, not a copy.
        """
        if self._constants is None or self._constants[0] != len(self.entries):
            text = " ".join(r.asp for e in self.entries for r in e.rules)
            self._constants = (len(self.entries), set(_CONSTANT.findall(text)))
        return self._constants[1]

    # --- changing ----------------------------------------------------------------------
    @contextlib.contextmanager
    def read_from(self, origin: str) -> Iterator[None]:
        """Sentences added in the block were read at `origin` (``manual.txt:12``)."""
        before, self.reading = self.reading, origin
        try:
            yield
        finally:
            self.reading = before

    def add(self, text: str, shape: str, rules: list[TaughtRule], versions: dict[str, str],
            placements: tuple[Placement, ...] = ()) -> Entry:
        """Teach a sentence: a new active entry, saved before this returns.

        It records `reading` as where it came from (set by `read_from`, kejia read).
        """
        entry = Entry(self.next_id, text, shape, tuple(rules), now(), "active", versions,
                      placements, self.reading)
        with self._saved(self._taken_back, len(self.entries), len(self.changes), self.next_id):
            self.entries.append(entry)
            self._changed_at(len(self.entries) - 1)
            self.next_id += 1
            self.changes.append(Change(entry.id, "new", "active"))
        if self._constants is not None and self._constants[0] == len(self.entries) - 1:
            self._constants = (len(self.entries), self._constants[1]
                               | set(_CONSTANT.findall(entry.asp)))
        self._log("teach", entry, entry=entry.to_json())
        return entry

    def set_status(self, ident: int, status: str, event: str) -> Entry:
        """Switch a sentence off or on, or forget it; saved before this returns."""
        entry = self.entry(ident)
        if entry.status == status:
            return entry
        changed = replace(entry, status=status)
        index = self._index(entry)
        with self._saved(self._restored, index, entry, len(self.changes), None):
            self._replace(index, changed)
            self.changes.append(Change(ident, entry.status, status))
        self._log(event, changed)
        return changed

    def undo(self) -> tuple[Change, Entry] | None:
        """Take back the last change (teaching, forgetting, switching); None if none left."""
        if not self.changes:
            return None
        change = self.changes[-1]
        entry = self.entry(change.id)
        status = "forgotten" if change.before == "new" else change.before
        restored = replace(entry, status=status)
        index = self._index(entry)
        with self._saved(self._restored, index, entry, len(self.changes) - 1, change):
            self.changes.pop()
            self._saved_text["changes"].cut(len(self.changes))
            self._replace(index, restored)
        self._log("undo", restored, undid=change.after)
        return change, restored

    @contextlib.contextmanager
    def _saved(self, rollback: Callable[..., None], *before: Any) -> Iterator[None]:
        """Make a change in memory and save it; if saving fails, memory is as before.

        ``rollback(*before)`` takes the change back (copying every entry to keep the old
        lists would cost a large KB more than the change).
        """
        self._world = None
        self.revision += 1
        try:
            yield
            self.save()
        except BaseException:
            rollback(*before)
            for saved in self._saved_text.values():
                saved.cut(0)
            raise

    def _taken_back(self, entries: int, changes: int, next_id: int) -> None:
        for entry in self.entries[entries:]:
            self._at.pop(entry.id, None)
        del self.entries[entries:]
        self._active.cut(entries)
        self._shown.cut(entries)
        del self.changes[changes:]
        self.next_id = next_id

    def _restored(self, index: int, entry: Entry, changes: int, popped: Change | None) -> None:
        self.entries[index] = entry
        self._changed_at(index)
        del self.changes[changes:]
        if popped is not None:
            self.changes.append(popped)

    def _index(self, entry: Entry) -> int:
        """Where `entry` is in the list."""
        index = self._at.get(entry.id)
        if index is None or self.entries[index] is not entry:
            raise ValueError(entry)
        return index

    def _replace(self, index: int, entry: Entry) -> None:
        self.entries[index] = entry
        self._changed_at(index)
        self._saved_text["sentences"].cut(index)

    def _changed_at(self, index: int) -> None:
        """Keep the lookups up to date with the entry now at `index`."""
        entry = self.entries[index]
        self._at[entry.id] = index
        self._active.update(index, entry)
        self._shown.update(index, entry)

    def _log(self, event: str, changed: Entry, **extra: Any) -> None:
        self.append_event({"time": now(), "event": event, "id": changed.id,
                           "text": changed.text, "status": changed.status, **extra})

    def append_event(self, event: dict[str, Any]) -> None:
        """Append an event to history.jsonl (after the change it records was saved)."""
        try:
            atomic.append_line(self.folder / HISTORY, json.dumps(event, ensure_ascii=False))
        except OSError as error:
            raise KnowledgeBaseError(f"{self.folder / HISTORY}: the change was saved, but the "
                                     f"history could not be written: {reason(error)}") from None

    # --- persistence -------------------------------------------------------------------
    def save(self) -> None:
        """Write knowledge.yaml atomically.

        Entries never change in place (a change makes a new Entry), so each one's YAML is
        made once and kept: saving a large KB costs the new entry, not all of them.
        """
        head = _dump({"format_version": FORMAT_VERSION,
                      "world": {"file": WORLD, "origin": self.origin},
                      **({"rules": list(self.rules)} if self.rules else {}),
                      **({"substrate": self.substrate} if self.substrate else {}),
                      "next_id": self.next_id})
        sentences = self._saved_text["sentences"].extended(self.entries, self._entry_yaml)
        changes = self._saved_text["changes"].extended(
            self.changes, lambda c: f"- {{id: {c.id}, before: {c.before}, after: {c.after}}}\n")
        parts = [(_HEADER + head).encode("utf-8"),
                 b"sentences:\n" if sentences else b"sentences: []\n", sentences,
                 b"changes:\n" if changes else b"changes: []\n", changes, END.encode("utf-8")]
        try:
            atomic.write_atomic_parts(self.folder / KNOWLEDGE, parts)
        except OSError as error:
            raise KnowledgeBaseError(f"{self.folder / KNOWLEDGE}: could not save the change, "
                                     f"so it was not made ({reason(error)}); the knowledge "
                                     "base holds what it held before") from None

    def _entry_yaml(self, entry: Entry) -> str:
        kept = self._yaml.get(entry.id)
        if kept is None or kept[0] is not entry:
            kept = (entry, _dump([entry.to_json()]))
            self._yaml[entry.id] = kept
        return kept[1]

    def history(self) -> list[dict[str, Any]]:
        """The history log, oldest first; a line torn by a crash is skipped."""
        return [event for _, event in read_events(self.folder / HISTORY, strict=True)]

    def read_dialogue(self) -> dict[str, Any]:
        """The saved dialogue state ({} when there is none or it is unreadable)."""
        path = self.folder / DIALOGUE
        try:
            data = load_yaml_text(atomic.read_bytes(path).decode("utf-8"), str(path))
        except FileNotFoundError:
            return {}
        except (OSError, UnicodeDecodeError, KejiaError) as error:
            # only a pending question is lost; the knowledge is elsewhere: say so, go on
            why = ("not UTF-8 text" if isinstance(error, UnicodeDecodeError)
                   else reason(error) if isinstance(error, OSError) else str(error))
            self.dialogue_problem = (
                f"{path}: the dialogue's state could not be read ({why}); a question waiting "
                "for its answer and what 'it' meant are forgotten, the knowledge is untouched "
                "and the file is written anew after this turn")
            return {}
        return _dialogue_state(plain(data))

    def write_dialogue(self, state: dict[str, Any]) -> None:
        """Save the dialogue state atomically.

        Not synced to the disk: it holds no knowledge (a question waiting for its answer,
        what was said), so after a power cut the one before is as good; a killed process
        still leaves the old or the new file.
        """
        try:
            atomic.write_atomic(self.folder / DIALOGUE, _dump(state), durable=False)
        except OSError as error:
            raise KnowledgeBaseError(f"{self.folder / DIALOGUE}: could not save the dialogue "
                                     f"({reason(error)}); the knowledge is saved") from None

    def close(self) -> None:
        """Release the folder for other processes."""
        if self._lock >= 0:
            os.close(self._lock)  # closing the descriptor releases the flock
            self._lock = -1


class _View:
    """The entries that `keep` lets through, in order, kept as single entries change.

    `at` holds their indices in the KB's list (sorted), so a change is found by bisection
    and costs the same in a KB of any size.
    """

    def __init__(self, entries: Sequence[Entry], keep: Callable[[Entry], bool]) -> None:
        self.keep = keep
        self.at = [i for i, e in enumerate(entries) if keep(e)]
        self.items = [entries[i] for i in self.at]

    def update(self, index: int, entry: Entry) -> None:
        """The entry at `index` is now `entry` (appended, or a new status)."""
        place = bisect.bisect_left(self.at, index)
        present = place < len(self.at) and self.at[place] == index
        if self.keep(entry):
            if present:
                self.items[place] = entry
            else:
                self.at.insert(place, index)
                self.items.insert(place, entry)
        elif present:
            del self.at[place], self.items[place]

    def cut(self, length: int) -> None:
        """The KB's list was cut to `length` entries."""
        place = bisect.bisect_left(self.at, length)
        del self.at[place:], self.items[place:]


class _Saved:
    """A list's items as saved last (YAML, as bytes), with where each one ends.

    Items are appended and replaced near the end: `cut` forgets those from an index on,
    `extended` writes the items not yet kept. Only the items not kept are gone through.
    """

    def __init__(self) -> None:
        self.text = bytearray()
        self.ends: list[int] = []

    def cut(self, index: int) -> None:
        """Forget the text of the items from `index` on (they changed)."""
        if index < len(self.ends):
            del self.text[self.ends[index - 1] if index else 0:]
            del self.ends[index:]

    def extended(self, items: Sequence[Any], text: Callable[[Any], str]) -> bytearray:
        """The text of all `items`, making that of those after the kept ones."""
        self.cut(len(items))
        for item in items[len(self.ends):]:
            self.text += text(item).encode("utf-8")
            self.ends.append(len(self.text))
        return self.text


def _dialogue_state(data: Any) -> dict[str, Any]:
    """The parts of a saved dialogue state that have the right shape; the rest is dropped."""
    state: dict[str, Any] = {}
    if not isinstance(data, dict):
        return state
    last, pending = data.get("last"), data.get("pending")
    if isinstance(last, dict) and isinstance(last.get("kind"), str) \
            and isinstance(last.get("text"), str) \
            and isinstance(last.get("because", ""), str) \
            and (last.get("answer") is None or isinstance(last.get("answer"), str)):
        state["last"] = last
    if isinstance(pending, dict) and isinstance(pending.get("task"), str):
        state["pending"] = pending
    if isinstance(data.get("context"), str):
        state["context"] = data["context"]
    if isinstance(data.get("planned"), dict):  # the last task planned ("Do it."), checked there
        state["planned"] = data["planned"]
    said = data.get("said")
    if isinstance(said, list):
        state["said"] = [s for s in said if isinstance(s, str)]
    return state


class _Dumper(getattr(yaml, "CSafeDumper", yaml.SafeDumper)):  # type: ignore[misc]
    """Safe YAML output."""


def _dump(data: Any) -> str:
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, allow_unicode=True, width=100)


_CONSTANT = re.compile(r"\b[a-z][A-Za-z0-9_]*\b")


# --- opening ---------------------------------------------------------------------------
def default_folder() -> Path:
    """The KB of the current project: ./.kejia/kb (or $KEJIA_KB)."""
    return Path(os.environ.get("KEJIA_KB") or Path(".kejia") / "kb")


def open_kb(folder: Path, world: Path | None, builtin: Path,
            rules: Sequence[Path] = (), substrate: Path | None = None) -> KnowledgeBase:
    """Open the KB in `folder`, creating it with `world` (or `builtin`) if it is new.

    A KB remembers its world and its `rules` folders (--rules): naming others for an
    existing KB is an error; leaving them out uses the KB's own.
    """
    if not (folder / KNOWLEDGE).exists() and folder.exists() and not folder.is_dir():
        raise KnowledgeBaseError(f"{folder}: not a folder; --kb names a folder for the KB")
    made = not folder.exists()
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise KnowledgeBaseError(f"{folder}: cannot make the KB folder: "
                                 f"{error.strerror or error}") from None
    check_files(folder)
    lock = lock_folder(folder)
    try:
        atomic.sweep(folder)
        if not os.path.lexists(folder / KNOWLEDGE):
            _refuse_lost_knowledge(folder)
            return _create(folder, world, builtin, lock, _absolute(rules),
                           str(substrate.resolve()) if substrate is not None else None)
        kb = _read(folder, lock)
    except BaseException:
        os.close(lock)
        if made:  # a KB that could not be started leaves no folder behind
            shutil.rmtree(folder, ignore_errors=True)
        raise
    if world is not None and Path(kb.origin).resolve() != world_path(world).resolve():
        kb.close()
        raise KnowledgeBaseError(
            f"{folder} was started with the world {kb.origin}; a KB keeps its world, so "
            f"use another --kb for {world_path(world)} (or leave out --world)")
    if rules and _absolute(rules) != kb.rules:
        kb.close()
        kept = " ".join(f"--rules {r}" for r in kb.rules) or "no --rules"
        raise KnowledgeBaseError(
            f"{folder} was started with {kept}; a KB keeps its rule folders, so use another "
            "--kb for these (or leave out --rules: the KB's own are used)")
    if substrate is not None and str(substrate.resolve()) != kb.substrate:
        kb.close()
        kept = f"--substrate {kb.substrate}" if kb.substrate else "the household substrate"
        raise KnowledgeBaseError(
            f"{folder} was started with {kept}; a KB keeps its substrate, so use another "
            "--kb for this one (or leave out --substrate: the KB's own is used)")
    return kb


def _absolute(rules: Sequence[Path]) -> tuple[str, ...]:
    return tuple(str(Path(r).resolve()) for r in rules)


def _refuse_lost_knowledge(folder: Path) -> None:
    """A KB with a history but no knowledge.yaml lost it: never start it afresh silently."""
    events = read_events(folder / HISTORY, strict=False)
    if events:
        raise KnowledgeBaseError(
            f"{folder / KNOWLEDGE}: missing, but history.jsonl records this KB "
            f"({len(taught_ids(events))} sentences taught); {_RECOVER}, and kejia kb recover "
            "--new starts it empty")


def _create(folder: Path, world: Path | None, builtin: Path, lock: int,
            rules: tuple[str, ...] = (), substrate: str | None = None) -> KnowledgeBase:
    source = world_path(world) if world is not None else builtin
    load_world(source)  # a bad world file is reported before anything is written
    try:
        atomic.write_atomic(folder / WORLD, source.read_text("utf-8"))
    except OSError as error:
        raise KnowledgeBaseError(f"{folder / WORLD}: cannot start the KB: {reason(error)}"
                                 ) from None
    kb = KnowledgeBase(folder, str(source.resolve()), [], [], 1, lock, rules, substrate)
    kb.save()
    kb.append_event({"time": now(), "event": "create", "world": str(source)})
    return kb


def _read(folder: Path, lock: int) -> KnowledgeBase:
    path = folder / KNOWLEDGE
    reader = _Reader(str(path), parse_knowledge(path, knowledge_text(path)))
    entries = reader.entries()
    known = {e.id for e in entries}
    lost = taught_ids(since_recovery(read_events(folder / HISTORY, strict=False))) - known
    if lost:
        raise KnowledgeBaseError(
            f"{path}: history.jsonl records sentences that it lacks "
            f"({', '.join(map(str, sorted(lost)[:5]))}): it was cut short or replaced; "
            f"{_RECOVER}")
    # An id is never given twice, whatever next_id says.
    next_id = max([reader.next_id(), *(i + 1 for i in known)])
    kb = KnowledgeBase(folder, reader.origin(), entries, reader.changes(known), next_id, lock,
                       reader.rules(), reader.substrate())
    reader.check_placements(entries, kb.base_world)
    return kb


class _Reader(Checker):
    """Checks knowledge.yaml field by field, naming file:line for anything wrong."""

    def __init__(self, source: str, document: Any) -> None:
        super().__init__(source, KnowledgeBaseError)
        if not isinstance(document, LineDict):
            raise self.fail(1, "not a knowledge base file (a mapping with format_version)")
        self.document = document
        version = document.get("format_version")
        if version not in (1, FORMAT_VERSION):
            newer = isinstance(version, int) and version > FORMAT_VERSION
            raise self.fail(document.line_of("format_version"),
                            f"format_version {version!r}: " + (
                                "written by a newer kejia; upgrade kejia to read it" if newer
                                else f"this kejia reads format_version {FORMAT_VERSION}"))

    def origin(self) -> str:
        world = self.document.get("world")
        if not isinstance(world, dict) or not isinstance(world.get("origin"), str):
            raise self.fail(self.document.line_of("world"), "'world' needs 'origin: PATH'")
        return world["origin"]

    def rules(self) -> tuple[str, ...]:
        """The --rules folders the KB was started with (none when the key is absent)."""
        value = self.document.get("rules")
        if value is None:
            return ()
        return tuple(self.text(r, line, "a rule folder", example="/home/me/my_rules")
                     for r, line in self.items(value, self.document.line_of("rules"),
                                               "'rules'", example="[/home/me/my_rules]"))

    def substrate(self) -> str | None:
        """The --substrate folder the KB was started with (None when the key is absent)."""
        value = self.document.get("substrate")
        if value is None:
            return None
        return self.text(value, self.document.line_of("substrate"), "a substrate folder",
                         example="/home/me/my_robot")

    def next_id(self) -> int:
        return self.integer(self.document.get("next_id"), self.document.line_of("next_id"),
                            "'next_id'", 1)

    def _items(self, key: str) -> list[tuple[Any, int]]:
        return self.items(self.document.get(key), self.document.line_of(key), f"'{key}'")

    def entries(self) -> list[Entry]:
        found: list[Entry] = []
        for item, line in self._items("sentences"):
            entry = self.entry(item, line)
            if any(e.id == entry.id for e in found):
                raise self.fail(line, f"sentence id {entry.id} is used twice")
            found.append(entry)
        return found

    def entry(self, item: Any, line: int) -> Entry:
        if not isinstance(item, LineDict):
            raise self.fail(line, "a sentence is a mapping with id, text, status and rules")
        ident, text, status = item.get("id"), item.get("text"), item.get("status")
        if not isinstance(ident, int) or not isinstance(text, str) or status not in STATUSES:
            raise self.fail(line, "a sentence needs 'id' (a number), 'text' and 'status' "
                            f"({' | '.join(STATUSES)})")
        rules = [self.rule(r, at) for r, at in self.items(item.get("rules"), item.line_of("rules"),
                                                          "'rules'")]
        placements = tuple(self.placement(p, at) for p, at in self.items(
            item.get("placements"), item.line_of("placements"), "'placements'"))
        versions = item.get("versions") or {}
        if versions:
            self.mapping(versions, item.line_of("versions"), "'versions' (rule file: hash)")
        return Entry(ident, text, str(item.get("shape", "assertion/state")), tuple(rules),
                     str(item.get("taught", "")), status,
                     {str(k): str(v) for k, v in versions.items()}, placements,
                     str(item.get("from", "")))

    def rule(self, item: Any, line: int) -> TaughtRule:
        if not isinstance(item, dict) or not isinstance(item.get("asp"), str):
            raise self.fail(getattr(item, "line", line), "a rule needs 'asp: …'")
        return TaughtRule(item["asp"], str(item.get("rule", "")), str(item.get("source", "")),
                          bool(item.get("auxiliary", False)))

    def placement(self, item: Any, line: int) -> Placement:
        where = getattr(item, "line", line)
        if not isinstance(item, dict) or not all(isinstance(item.get(k), str)
                                                 for k in ("thing", "relation", "place")):
            raise self.fail(where, "a placement needs 'thing', 'relation' and 'place'")
        sorts = item.get("sorts") or []
        if item["relation"] not in RELATIONS or not all(
                _IDENT.fullmatch(item[k]) for k in ("thing", "place")) \
                or not isinstance(sorts, list) \
                or not all(isinstance(x, str) and _IDENT.fullmatch(x) for x in sorts):
            raise self.fail(where, "a placement's thing, place and sorts are ids (snake_case) "
                            f"and its relation one of {', '.join(RELATIONS)}")
        return Placement(item["thing"], item["relation"], item["place"], tuple(sorts))

    def changes(self, known: set[int]) -> list[Change]:
        found = []
        for item, line in self._items("changes"):
            if not isinstance(item, dict) or item.get("id") not in known \
                    or item.get("before") not in ("new", *STATUSES) \
                    or item.get("after") not in STATUSES:
                raise self.fail(line, "a change needs the 'id' of a sentence, 'before' (new | "
                                f"{' | '.join(STATUSES)}) and 'after' ({' | '.join(STATUSES)})")
            found.append(Change(item["id"], item["before"], item["after"]))
        return found

    def check_placements(self, entries: list[Entry], world: World) -> None:
        """Placements name things and places of the world (or things a sentence made)."""
        made = {p.thing for e in entries for p in e.placements if p.sorts}
        for entry in entries:
            for placement in entry.placements:
                for name in (placement.thing, placement.place):
                    if name not in world.things and name not in world.rooms and name not in made:
                        raise self.fail(self.document.line_of("sentences"),
                                        f"sentence {entry.id} places {name!r}, which is not "
                                        "in the KB's world.yaml")
