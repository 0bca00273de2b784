"""What a task request can come to besides planning: the dialogue's own outcomes.

The paper's dialogue results: a question back naming the candidates, a referent that
nothing in the world fits, or a request whose words do not fit together. Each is a type
on the planner's `Outcome` base, with the same schema-1 JSON; `RequestOutcome` is every
outcome a request can have, to match on.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Any, ClassVar

from kejia.planner.outcomes import Infeasible, NoPlanWithin, Outcome, Plan


class DialogueStatus(enum.Enum):
    """The status of the dialogue's own outcomes in schema-1 JSON."""

    CLARIFY = "clarify"
    UNKNOWN_REFERENT = "unknown_referent"
    ERROR = "error"


@dataclass(frozen=True)
class Clarification(Outcome):
    """A question back: which one is meant, or what the command leaves out."""

    status: ClassVar[DialogueStatus] = DialogueStatus.CLARIFY

    question: str
    candidates: tuple[str, ...] = ()  # the ids an answer may name
    reason: str = ""  # what is missing, when a role is ("'go' needs a place")

    @property
    def said(self) -> str:
        """The question back."""
        return self.question or self.reason

    def fields_json(self) -> dict[str, Any]:
        """The question, the candidates and what is missing."""
        return {"question": self.question, "candidates": list(self.candidates),
                "reason": self.reason or None}


@dataclass(frozen=True)
class UnknownReferent(Outcome):
    """A description that nothing (or too few things) in the world fits."""

    status: ClassVar[DialogueStatus] = DialogueStatus.UNKNOWN_REFERENT

    reason: str
    candidates: tuple[str, ...] = ()  # the too few that fit
    # the reason as data, for the dialogue to say in its language: the phrase (as the
    # user said it; the thing without its article when nothing fits) and how many it asks for
    phrase: str = ""
    needed: int = 0

    @property
    def said(self) -> str:
        """Why nothing fits."""
        return self.reason

    def fields_json(self) -> dict[str, Any]:
        """Why, and what fits."""
        return {"reason": self.reason or None, "candidates": list(self.candidates)}


@dataclass(frozen=True)
class RequestError(Outcome):
    """A request that cannot be meant: a role filled by the wrong kind of thing."""

    status: ClassVar[DialogueStatus] = DialogueStatus.ERROR

    reason: str
    candidates: tuple[str, ...] = ()  # the things the wrong-kind phrase names

    @property
    def said(self) -> str:
        """Why the request cannot be meant."""
        return self.reason

    def fields_json(self) -> dict[str, Any]:
        """Why, and the things named."""
        return {"reason": self.reason or None, "candidates": list(self.candidates)}


RequestOutcome = Plan | NoPlanWithin | Infeasible | Clarification | UnknownReferent | RequestError


def said_json(outcome: RequestOutcome, lang: str, said: str) -> dict[str, Any]:
    """The outcome's schema-1 JSON with what the reply says (README, *--json*).

    ``reason`` and ``question`` stay the planner's English, for the consumers of schema 1;
    ``lang`` is the reply's language and ``reply`` its question back or reason in it (null
    for a plan); an impossible task's reason as data, in no language, is ``reason_parts``.
    """
    return {**outcome.to_json(), **said_fields(outcome, lang, said)}


def said_fields(outcome: RequestOutcome | None, lang: str, said: str) -> dict[str, Any]:
    """``lang``, ``reply`` and (an impossible task's) ``reason_parts``, to add to a JSON."""
    found: dict[str, Any] = {"lang": lang, "reply": said or None}
    if isinstance(outcome, Infeasible):
        found["reason_parts"] = reason_parts(outcome)
    return found


def reason_parts(outcome: Infeasible) -> dict[str, Any]:
    """Why a task is impossible as data (the templates' fields, not their words).

    ``doing``: the task as the robot says it (or as the user said it); ``unmade``: the
    goal's (thing, state) pairs no action makes true; ``substrate``: each of the
    substrate's reasons as its parts, a template key of rules/replies/ and its ids.
    """
    return {"doing": outcome.doing, "unmade": [list(pair) for pair in outcome.unmade],
            "substrate": [[{"key": key, "values": list(values)} for key, values in parts]
                          for parts in outcome.substrate_parts]}
