"""A plan executed step by step in the scene: predicted against observed after each step.

The predicted state is the plan's own (``Step.state``) restricted to the fluents the scene
observes (rules/sim: ``observe.observed``, a taught fluent renamed by ``predicted_as``:
``falling`` is what the observation calls ``fallen``); a divergence is what one has and
the other lacks. No replanning yet: execution goes on after a divergence, so the whole
run is reported (issue 11, point 4 will stop and replan there).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

from kejia.planner.outcomes import Plan
from kejia.sim_bridge.observe import observe
from kejia.sim_bridge.routines import run_action
from kejia.sim_bridge.scene import Scene


@dataclass(frozen=True)
class StepReport:
    """One executed step: the routine's outcome, and predicted against observed."""

    t: int
    action: str
    ok: bool
    detail: str
    predicted: frozenset[str]
    observed: frozenset[str]
    cpu_s: float
    wall_s: float = 0.0

    @property
    def missing(self) -> list[str]:
        """Predicted but not observed."""
        return sorted(self.predicted - self.observed)

    @property
    def unexpected(self) -> list[str]:
        """Observed but not predicted."""
        return sorted(self.observed - self.predicted)

    @property
    def diverged(self) -> bool:
        """Whether the step's outcome differs from the plan's prediction."""
        return bool(self.missing or self.unexpected)

    def to_json(self) -> dict[str, Any]:
        """Schema-1 JSON of the step."""
        return {"t": self.t, "action": self.action, "ok": self.ok, "detail": self.detail,
                "diverged": self.diverged, "predicted_not_observed": self.missing,
                "observed_not_predicted": self.unexpected, "cpu_s": round(self.cpu_s, 4),
                "wall_s": round(self.wall_s, 4)}


def comparable(scene: Scene, atoms: tuple[str, ...] | frozenset[str]) -> frozenset[str]:
    """The atoms of the fluents the scene observes, taught names renamed to the observation's."""
    observed = set(scene.dims.get("observe", "observed"))
    renamed = scene.dims.get("observe", "predicted_as")
    kept = set()
    for atom in atoms:
        inner = atom[len("holds("):-1] if atom.startswith("holds(") else atom
        name = inner.split("(", 1)[0]
        name_seen = renamed.get(name, name)
        if name_seen in observed:
            kept.add("holds(" + name_seen + inner[len(name):] + ")")
    return frozenset(kept)


def initial_divergence(scene: Scene, plan: Plan) -> tuple[list[str], list[str]]:
    """What the plan assumes at time 0 that the scene does not show, and the reverse."""
    predicted, seen = comparable(scene, plan.initial_state), observe(scene)
    return sorted(predicted - seen), sorted(seen - predicted)


def execute(scene: Scene, plan: Plan) -> list[StepReport]:
    """Run every step of `plan`, observing after each (going on after a divergence)."""
    reports = []
    for step in plan.steps:
        started, wall = time.process_time(), time.perf_counter()
        outcome = run_action(scene, step.action)
        seen = observe(scene)
        reports.append(StepReport(step.t, step.action, outcome.ok, outcome.detail,
                                  comparable(scene, step.state), seen,
                                  time.process_time() - started, time.perf_counter() - wall))
    return reports
