"""One place that talks to the solver: every clingo ``Control`` of the project is made here.

A `Solver` is a Control with the project's options, a logger that keeps clingo's
messages as readable text, a message limit, a deadline and cancellation. Grounding
errors become a `PlanningError` that quotes those messages. A request's `Limits` are
made once, when it arrives, and passed down, so grounding and every solve of the
request share one deadline (grounding itself cannot be interrupted; it is checked
before and after, and a request runs in a worker process killed at the deadline:
planner/worker.py).
"""

from __future__ import annotations

import re
import threading
import time
from collections import OrderedDict
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import cast

import clingo
from clingo import ast

from kejia.grammar.errors import KejiaError
from kejia.kb.world import World
from kejia.planner.substrate import Substrate, default_substrate, guarded

__all__ = ["Limits", "Message", "Now", "OutOfTime", "PlanningError", "Solver", "initial_model",
           "now_of", "world_text"]

Part = tuple[str, Sequence[clingo.Symbol]]


class PlanningError(KejiaError):
    """A program could not be grounded or solved; the message quotes clingo."""


class OutOfTime(PlanningError):
    """A solve whose whole answer was needed stopped first (the deadline, or a cancel)."""


@dataclass(frozen=True)
class Limits:
    """How long a request may run: one deadline (``time.monotonic()``) for all its work.

    Attributes:
        seconds: the budget the deadline was made from, for messages.
        deadline: the monotonic time at which the request must stop.
    """

    seconds: float
    deadline: float

    @classmethod
    def within(cls, seconds: float) -> Limits:
        """Limits that end `seconds` from now."""
        return cls(seconds, time.monotonic() + seconds)

    @classmethod
    def none(cls) -> Limits:
        """No deadline (a query over the world at time 0, a consistency check)."""
        return cls(float("inf"), float("inf"))

    def remaining(self) -> float:
        """Seconds left before the deadline (0 when it has passed)."""
        return max(0.0, self.deadline - time.monotonic())

    def expired(self) -> bool:
        """Whether the deadline has passed."""
        return time.monotonic() >= self.deadline


# clingo's message codes in a user's words (the message itself says where and what).
_KINDS = {
    clingo.MessageCode.OperationUndefined: "undefined operation",
    clingo.MessageCode.RuntimeError: "error",
    clingo.MessageCode.AtomUndefined: "atom in no rule head",
    clingo.MessageCode.FileIncluded: "file included twice",
    clingo.MessageCode.VariableUnbounded: "unbounded variable",
    clingo.MessageCode.GlobalVariable: "global variable in a tuple",
    clingo.MessageCode.Other: "note",
}


@dataclass(frozen=True)
class Message:
    """One message of clingo: its code and its text."""

    code: clingo.MessageCode
    text: str

    def __str__(self) -> str:
        lines = [line.strip() for line in self.text.strip().splitlines() if line.strip()]
        return f"{_KINDS.get(self.code, 'note')}: " + " ".join(lines)


