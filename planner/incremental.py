"""Incremental ASP planning with one long-lived clingo Control (multi-shot).

As in clingo's ``examples/clingo/multishot/inc.py``: ground ``base`` and the state at
time 0, then add one step at a time (``step(t)``, ``state(t)``, ``check(t)``) and solve
with ``query(t)`` assumed true; the first horizon with an answer set gives a shortest
sequential plan. Each solve is bounded in time and can be cancelled.
"""

from __future__ import annotations

import threading
import time

import clingo

from kejia.kb.world import World
from kejia.planner import substrate
from kejia.planner.compose import Parts
from kejia.planner.outcomes import NoPlanWithin, Plan, Step
from kejia.transform.errors import CompileError

INERTIAL = ("at", "on", "in", "holding", "with", "open", "pushed")
_BINARY = ("at", "on", "in", "with")
_UNARY = ("holding", "open", "pushed")


class PlanningError(CompileError):
    """The composed program could not be grounded or solved."""


class IncrementalPlanner:
    """Plans for one world and one composed program, one horizon at a time."""

    def __init__(self, world: World, parts: Parts, max_steps: int = 30,
                 time_limit: float = 10.0) -> None:
        self.max_steps = max_steps
        self.time_limit = time_limit
        self.messages: list[str] = []
        self.control = clingo.Control(["--warn=none"], logger=self._log, message_limit=20)
        self._cancel = threading.Event()
        self._handle: clingo.SolveHandle | None = None
        self._add(world, parts)

    def _log(self, _code: clingo.MessageCode, message: str) -> None:
        self.messages.append(message)

    def _add(self, world: World, parts: Parts) -> None:
        substrate.add(self.control, "household.lp")
        self.control.add("base", [], world.asp())
        self.control.add("base", [], "\n".join(parts.base))
        self.control.add("state", ["t"], "\n".join(parts.state))
        self.control.add("step", ["t"], "\n".join(parts.step))
        self.control.add("check", ["t"], "#external query(t).\n" + "\n".join(parts.check))
        # Read back only the actions and the inertial fluents (the plan and its states).
        self.control.add("base", [], "#show occurs/2.")
        self.control.add("state", ["t"], "\n".join(
            [f"#show holds({name}(X,Y),t) : holds({name}(X,Y),t)." for name in _BINARY]
            + [f"#show holds({name}(X),t) : holds({name}(X),t)." for name in _UNARY]))

    def cancel(self) -> None:
        """Stop the running solve (from another thread)."""
        self._cancel.set()
        if self._handle is not None:
            self._handle.cancel()

    def _ground(self, parts: list[tuple[str, list[clingo.Symbol]]]) -> None:
        try:
            self.control.ground(parts)
        except RuntimeError:
            raise PlanningError("the planning program could not be grounded: "
                                + "; ".join(m.strip() for m in self.messages)) from None

    def plan(self) -> Plan | NoPlanWithin:
        """The shortest plan up to max_steps, or why there is none within the limits."""
        start = time.perf_counter()
        self._ground([("base", []), ("state", [clingo.Number(0)]),
                      ("check", [clingo.Number(0)])])
        for t in range(self.max_steps + 1):
            if t > 0:
                number = clingo.Number(t)
                self._ground([("step", [number]), ("state", [number]), ("check", [number])])
            query = clingo.Function("query", [clingo.Number(t)])
            self.control.assign_external(query, True)
            symbols = self._solve(start)
            if symbols is not None:
                return _result(symbols, t, time.perf_counter() - start)
            if self._cancel.is_set() or time.perf_counter() - start > self.time_limit:
                break
            self.control.release_external(query)
        elapsed = time.perf_counter() - start
        horizon = t
        why = ("cancelled" if self._cancel.is_set() else
               f"no plan within {horizon} steps" if elapsed <= self.time_limit else
               f"no plan found within the time limit of {self.time_limit:g} s "
               f"({horizon} steps tried)")
        return NoPlanWithin(why, horizon, self.time_limit, elapsed, self._cancel.is_set())

    def _solve(self, start: float) -> list[clingo.Symbol] | None:
        """Solve the current horizon; the best model found in time, or None."""
        remaining = max(0.01, self.time_limit - (time.perf_counter() - start))
        best: list[list[clingo.Symbol]] = []

        def keep(model: clingo.Model) -> None:
            best[:] = [list(model.symbols(shown=True))]

        handle = self.control.solve(on_model=keep, async_=True)
        self._handle = handle
        try:
            if not handle.wait(remaining):
                handle.cancel()
            handle.get()
        finally:
            self._handle = None
        return best[0] if best else None


def _result(symbols: list[clingo.Symbol], length: int, elapsed: float) -> Plan:
    actions: dict[int, str] = {}
    states: dict[int, list[str]] = {t: [] for t in range(length + 1)}
    for symbol in symbols:
        if symbol.name == "occurs" and len(symbol.arguments) == 2:
            actions[symbol.arguments[1].number] = str(symbol.arguments[0])
        elif (symbol.name == "holds" and len(symbol.arguments) == 2
              and symbol.arguments[1].type == clingo.SymbolType.Number
              and symbol.arguments[0].name in INERTIAL):
            when = symbol.arguments[1].number
            if when in states:
                states[when].append(f"holds({symbol.arguments[0]})")
    steps = [Step(t, actions[t], tuple(sorted(states[t]))) for t in sorted(actions)]
    return Plan(tuple(steps), tuple(sorted(states[0])), elapsed)
