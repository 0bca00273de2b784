"""What planning a task can come to, as types: a plan, no plan within the limits, impossible.

As unified-planning's ``PlanGenerationResult``: each outcome is its own immutable value
with only its own fields, its ``status`` one member of one enum, and callers match on the
type. Every outcome gives the same schema-1 JSON (see the README) through one
``to_json()``; the dialogue adds its own outcomes (a question back, an unknown referent, a
request that cannot be understood) on the same base.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Any, ClassVar


class Status(enum.Enum):
    """The status of a planning outcome in schema-1 JSON: one per outcome type.

    Layers above the planner add outcomes of their own with their own enum (the dialogue's
    question back, say); the JSON reads the member's value, whatever enum it is of.
    """

    PLAN = "plan"
    NO_PLAN_WITHIN = "unknown"  # not proven impossible: no plan within the horizon or time
    INFEASIBLE = "infeasible"


# Schema 1 lists a plan's fields first and the others after them; an outcome that never
# reached the planner starts with an empty plan (the order is part of the schema).
PLANNED_KEYS = ("schema", "status", "steps", "length", "final_state", "reason", "time_s",
                "question", "candidates", "culprits", "assumed")
UNPLANNED_KEYS = ("schema", "steps", "length", "final_state", "time_s", "status", "question",
                  "candidates", "reason", "culprits", "assumed")


class Outcome:
    """The base of every outcome of a task: one status and one schema-1 JSON."""

    status: ClassVar[enum.Enum]
    json_keys: ClassVar[tuple[str, ...]] = UNPLANNED_KEYS

    @property
    def said(self) -> str:
        """What the robot says instead of a plan: the question back, or why not."""
        return ""

    def fields_json(self) -> dict[str, Any]:
        """This outcome's own fields as JSON; the schema's other keys take their defaults."""
        return {}

    def to_json(self) -> dict[str, Any]:
        """The outcome as the plan JSON of the README (schema 1)."""
        values: dict[str, Any] = {
            "schema": 1, "status": self.status.value, "steps": [], "length": 0,
            "final_state": [], "reason": None, "time_s": 0.0, "question": None,
            "candidates": [], "culprits": [], "assumed": [], **self.fields_json()}
        return {key: values[key] for key in self.json_keys}


@dataclass(frozen=True)
class Step:
    """One action of a plan and the state after it."""

    t: int
    action: str
    state: tuple[str, ...]


@dataclass(frozen=True)
class ProcedureUse:
    """A taught procedure a hierarchical plan went through: the task, and where its steps are.

    ``heat(milk1)`` by "To heat food, open the door of the microwave, …": each taught
    step bound to the world's things, with the plan step (t) it is; the steps between
    them are what the planner added (a goto, a pick-up the procedure leaves out).
    """

    task: str
    sentence: str
    steps: tuple[tuple[str, int], ...]

    def to_json(self) -> dict[str, Any]:
        """As in the plan JSON's "procedures" list."""
        return {"task": self.task, "sentence": self.sentence,
                "steps": [{"action": a, "t": t} for a, t in self.steps]}

    @property
    def name(self) -> str:
        """The procedure by its heading: "To heat food" (the sentence up to its comma)."""
        return self.sentence.partition(",")[0].rstrip(".")

    def listed(self) -> str:
        """Where its steps are in the plan: "steps 2, 4, 5 and 6"."""
        numbers = [str(t) for _, t in self.steps]
        joined = ", ".join(numbers[:-1]) + " and " + numbers[-1] if len(numbers) > 1 \
            else "".join(numbers)
        return f"step{'s' * (len(numbers) != 1)} {joined}"

    def said(self, source: str = "") -> str:
        """In words: "by the procedure 'To heat food' (manual.txt:44) for heat(milk1): …"."""
        where = f" ({source})" if source else ""
        return f"by the procedure '{self.name}'{where} for {self.task}: {self.listed()}"


