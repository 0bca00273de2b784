"""What one turn of the dialogue gave: its kind, the robot's words and the details.

The kind is one of the paper's dialogue results (learned, refused, plan, clarify,
infeasible, answer, …); the CLI's exit code follows from it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from kejia.grammar.errors import KejiaError, LsnlSyntaxError
from kejia.kb.store import Entry
from kejia.transform.engine import Translation
from kejia.workbench.dialogue.outcomes import RequestOutcome, said_fields

# A turn's kind; the CLI's exit code follows from it.
POSITIVE = ("learned", "known", "plan", "answer", "explanation", "forgotten", "undone",
            "switched", "executed")
NEGATIVE = ("refused", "clarify", "infeasible", "unknown", "unknown_referent", "nothing",
            "not_met", "cancelled")

@dataclass
class Reply:
    """What happened in one turn of the dialogue (JSON: ``to_json``)."""

    kind: str
    text: str
    said: str = ""
    entries: list[Entry] = field(default_factory=list)
    translations: list[Translation] = field(default_factory=list)
    outcome: RequestOutcome | None = None
    answers: list[str] = field(default_factory=list)
    conflicts: list[dict[str, Any]] = field(default_factory=list)
    error: dict[str, Any] | None = None
    time_s: float = 0.0
    negative: bool = False  # an answer that is "no" or "I do not know"
    execution: dict[str, Any] | None = None  # "Do it.": the run in physics (kejia sim's JSON)
    words: str = ""  # a plan said in words ("I will go to the dining room, …"; verbalise.py)
    lang: str = "en"  # the language of the reply (the session's, as it answered)
    outcome_said: str = ""  # the outcome's question back or reason, as `text` says it

    @property
    def exit_code(self) -> int:
        """0 for a positive result, 1 for a negative one, 2 for bad input."""
        if self.kind in POSITIVE:
            return 1 if self.negative else 0
        return 1 if self.kind in NEGATIVE else 2

    def to_json(self) -> dict[str, Any]:
        """The turn as JSON (schema 1); a plan's fields as in ``kejia plan --json``."""
        return {"schema": 1, "kind": self.kind, "text": self.text, "said": self.said,
                "words": self.words,
                # the reply's language, its question back or reason as said, and an
                # impossible task's reason as data (the outcome is schema 1's, in English)
                **said_fields(self.outcome, self.lang, self.outcome_said),
                "entries": [e.to_json() for e in self.entries],
                "translations": [t.to_json() for t in self.translations],
                "outcome": self.outcome.to_json() if self.outcome else None,
                "answers": self.answers, "negative": self.negative,
                "conflicts": self.conflicts, "error": self.error,
                "execution": self.execution,
                "time_s": round(self.time_s, 4)}


def error_reply(said: str, error: KejiaError) -> Reply:
    """A turn that could not be understood, with where it went wrong."""
    detail: dict[str, Any] = {"message": str(error)}
    if isinstance(error, LsnlSyntaxError):
        detail.update(line=error.line, column=error.column)
    return Reply("error", str(error), said, error=detail)
