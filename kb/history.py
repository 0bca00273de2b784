"""The history of a KB: ``history.jsonl``, one JSON event a line, appended, never rewritten.

An event says what changed: ``create`` (the world), ``teach`` (the entry, its rules
included, so that ``kejia kb recover`` can rebuild knowledge.yaml), ``forget``, ``on``,
``off``, ``undo`` and ``recover``. knowledge.yaml is saved before its event is appended,
so every sentence the history names is in knowledge.yaml; a missing one means the file
was cut short or replaced.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from kejia.kb import atomic
from kejia.kb._errors import KnowledgeBaseError, reason

Event = dict[str, Any]


def read_events(path: Path, *, strict: bool) -> list[tuple[int, Event]]:
    """(line number, event) for each event in the log at `path`, oldest first.

    A line torn by a crash is skipped. A line that is not UTF-8 is an error when
    `strict` (``kejia kb history``), and skipped otherwise (opening the KB).
    """
    try:
        data = atomic.read_bytes(path)
    except FileNotFoundError:
        return []
    except OSError as error:
        raise KnowledgeBaseError(f"{path}: cannot read the history: {reason(error)}") from None
    events = []
    for number, raw in enumerate(data.split(b"\n"), 1):
        try:
            line = raw.decode("utf-8")
        except UnicodeDecodeError:
            if strict:
                raise KnowledgeBaseError(
                    f"{path}:{number}: not UTF-8 text (damaged, or edited in another "
                    "encoding); the knowledge itself is in knowledge.yaml and the KB still "
                    "opens: mend or delete that line to read the history") from None
            continue
        try:
            event = json.loads(line)
        except json.JSONDecodeError:
            continue  # the last line of a crash mid-append
        if isinstance(event, dict):
            events.append((number, event))
    return events


def since_recovery(events: list[tuple[int, Event]]) -> list[tuple[int, Event]]:
    """The events after the last ``recover`` (all of them when there is none)."""
    starts = [i for i, (_, event) in enumerate(events) if event.get("event") == "recover"]
    return events[starts[-1] + 1:] if starts else events


def taught_ids(events: list[tuple[int, Event]]) -> set[int]:
    """The ids of the sentences the events say were taught."""
    return {event["id"] for _, event in events
            if event.get("event") == "teach" and isinstance(event.get("id"), int)}
