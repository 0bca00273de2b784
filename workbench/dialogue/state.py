"""The dialogue's state between turns: what "Why?" refers to, a question waiting, what was said.

It is kept in the KB folder's dialogue.yaml, so the next turn (in this process or the next
``kejia ask``) continues the dialogue. The KB reads and writes that file as plain data;
``DialogueState.load`` and ``dump`` turn it into these types and back, in the same format.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field
from typing import Any


class TurnKind(enum.Enum):
    """What the last turn was, as dialogue.yaml's ``last.kind`` says it."""

    TASK = "task"
    CANCELLED = "cancelled"  # a task cancelled before its plan was found
    QUESTION = "question"
    REFUSED = "refused"
    LEARNED = "learned"
    CHANGED = "changed"  # forgotten, switched or undone
    UNKNOWN = "unknown"  # a task with no plan within the limits (the time, the steps)


@dataclass(frozen=True)
class LastTurn:
    """The last turn "Why?" explains."""

    kind: TurnKind
    text: str
    answer: str | None = None  # a task's answer to its question back
    because: str = ""  # a refusal's conflicts, in words

    @classmethod
    def load(cls, data: object) -> LastTurn | None:
        """The last turn saved in dialogue.yaml; None for a missing or damaged one."""
        if not isinstance(data, dict) or not isinstance(data.get("text"), str):
            return None
        kind = next((k for k in TurnKind if k.value == data.get("kind")), None)
        answer, because = data.get("answer"), data.get("because", "")
        if kind is None or not isinstance(because, str) \
                or not (answer is None or isinstance(answer, str)):
            return None
        return cls(kind, data["text"], answer, because)

    def dump(self) -> dict[str, Any]:
        """The turn as dialogue.yaml keeps it: a task's answer, a refusal's because."""
        data: dict[str, Any] = {"kind": self.kind.value, "text": self.text}
        if self.kind in (TurnKind.TASK, TurnKind.CANCELLED):
            data["answer"] = self.answer
        if self.kind in (TurnKind.REFUSED, TurnKind.UNKNOWN):
            data["because"] = self.because
        return data


@dataclass(frozen=True)
class Pending:
    """A task whose question back waits for its answer ("the red one")."""

    task: str
    question: str | None = None

    @classmethod
    def load(cls, data: object) -> Pending | None:
        """The waiting question saved in dialogue.yaml; None for a missing or damaged one."""
        if not isinstance(data, dict) or not isinstance(data.get("task"), str):
            return None
        asked = data.get("question")
        return cls(data["task"], asked if isinstance(asked, str) else None)

    def dump(self) -> dict[str, Any]:
        """The question as dialogue.yaml keeps it."""
        return {"task": self.task, "question": self.question}


@dataclass
class DialogueState:
    """What the dialogue remembers between turns."""

    last: LastTurn | None = None
    pending: Pending | None = None
    said: list[str] = field(default_factory=list)  # the input history, oldest first
    context: str | None = None  # the last understood sentences, for the next 'it'
    planned: LastTurn | None = None  # the last task that had a plan ("Do it."; doit, flagged)

    @classmethod
    def load(cls, data: object) -> DialogueState:
        """The state from dialogue.yaml's data; a damaged part is dropped, not fatal."""
        if not isinstance(data, dict):
            return cls()
        said = data.get("said")
        context = data.get("context")
        return cls(LastTurn.load(data.get("last")), Pending.load(data.get("pending")),
                   [s for s in said if isinstance(s, str)] if isinstance(said, list) else [],
                   context if isinstance(context, str) else None,
                   LastTurn.load(data.get("planned")))

    def dump(self) -> dict[str, Any]:
        """The state as dialogue.yaml keeps it (``last``, ``pending``, ``said``, ``planned``…)."""
        data: dict[str, Any] = {}
        if self.last is not None:
            data["last"] = self.last.dump()
        if self.pending is not None:
            data["pending"] = self.pending.dump()
        if self.planned is not None:
            data["planned"] = self.planned.dump()
        return {**data, "said": list(self.said), "context": self.context}