@dataclass
class Solver:
    """A clingo Control made the one way: options, logger, limits and cancellation.

    Attributes:
        limits: the request's deadline; solving stops there.
        warnings: keep clingo's warnings too (by default only errors are reported).
        message_limit: how many messages clingo passes on.
    """

    limits: Limits = field(default_factory=Limits.none)
    warnings: bool = False
    message_limit: int = 20
    messages: list[Message] = field(default_factory=list)

    def __post_init__(self) -> None:
        options = [] if self.warnings else ["--warn=none"]
        self.control = clingo.Control(options, logger=self._log,
                                      message_limit=self.message_limit)
        self._cancel = threading.Event()
        self._handle: clingo.SolveHandle | None = None
        self._solving = False

    def _log(self, code: clingo.MessageCode, text: str) -> None:
        # clingo calls this from C: it must not raise.
        self.messages.append(Message(code, text))

    def set_option(self, group: str, key: str, value: str) -> None:
        """One option of clingo's configuration tree (``solver.heuristic = Domain``)."""
        section = getattr(self.control.configuration, group)
        if not isinstance(section, clingo.Configuration):
            raise ValueError(f"clingo has no option group {group!r}")
        setattr(section, key, value)

    @property
    def cancelled(self) -> bool:
        """Whether `cancel` was called."""
        return self._cancel.is_set()

    def cancel(self) -> None:
        """Stop the running solve and any later one (safe from another thread)."""
        self._cancel.set()
        if self._handle is not None:
            self._handle.cancel()
        elif self._solving:
            self.control.interrupt()

    def add(self, part: str, parameters: Sequence[str], text: str) -> None:
        """Add program text to a part (``base``, ``state(t)``, …)."""
        try:
            self.control.add(part, list(parameters), text)
        except RuntimeError:
            raise self._error("the program could not be parsed") from None

    def add_guarded(self, part: str, parameters: Sequence[str], text: str) -> None:
        """Add program text to a timed part, each rule guarded as the planner's substrate."""
        statements: list[ast.AST] = []
        header = f"#program {part}({','.join(parameters)}).\n" if parameters else ""
        try:
            ast.parse_string(header + text, statements.append, logger=self._log,
                             message_limit=self.message_limit)
        except RuntimeError:
            raise self._error("the program could not be parsed") from None
        self.add_statements(guarded(statements))

    def add_statements(self, statements: Iterable[ast.AST]) -> None:
        """Add parsed statements (a substrate's programs)."""
        with ast.ProgramBuilder(self.control) as builder:
            for statement in statements:
                builder.add(statement)

    def add_substrate(self, substrate: Substrate, relaxed: bool = False) -> None:
        """Add a substrate's programs, and its relaxed model when `relaxed`."""
        self.add_statements(substrate.statements())
        if relaxed:
            self.add_statements(substrate.relaxed_statements())

    def ground(self, parts: Sequence[Part]) -> None:
        """Ground the parts; a clingo error becomes a PlanningError with its messages."""
        try:
            self.control.ground([(name, list(arguments)) for name, arguments in parts])
        except RuntimeError:
            raise self._error("the planning program could not be grounded") from None

    def _error(self, what: str) -> PlanningError:
        return PlanningError(f"{what}: " + "; ".join(str(m) for m in self.messages))

    def solve(self, on_model: Callable[[clingo.Model], bool | None] | None = None
              ) -> clingo.SolveResult | None:
        """Solve until done, the deadline or a cancel; None when it was stopped before."""
        if self.cancelled or self.limits.expired():
            return None
        try:
            if self.limits.deadline == float("inf"):  # no thread needed: cancel interrupts
                self._solving = True
                try:
                    return cast(clingo.SolveResult, self.control.solve(on_model=on_model))
                finally:
                    self._solving = False
            handle = cast(clingo.SolveHandle, self.control.solve(on_model=on_model,
                                                                  async_=True))
            self._handle = handle
            if self.cancelled:  # cancelled while the solve was starting
                handle.cancel()
            try:
                if not handle.wait(self.limits.remaining()):
                    handle.cancel()
                return handle.get()
            finally:
                self._handle = None
        except RuntimeError:
            raise self._error("the program could not be solved") from None

    def first_model(self, shown: bool = False) -> set[clingo.Symbol] | None:
        """Every atom of the first answer set (or only the shown ones), or None when none.

        Raises:
            OutOfTime: the deadline passed or the solve was cancelled before an answer.
        """
        found: list[set[clingo.Symbol]] = []

        def keep(model: clingo.Model) -> bool:
            found.append(set(model.symbols(shown=True) if shown else model.symbols(atoms=True)))
            return False  # one model is enough

        self._complete(self.solve(keep), bool(found))
        return found[0] if found else None

    def atoms(self, shown: bool = False) -> set[clingo.Symbol]:
        """The atoms (or only the shown ones) true in any answer set (none when none).

        Raises:
            OutOfTime: the deadline passed or the solve was cancelled before the end.
        """
        found: set[clingo.Symbol] = set()

        def gather(model: clingo.Model) -> None:
            found.update(model.symbols(shown=True) if shown else model.symbols(atoms=True))

        self._complete(self.solve(gather))
        return found

    def _complete(self, result: clingo.SolveResult | None, enough: bool = False) -> None:
        if not enough and (result is None or result.interrupted):
            raise OutOfTime("no answer within the time limit" if not self.cancelled
                            else "cancelled")


_IDENTIFIER = re.compile(r"[a-z][A-Za-z0-9_]*")


def world_text(world: World, substrate: Substrate, programs: Iterable[str]) -> str:
    """The world's facts for a Control of this substrate and these programs (rules as text).

    Without the sorts that neither the substrate nor a program names: a predicate no
    rule reads changes no answer, and a world of a thousand things has a thousand sorts
    of their ids alone (``cup1(cup1)``), which would be parsed and grounded for nothing.
    """
    names = substrate.names().union(*(_IDENTIFIER.findall(text) for text in programs))
    return world.asp_for(names)


