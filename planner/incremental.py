"""Incremental ASP planning with one long-lived clingo Control (multi-shot).

As in clingo's ``examples/clingo/multishot/inc.py``: ground ``base`` and the state at
time 0, then add one step at a time (``step(t)``, ``state(t)``, ``check(t)``) and solve
with ``query(t)`` assumed true; the first horizon with an answer set gives a shortest
sequential plan. Each solve is bounded in time and can be cancelled.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, cast

import clingo
from clorm import unify

from kejia.kb.predicates import Holds, Occurs
from kejia.kb.world import World
from kejia.planner.compose import Parts
from kejia.planner.solving import Limits, PlanningError, Solver
from kejia.planner.substrate import Fluent, Substrate, default_substrate

__all__ = ["IncrementalPlanner", "PlanResult", "PlanningError", "Step"]

@dataclass(frozen=True)
class Step:
    """One action of a plan and the state after it."""

    t: int
    action: str
    state: tuple[str, ...]


@dataclass
class PlanResult:
    """A shortest plan, or why there is none within the horizon."""

    status: str  # plan | unknown
    steps: list[Step] = field(default_factory=list)
    initial_state: tuple[str, ...] = ()
    reason: str = ""
    time_s: float = 0.0

    @property
    def final_state(self) -> tuple[str, ...]:
        """The state after the last step (the initial state for an empty plan)."""
        return self.steps[-1].state if self.steps else self.initial_state

    def to_json(self) -> dict[str, Any]:
        """The plan as schema-1 JSON (see the README)."""
        return {"schema": 1, "status": self.status,
                "steps": [{"t": s.t, "action": s.action} for s in self.steps],
                "length": len(self.steps), "final_state": list(self.final_state),
                "reason": self.reason or None, "time_s": round(self.time_s, 4)}


class IncrementalPlanner:
    """Plans for one world and one composed program, one horizon at a time.

    `limits`, when given, is the request's deadline (made when it arrived); otherwise
    the planner has `time_limit` seconds from the start of `plan`.
    """

    def __init__(self, world: World, parts: Parts, max_steps: int = 30,
                 time_limit: float = 10.0, substrate: Substrate | None = None,
                 limits: Limits | None = None) -> None:
        self.max_steps = max_steps
        self.time_limit = limits.seconds if limits is not None else time_limit
        self.limits = limits
        self.substrate = substrate or default_substrate()
        self.solver = Solver(limits or Limits.within(time_limit))
        self._add(world, parts)

    def _add(self, world: World, parts: Parts) -> None:
        solver = self.solver
        solver.add_substrate(self.substrate)
        solver.add("base", [], world.asp())
        solver.add("base", [], "\n".join(parts.base))
        solver.add("state", ["t"], "\n".join(parts.state))
        solver.add("step", ["t"], "\n".join(parts.step))
        solver.add("check", ["t"], "#external query(t).\n" + "\n".join(parts.check))
        # Read back only the actions and the shown fluents (the plan and its states).
        solver.add("base", [], "#show occurs/2.")
        solver.add("state", ["t"], "\n".join(_show(f) for f in self.substrate.shown))

    def cancel(self) -> None:
        """Stop the running solve (from another thread)."""
        self.solver.cancel()

    def plan(self) -> PlanResult:
        """The shortest plan up to max_steps, or status unknown."""
        start = time.perf_counter()
        if self.limits is None:  # the time limit runs from here
            self.solver.limits = Limits.within(self.time_limit)
        limits = self.solver.limits
        self.solver.ground([("base", []), ("state", [clingo.Number(0)]),
                            ("check", [clingo.Number(0)])])
        for t in range(self.max_steps + 1):
            if t > 0:
                number = clingo.Number(t)
                self.solver.ground([("step", [number]), ("state", [number]),
                                    ("check", [number])])
            query = clingo.Function("query", [clingo.Number(t)])
            self.solver.control.assign_external(query, True)
            symbols = self._solve()
            if symbols is not None:
                return _result(symbols, t, time.perf_counter() - start)
            if self.solver.cancelled or limits.expired():
                break
            self.solver.control.release_external(query)
        elapsed = time.perf_counter() - start
        horizon = t
        why = ("cancelled" if self.solver.cancelled else
               f"no plan within {horizon} steps" if not limits.expired() else
               f"no plan found within the time limit of {self.time_limit:g} s "
               f"({horizon} steps tried)")
        return PlanResult("unknown", reason=why, time_s=elapsed)

    def _solve(self) -> list[clingo.Symbol] | None:
        """Solve the current horizon; the best model found in time, or None."""
        best: list[list[clingo.Symbol]] = []

        def keep(model: clingo.Model) -> None:
            best[:] = [list(model.symbols(shown=True))]

        self.solver.solve(keep)
        return best[0] if best else None


def _show(fluent: Fluent) -> str:
    """``#show holds(at(X1,X2),t) : holds(at(X1,X2),t).`` for a fluent of a plan's states."""
    args = ",".join(f"X{i}" for i in range(1, fluent.arity + 1))
    atom = f"holds({fluent.name}({args}),t)" if args else f"holds({fluent.name},t)"
    return f"#show {atom} : {atom}."


def _result(symbols: list[clingo.Symbol], length: int, elapsed: float) -> PlanResult:
    # The model shows only the actions and the fluents of a plan's states.
    facts = unify([Occurs, Holds], symbols)
    actions = {o.time: str(o.action) for o in facts.query(Occurs).all()}
    states: dict[int, list[str]] = {t: [] for t in range(length + 1)}
    for holds in facts.query(Holds).all():
        when = cast(int, holds.time)
        if when in states:
            states[when].append(f"holds({holds.fluent})")
    steps = [Step(t, actions[t], tuple(sorted(states[t]))) for t in sorted(actions)]
    return PlanResult("plan", steps, tuple(sorted(states[0])), time_s=elapsed)
