"""Rebuilding a lost or damaged knowledge.yaml from the history (``kejia kb recover``).

Every ``teach`` event carries its entry (text, rules, provenance, placements); replaying
the events in order gives each sentence's status and the undo stack. The damaged file
is never deleted: it is kept beside the new one as ``knowledge.yaml.damaged-TIME``.
With ``new``, knowledge.yaml starts empty instead (ids still never repeat).
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any

from kejia.kb import atomic
from kejia.kb._errors import KnowledgeBaseError, reason
from kejia.kb.folder import END, HISTORY, KNOWLEDGE, WORLD, check_files, lock_folder
from kejia.kb.history import Event, read_events
from kejia.kb.store import FORMAT_VERSION, _dump, now, open_kb, parse_knowledge


def recover(folder: Path, *, new: bool = False) -> str:
    """Rebuild knowledge.yaml in `folder` from history.jsonl; what was done, in words."""
    if not (folder / WORLD).is_file():
        raise KnowledgeBaseError(f"{folder}: no knowledge base here (no {WORLD})")
    try:
        open_kb(folder, None, folder / WORLD).close()
    except KnowledgeBaseError:
        pass  # damaged: rebuild it
    else:
        return f"{folder / KNOWLEDGE} opens and agrees with the history: nothing to recover"
    check_files(folder)
    lock = lock_folder(folder)
    try:
        done = _rebuild(folder, read_events(folder / HISTORY, strict=False), new)
    finally:
        os.close(lock)
    open_kb(folder, None, folder / WORLD).close()  # the rebuilt KB opens
    return done


def _rebuild(folder: Path, events: list[tuple[int, Event]], new: bool) -> str:
    if not events:
        raise KnowledgeBaseError(f"{folder / HISTORY}: no history to rebuild knowledge.yaml "
                                 "from; kejia kb recover --new starts it empty")
    ids = [e["id"] for _, e in events if isinstance(e.get("id"), int)]  # never given twice
    fresh = [i for i, (_, e) in enumerate(events)
             if e.get("event") == "recover" and e.get("from") == "nothing"]
    since = events[fresh[-1] + 1:] if fresh else events  # a --new start forgot what came before
    sentences, changes = ({}, []) if new else _replay(folder / HISTORY, since)
    text = _dump({"format_version": FORMAT_VERSION,
                  "world": {"file": WORLD, "origin": _origin(folder, events)},
                  "next_id": max(ids, default=0) + 1,
                  "sentences": list(sentences.values()), "changes": changes}) + END
    parse_knowledge(folder / KNOWLEDGE, text)  # what is written reads back
    kept = _keep_damaged(folder)
    try:
        atomic.write_atomic(folder / KNOWLEDGE, text)
        atomic.append_line(folder / HISTORY, _event_line(len(sentences), new))
    except OSError as error:
        raise KnowledgeBaseError(f"{folder / KNOWLEDGE}: cannot write it: {reason(error)}"
                                 ) from None
    aside = f"; the damaged file is kept as {kept}" if kept else ""
    how = "started empty" if new else f"rebuilt from {HISTORY}: {len(sentences)} sentences"
    return f"{folder / KNOWLEDGE} {how}{aside}"


def _replay(path: Path, events: list[tuple[int, Event]]) -> tuple[dict[int, Any], list[Any]]:
    """Each sentence's entry with its last status, and the undo stack."""
    sentences: dict[int, dict[str, Any]] = {}
    changes: list[dict[str, Any]] = []
    for line, event in events:
        kind, ident, status = event.get("event"), event.get("id"), event.get("status")
        if kind == "teach":
            if not isinstance(event.get("entry"), dict) or event["entry"].get("id") != ident:
                raise KnowledgeBaseError(
                    f"{path}:{line}: the teach event of sentence {ident} does not carry its "
                    "rules (an older kejia wrote it), so it cannot be rebuilt; kejia kb "
                    "recover --new starts knowledge.yaml empty (the damaged file is kept)")
            sentences[ident] = dict(event["entry"], status="active")
            changes.append({"id": ident, "before": "new", "after": "active"})
        elif ident in sentences and kind == "undo" and changes:
            changes.pop()
            sentences[ident]["status"] = status
        elif ident in sentences and kind in ("forget", "on", "off"):
            changes.append({"id": ident, "before": sentences[ident]["status"], "after": status})
            sentences[ident]["status"] = status
    return sentences, changes


def _origin(folder: Path, events: list[tuple[int, Event]]) -> str:
    """The world file the KB was started with, as its create event names it."""
    for _, event in events:
        if event.get("event") == "create" and isinstance(event.get("world"), str):
            return str(Path(event["world"]).resolve())
    return str((folder / WORLD).resolve())


def _keep_damaged(folder: Path) -> Path | None:
    damaged = folder / KNOWLEDGE
    if not os.path.lexists(damaged):
        return None
    kept = folder / f"{KNOWLEDGE}.damaged-{now().replace(':', '')}"
    os.replace(damaged, kept)
    return kept


def _event_line(sentences: int, new: bool) -> str:
    return json.dumps({"time": now(), "event": "recover", "sentences": sentences,
                       "from": "nothing" if new else HISTORY}, ensure_ascii=False)