@dataclass(frozen=True)
class Plan(Outcome):
    """A shortest plan: its steps from the initial state, and what was taken as said."""

    status: ClassVar[Status] = Status.PLAN
    json_keys: ClassVar[tuple[str, ...]] = (*PLANNED_KEYS, "method", "lower_bound")

    steps: tuple[Step, ...]
    initial_state: tuple[str, ...]
    time_s: float
    assumed: tuple[str, ...] = ()  # what the command said, taken as true over the world
    method: str = "flat"  # how it was found: "flat" or "hierarchical" (planner/hierarchical.py)
    # No plan is shorter than this: a flat plan's own length (every shorter horizon was
    # proven impossible), h+ of the delete relaxation for a hierarchical one
    # (planner/lower_bound.py); None when not known.
    lower_bound: int | None = None
    # the taught procedures a hierarchical plan went through (planner/hierarchical.py)
    procedures: tuple[ProcedureUse, ...] = ()

    @property
    def final_state(self) -> tuple[str, ...]:
        """The state after the last step (the initial state for an empty plan)."""
        return self.steps[-1].state if self.steps else self.initial_state

    def fields_json(self) -> dict[str, Any]:
        """The steps, the final state, the time, the assumptions and how it was found."""
        return {"steps": [{"t": s.t, "action": s.action} for s in self.steps],
                "length": len(self.steps), "final_state": list(self.final_state),
                "time_s": round(self.time_s, 4), "assumed": list(self.assumed),
                "method": self.method, "lower_bound": self.lower_bound}

    def to_json(self) -> dict[str, Any]:
        """Schema 1; a plan through taught procedures has their "procedures" last."""
        found = super().to_json()
        if self.procedures:  # an addition to schema 1: other plans' JSON is as it was
            found["procedures"] = [p.to_json() for p in self.procedures]
        return found


@dataclass(frozen=True)
class NoPlanWithin(Outcome):
    """No plan up to the horizon or the time limit; not proven impossible."""

    status: ClassVar[Status] = Status.NO_PLAN_WITHIN
    json_keys: ClassVar[tuple[str, ...]] = PLANNED_KEYS

    reason: str
    horizon: int  # the last number of steps tried
    time_limit: float
    time_s: float
    cancelled: bool = False
    assumed: tuple[str, ...] = ()

    @property
    def said(self) -> str:
        """Why there is no plan."""
        return self.reason

    def fields_json(self) -> dict[str, Any]:
        """Why, the time and the assumptions."""
        return {"reason": self.reason or None, "time_s": round(self.time_s, 4),
                "assumed": list(self.assumed)}


@dataclass(frozen=True)
class Culprit:
    """A sentence or a world fact that makes the task impossible."""

    source: str
    sentence: str | None = None
    fact: str | None = None
    entry: int | None = None  # the sentence's id in a knowledge base, when it is one

    def to_json(self) -> dict[str, Any]:
        """The culprit as in the plan JSON's "culprits" list."""
        data: dict[str, Any] = {"sentence": self.sentence, "source": self.source,
                                "fact": self.fact}
        return data if self.entry is None else {**data, "id": self.entry}


@dataclass(frozen=True)
class Infeasible(Outcome):
    """Provably impossible (even in the relaxation), with what makes it so."""

    status: ClassVar[Status] = Status.INFEASIBLE

    reason: str  # in English, as the plan JSON gives it
    culprits: tuple[Culprit, ...] = ()
    # The reason as data, for the dialogue to say in its language (explain.py): the task
    # as the robot says it ("bring you the milk"), the goal fluents no action makes true
    # as (thing, state) pairs (("milk", "hot"); a fluent not of one thing is ("", "hot(X)")),
    # and the reasons in the substrate's own words (substrate.yaml: too_large, unreachable).
    doing: str = ""
    unmade: tuple[tuple[str, str], ...] = ()
    substrate_reasons: tuple[str, ...] = ()
    # the same reasons as data, each as its parts (a template key of rules/replies/ and its
    # words, ids as the world has them): ("unreachable", ("kitchen",)), ("closed", doors), …
    substrate_parts: tuple[tuple[tuple[str, tuple[str, ...]], ...], ...] = ()

    @property
    def said(self) -> str:
        """Why the task is impossible."""
        return self.reason

    def fields_json(self) -> dict[str, Any]:
        """Why, and the sentences and facts responsible."""
        return {"reason": self.reason or None,
                "culprits": [c.to_json() for c in self.culprits]}