def initial_model(world: World, base: Sequence[str], state: Sequence[str] = (),
                  substrate: Substrate | None = None, limits: Limits | None = None,
                  show: Sequence[str] = ()) -> set[clingo.Symbol] | None:
    """Every atom true at time 0 of the world, the substrate and the given rules.

    `base` are rules over time 0, `state` rules of ``state(t)`` (grounded for t = 0);
    `show` (signatures such as ``"kejia_candidate/2"``) keeps only those atoms, which is
    much cheaper to read back than the whole model. None when there is no answer set.
    """
    substrate = substrate or default_substrate()
    solver = Solver(limits or Limits.none())
    solver.add_substrate(substrate)
    solver.add("base", [], world_text(world, substrate, [*base, *state, *show]))
    solver.add("base", [], "\n".join(base))
    solver.add("state", ["t"], "\n".join(state))
    if show:
        solver.add("base", [], "".join(f"#show {signature}." for signature in show))
    solver.ground([("base", []), ("state", [clingo.Number(0)])])
    return solver.first_model(shown=bool(show))


class Now:
    """A world at time 0, grounded once, that answers many questions about now.

    Reading the world and grounding the substrate's state at time 0 is most of the cost
    of a question such as "which things are cans on the table" (referents.py), and a
    session or a benchmark asks many of them of one world. Here the state at 0 is
    grounded once with every pair of things together (no ``planning.``: what is where
    now, for questions), so a question needs no offers (``paired``); each question is a
    program part of its own, grounded on top, under a head of its own (an atom is
    defined in one part only). Time 0 is deterministic, so grounding decides each
    answer: `facts` says None when it did not, and the caller asks a Control of its own.
    """

    def __init__(self, world_asp: str, substrate: Substrate) -> None:
        self.solver = Solver(Limits.none())
        self.solver.add_substrate(substrate)
        self.solver.add("base", [], world_asp)
        self.solver.ground([("base", []), ("state", [clingo.Number(0)])])
        # A world that breaks a constraint at time 0 has no answer set: nothing fits.
        # Only whether there is one is read (copying the model of every pair costs more
        # than grounding it).
        result = self.solver.solve()
        self.consistent = result is not None and bool(result.satisfiable)
        self.asked = 0
        self.lock = threading.Lock()  # a Control serves one caller at a time

    def head(self) -> str:
        """A fresh predicate name for the next question's answers."""
        self.asked += 1
        return f"kejia_now_{self.asked}"

    def facts(self, head: str, arity: int, rules: Sequence[str]
              ) -> set[tuple[clingo.Symbol, ...]] | None:
        """The arguments of each `head` atom the rules make true at time 0.

        None when grounding did not decide every one of them (ask a Control of its own).
        """
        with self.lock:
            part = f"{head}_part"
            self.solver.add(part, [], "\n".join(rules))
            self.solver.ground([(part, [])])
            if not self.consistent:
                return set()
            found: set[tuple[clingo.Symbol, ...]] = set()
            for atom in self.solver.control.symbolic_atoms.by_signature(head, arity):
                if not atom.is_fact:
                    return None
                found.add(tuple(atom.symbol.arguments))
            return found


# The worlds whose time 0 is kept grounded (a session's, a benchmark's layouts), and how
# many questions one Control takes before it is made afresh: each adds a program part.
_NOW_KEPT = 4
_NOW_QUESTIONS = 1000
_now: OrderedDict[tuple[Substrate, str], Now] = OrderedDict()
# Worlds asked about once: a world a command changed (a thing where the command says it
# is) is mostly asked about once, and grounding every pair costs more than one question.
_asked_once: OrderedDict[tuple[Substrate, str], None] = OrderedDict()
_now_lock = threading.Lock()
# A kept time 0 grounds every pair of things together: in a world of many things that
# grows with the square of their number (500 things on four tables: about 60,000
# pairs; 3,000: two million), and costs more than the questions it would save, each of
# which a Control of its own answers in time linear in the world.
NOW_MAX_THINGS = 500


def now_of(world: World, substrate: Substrate | None = None) -> Now | None:
    """The kept `Now` of this world's facts, from the second question of it on.

    None at the first, and for a world of more than NOW_MAX_THINGS things: ask a Control
    of its own.
    """
    if len(world.things) > NOW_MAX_THINGS:
        return None
    key = (substrate or default_substrate(), world.asp())
    with _now_lock:
        found = _now.get(key)
        if found is not None and found.asked < _NOW_QUESTIONS:
            _now.move_to_end(key)
            return found
        if found is None and key not in _asked_once:
            _asked_once[key] = None
            if len(_asked_once) > 16 * _NOW_KEPT:
                _asked_once.popitem(last=False)
            return None
        made = _now[key] = Now(key[1], key[0])
        _now.move_to_end(key)
        if len(_now) > _NOW_KEPT:
            _now.popitem(last=False)
        return made
