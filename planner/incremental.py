"""Incremental ASP planning with one long-lived clingo Control (multi-shot).

As in clingo's ``examples/clingo/multishot/inc.py``: ground ``base`` and the state at
time 0, add the steps (``step(t)``, ``state(t)``, ``check(t)``) and solve with
``query(t)`` assumed true, one horizon after the other; the first horizon with an
answer set gives a shortest sequential plan. Steps are grounded a few at a time (a
ground call costs about as much as three steps): every rule of a step is guarded by the
external ``kejia_active(t)``, turned on when its horizon is tried, so the steps grounded
ahead are off and the horizons are still tried in order. Each solve is bounded in time
and can be cancelled.
"""

from __future__ import annotations

import re
import time
from collections.abc import Sequence
from dataclasses import dataclass, replace

import clingo
from clorm import FactBase

from kejia.kb.predicates import Holds, Occurs
from kejia.kb.world import World
from kejia.planner.compose import PLANNING, Parts
from kejia.planner.outcomes import NoPlanWithin, Plan, Step
from kejia.planner.solving import Limits, Part, PlanningError, Solver, world_text
from kejia.planner.substrate import ACTIVE, Fluent, Substrate, Unmoved, default_substrate

__all__ = ["IncrementalPlanner", "PlanningError", "lean_world", "unmoved_things",
           "with_fluents", "with_unmoved"]

# Steps grounded per call: a call costs about as much as three steps, and most plans of
# a task are a few steps long.
STEPS_PER_GROUND = 4
# Worlds of more things than this ground base in a call of its own (_ground_start).
SPLIT_ABOVE = 200
# The goal's check (planner/compose.py): a horizon without a ground goal(t) has no plan.
_NEEDS_GOAL = ":- query(t), not goal(t)."

class IncrementalPlanner:
    """Plans for one world and one composed program, one horizon at a time.

    `limits`, when given, is the request's deadline (made when it arrived); otherwise
    the planner has `time_limit` seconds from the start of `plan`.
    """

    # Whether a horizon needs goal(t) (the check of a composed task; a subclass with a
    # program of its own, pddl_import's, keeps solving every horizon)
    _goal_needed = False
    # How many things the world has, and the substrate's unmoved things (its declaration,
    # and those of this world once base is grounded); none in a program of its own
    _things = 0
    _unmoved_by: Unmoved | None = None
    _unmoved: frozenset[str] = frozenset()

    def __init__(self, world: World, parts: Parts, max_steps: int = 30,
                 time_limit: float = 10.0, substrate: Substrate | None = None,
                 limits: Limits | None = None, relaxed: Sequence[str] = ()) -> None:
        self.max_steps = max_steps
        self.time_limit = limits.seconds if limits is not None else time_limit
        self.limits = limits
        self.substrate = substrate or default_substrate()
        self.solver = Solver(limits or Limits.within(time_limit))
        self._grounded = -1  # the last step grounded (-1: nothing yet)
        self._unmoved_by = self.substrate.unmoved
        self._goal_needed = _NEEDS_GOAL in parts.check
        self._things = len(world.things)
        self._add(world, parts, relaxed)
        if relaxed and self.substrate.relaxed is not None:
            # The feasibility check's relaxed model, in the same program: it reads the same
            # world and state at 0, so one grounding serves both (feasibility.check_planned).
            self.solver.add_statements(self.substrate.relaxed_statements())
            self.solver.add("base", [], "\n".join(relaxed))

    def _add(self, world: World, parts: Parts, relaxed: Sequence[str] = ()) -> None:
        solver = self.solver
        # Every rule of a step is guarded by kejia_active(t): steps are grounded several
        # at a time (each ground call has a fixed cost) and turned on one by one.
        solver.add_statements(self.substrate.guarded_statements())
        # Time 0 is always on: a fact, so the grounder still evaluates the state at 0 in full.
        solver.add("base", [], f"{ACTIVE}(0).")
        solver.add("state", ["t"], f"#external {ACTIVE}(t) : t > 0.")
        solver.add("base", [], world_text(world, self.substrate, [
            *parts.base, *parts.state, *parts.step, *parts.check, *relaxed]))
        solver.add("base", [], "\n".join(parts.base))
        # The substrate grounds at time 0 only what a plan can need (not every pair of
        # things together, as a question about now does).
        solver.add("base", [], PLANNING)
        solver.add_guarded("state", ["t"], "\n".join(parts.state))
        solver.add_guarded("step", ["t"], "\n".join(parts.step))
        solver.add("check", ["t"], "#external query(t).\n" + "\n".join(parts.check))
        # Read back only the actions and the shown fluents (the plan and its states).
        solver.add("base", [], "#show occurs/2.")
        # What taught causal rules conclude (falling) is shown too: the fall a plan avoids.
        taught = [Fluent(name, arity, False, True) for name, arity in sorted(parts.fluents.items())
                  if name not in {f.name for f in self.substrate.fluents}]
        solver.add("state", ["t"], "\n".join(_show(f) for f in (*self.substrate.shown, *taught)))

    def cancel(self) -> None:
        """Stop the running solve (from another thread)."""
        self.solver.cancel()

    def plan(self) -> Plan | NoPlanWithin:
        """The shortest plan up to max_steps, or why there is none within the limits."""
        start = time.perf_counter()
        if self.limits is None:  # the time limit runs from here
            self.solver.limits = Limits.within(self.time_limit)
        limits = self.solver.limits
        self._ground_start()
        grounded = self._grounded
        for t in range(self.max_steps + 1):
            if t > grounded:
                grounded = self._ground_steps(grounded)
            if t > 0:  # horizon t: the steps up to t are on, the later ones (grounded) off
                self.solver.control.assign_external(
                    clingo.Function(ACTIVE, [clingo.Number(t)]), True)
            if self._goal_needed and self._absent(clingo.Function("goal", [clingo.Number(t)])):
                # no goal(t) in the program: `:- query(t), not goal(t).` fails, unsolved
                if self.solver.cancelled or limits.expired():
                    break
                continue
            query = clingo.Function("query", [clingo.Number(t)])
            self.solver.control.assign_external(query, True)
            symbols = self._solve()
            if symbols is not None:
                return _result(symbols, t, time.perf_counter() - start, self._kept())
            if self.solver.cancelled or limits.expired():
                break
            self.solver.control.release_external(query)
        elapsed = time.perf_counter() - start
        horizon = t
        why = ("cancelled" if self.solver.cancelled else
               f"no plan within {horizon} steps" if not limits.expired() else
               f"no plan found within the time limit of {self.time_limit:g} s "
               f"({horizon} steps tried)")
        return NoPlanWithin(why, horizon, self.time_limit, elapsed, self.solver.cancelled)

    def in_order(self, marks: Sequence[str], horizon: int) -> Plan | None:
        """After `plan` found its shortest of `horizon` steps: one as short doing `marks`.

        The marks (a taught procedure's steps, planner/hierarchical.py) in their order,
        anything between them; among such plans, the marks as early as they can be. One
        solve of the program grounded already (a part of its own over the grounded
        steps, switched on by an external); None when no plan of that length does them.
        """
        self._orders = getattr(self, "_orders", 0) + 1
        part, on = f"kejia_order_{self._orders}", f"kejia_in_order_{self._orders}"
        k = len(marks)
        rules = [f"#external {on}.", f"kejia_step(1..{horizon}).",
                 f"kejia_done({self._orders},0,0).",
                 *(f"kejia_mark({self._orders},{i},{a})." for i, a in enumerate(marks, 1)),
                 f"kejia_done(O,K,T) :- kejia_done(O,K,T-1), kejia_step(T), O = {self._orders}.",
                 f"kejia_done(O,K,T) :- kejia_done(O,K-1,T-1), kejia_mark(O,K,A), occurs(A,T), "
                 f"kejia_step(T), O = {self._orders}.",
                 f":- {on}, not kejia_done({self._orders},{k},{horizon}).",
                 f"#minimize {{ 1@-3,K,T : kejia_mark({self._orders},K,_), "
                 f"not kejia_done({self._orders},K,T), kejia_step(T), {on} }}."]
        self.solver.add(part, [], "\n".join(rules))
        self.solver.ground([(part, [])])
        self.solver.control.assign_external(clingo.Function(on), True)
        symbols = self._solve()
        self.solver.control.assign_external(clingo.Function(on), False)
        return None if symbols is None else _result(symbols, horizon, 0.0, self._kept())

    def _ground_start(self) -> None:
        """Ground time 0 and the first steps, once.

        In a world of many things ``base`` goes first, in a call of its own: only then
        are relevant/1 and fixed/1 facts (they read the world's state at 0, holds/2,
        which the steps define too), so the first steps carry nothing for a fixed thing;
        in one call with them, every thing of the world is carried through them. A
        small world keeps one call: the split saves it little, and the parts of each
        call decide which of several equally short plans clingo returns.
        """
        if self._grounded >= 0:
            return
        first: list[Part] = [("state", [clingo.Number(0)]), ("check", [clingo.Number(0)])]
        if self._things > SPLIT_ABOVE:
            self.solver.ground([("base", [])])
        else:
            first.insert(0, ("base", []))
        self._grounded = self._ground_steps(0, first)
        self._unmoved = self._unmoved_things()

    def _kept(self) -> tuple[frozenset[str], tuple[str, ...]]:
        """The unmoved things and the fluents they keep from time 0."""
        return self._unmoved, self._unmoved_by.fluents if self._unmoved_by else ()

    def _unmoved_things(self) -> frozenset[str]:
        """The things the substrate keeps where they are (its `unmoved`), after base."""
        return unmoved_things(self.solver, self._unmoved_by)

    def _absent(self, atom: clingo.Symbol) -> bool:
        """Whether grounding left `atom` out: it is false in every answer set."""
        return self.solver.control.symbolic_atoms[atom] is None

    def fact(self, atom: clingo.Symbol) -> bool | None:
        """Whether `atom` is a fact after grounding time 0: None when only a solve can tell."""
        self._ground_start()
        found = self.solver.control.symbolic_atoms[atom]
        return None if found is None else (True if found.is_fact else None)

    def _ground_steps(self, grounded: int, first: Sequence[Part] = ()) -> int:
        """Ground the next steps after `grounded` (and `first` before them) in one call.

        Returns the last step now grounded.
        """
        last = min(self.max_steps, grounded + STEPS_PER_GROUND)
        self.solver.ground([*first, *((name, [clingo.Number(t)])
                                      for t in range(grounded + 1, last + 1)
                                      for name in ("step", "state", "check"))])
        return last

    def _solve(self) -> list[clingo.Symbol] | None:
        """Solve the current horizon; the best model found in time, or None."""
        best: list[list[clingo.Symbol]] = []

        def keep(model: clingo.Model) -> None:
            best[:] = [list(model.symbols(shown=True))]

        self.solver.solve(keep)
        return best[0] if best else None


def unmoved_things(solver: Solver, unmoved: Unmoved | None) -> frozenset[str]:
    """The things of the substrate's `unmoved` predicate in a grounded program."""
    if unmoved is None:
        return frozenset()
    # Each a fact "fixed(thing5)": its text, not its arguments (one call into clingo)
    cut = len(unmoved.things) + 1
    return frozenset(str(atom.symbol)[cut:-1] for atom in
                     solver.control.symbolic_atoms.by_signature(unmoved.things, 1)
                     if atom.is_fact)


def with_unmoved(plan: Plan, solver: Solver, substrate: Substrate) -> Plan:
    """The plan with the unmoved things where they were at 0 in every state (as `plan`)."""
    unmoved = substrate.unmoved
    things = unmoved_things(solver, unmoved)
    if unmoved is None or not things:
        return plan
    stay = [f for f in plan.initial_state if _kept_fluent(f, things, unmoved.fluents)]
    steps = tuple(replace(s, state=tuple(sorted({*s.state, *stay}))) for s in plan.steps)
    return replace(plan, steps=steps)


def _show(fluent: Fluent) -> str:
    """``#show holds(at(X1,X2),t) : holds(at(X1,X2),t).`` for a fluent of a plan's states."""
    args = ",".join(f"X{i}" for i in range(1, fluent.arity + 1))
    atom = f"holds({fluent.name}({args}),t)" if args else f"holds({fluent.name},t)"
    return f"#show {atom} : {atom}."


def _result(symbols: list[clingo.Symbol], length: int, elapsed: float,
            kept: tuple[frozenset[str], tuple[str, ...]] = (frozenset(), ())) -> Plan:
    # The model shows only the actions (occurs/2) and the fluents of a plan's states
    # (holds/2). A world of hundreds of things makes this the hot path, so each symbol is
    # read from its text ("holds(on(can1,table1),3)"): one call into clingo, not five.
    actions: dict[int, str] = {}
    states: dict[int, list[str]] = {t: [] for t in range(length + 1)}
    for symbol in symbols:
        head, _, when = str(symbol)[:-1].rpartition(",")
        name, _, what = head.partition("(")
        if name == Occurs.meta.name:
            actions[int(when)] = what
        elif name == Holds.meta.name and int(when) in states:
            states[int(when)].append(f"holds({what})")
    # The unmoved things (none of the steps grounded them) are where they were at 0.
    things, fluents = kept
    if things:
        stay = [f for f in states[0] if _kept_fluent(f, things, fluents)]
        for t in range(1, length + 1):
            states[t] += stay
    steps = [Step(t, actions[t], tuple(sorted(states[t]))) for t in sorted(actions)]
    return Plan(tuple(steps), tuple(sorted(states[0])), elapsed)


def _kept_fluent(text: str, things: frozenset[str], fluents: tuple[str, ...]) -> bool:
    """Whether ``holds(on(thing5,table1))`` is a kept fluent of an unmoved thing."""
    name, _, rest = text[6:].partition("(")  # after "holds("
    return name in fluents and rest.split(",", 1)[0].rstrip(")") in things


_NAME = re.compile(r"[a-z][A-Za-z0-9_]*")
# What _first_thing finds, in one match: ``size(thing5,small).``, ``holds(on(thing5,t1),0).``
_FIRST = re.compile(r"holds\([a-z]\w*\(([^,()]*)|[a-z]\w*\(([^,()]*)")


def _first_thing(line: str) -> str:
    """The thing a fact is about: ``size(thing5,small).`` and ``holds(on(thing5,t1),0).``."""
    inner = line[line.find("(") + 1:]
    if line.startswith("holds("):
        inner = inner[inner.find("(") + 1:]
    return re.split(r"[,)]", inner, maxsplit=1)[0]


def lean_world(world: World, solver: Solver, substrate: Substrate
               ) -> tuple[World, tuple[str, ...]]:
    """The world without the unmoved things no other fact names, and their fluents at 0.

    A grounded planner (`solver`) knows which things no plan moves (the substrate's
    `unmoved`): a later Control of the same request (the macro level, the check, the lower
    bound) need not parse and ground their facts again (a world of 1,000 unrelated things
    has some 3,000), when nothing else is said of them: a thing some kept fact names (the
    furniture a relevant thing lies on) stays. The fluents returned (``holds(on(thing5,
    table1))``) are where those things stay in every state (with_fluents).
    """
    unmoved = substrate.unmoved
    things = unmoved_things(solver, unmoved)
    if unmoved is None or not things:
        return world, ()
    lines = world.asp().splitlines()
    about = [_first_thing(line) for line in lines]
    named = set().union(*(_NAME.findall(line) for line, thing in zip(lines, about, strict=True)
                          if thing not in things))
    left = things - named
    kept = tuple(line for line, thing in zip(lines, about, strict=True) if thing not in left)
    stay = tuple(f"holds({line[6:line.rfind(',')]})" for line, thing
                 in zip(lines, about, strict=True) if thing in left and line.startswith("holds("))
    return replace(world, facts=FactBase(), unary=set(), extra=kept, _asp="", _blocks=()), stay


def with_fluents(plan: Plan, fluents: Sequence[str]) -> Plan:
    """The plan with `fluents` (things no step moves) in its first and every later state."""
    if not fluents:
        return plan
    steps = tuple(replace(s, state=tuple(sorted({*s.state, *fluents}))) for s in plan.steps)
    return replace(plan, steps=steps,
                   initial_state=tuple(sorted({*plan.initial_state, *fluents})))


def needed_world(world: World, programs: Sequence[str], substrate: Substrate
                 ) -> tuple[World, tuple[str, ...]]:
    """The world without the objects no plan of these programs can act on or read.

    Before any Control (unlike `lean_world`, which asks a grounded one): an object is
    left out when the programs name neither it nor a sort of it; when nothing the
    substrate reads tells it apart from every other object (the substrate's own sorts
    of it, a container, a tray, a button, are ones it reads); when each fact of it is
    where it is, of the substrate's `unmoved` fluents, on or in a piece of furniture
    or at a room (not on another object nor a board's end, not in a hand); and when no
    fact kept names it. The substrate then finds each such object fixed and grounds
    nothing of it but its place, so no plan changes; the fluents returned are where the
    objects left out stay in every state (with_fluents). When the programs can read
    what the substrate says of fixed things (a look sees them) or offer `everything`,
    or the substrate declares no unmoved things, the world is as it was.
    """
    unmoved = substrate.unmoved
    if unmoved is None or not any(kind == "object" for kind in world.things.values()):
        return world, ()
    named = set().union(*(_NAME.findall(text) for text in programs))
    if named & _reading_fixed(substrate):
        return world, ()
    objects = _objects_of(world, unmoved.fluents)
    read = substrate.names() - objects.common
    left = {name for name, (sorts, idle, predicates, _) in objects.of.items()
            if idle and not sorts & named and not sorts & read and not predicates & named}
    kept_names = objects.names.union(*(objects.of[name][3] for name in objects.of
                                       if name not in left))
    while left & kept_names:  # a thing that a kept fact names stays (what lies on it)
        stays = left & kept_names
        left -= stays
        kept_names = kept_names.union(*(objects.of[name][3] for name in stays))
    if not left:
        return world, ()
    stay = tuple(f"holds({line[6:line.rfind(',')]})" for name in sorted(left)
                 for line in objects.places[name])
    # without them in `things` too: the planner grounds as for a world of the others
    return world.leaving_out(objects.about, left), stay


@dataclass(frozen=True)
class _Objects:
    """What needed_world reads of a world's objects, whatever the programs.

    `of`: each object's sorts, whether each of its other facts is idle (where it is on
    furniture or at a room, or a fact every object has), the predicates of those facts
    other than holds, and the names of all its facts.
    """

    lines: list[str]
    about: list[str]  # the thing each line is about
    of: dict[str, tuple[set[str], bool, set[str], set[str]]]
    places: dict[str, list[str]]  # each object's holds lines
    common: set[str]  # the sorts every object has
    names: set[str]  # the names of every line of no object


_objects_kept: dict[int, tuple[str, tuple[str, ...], _Objects]] = {}


def _objects_of(world: World, fluents: tuple[str, ...]) -> _Objects:
    """_Objects of a world, kept for its text: a request asks it of one world twice."""
    text = world.asp()
    kept = _objects_kept.get(id(text))
    if kept is not None and kept[0] is text and kept[1] == fluents:
        return kept[2]
    objects = [name for name, kind in world.things.items() if kind == "object"]
    sorts: dict[str, set[str]] = {name: set() for name in objects}
    for predicate, thing in world.unary:
        if thing in sorts:
            sorts[thing].add(predicate)
    lines = text.splitlines()
    about = [(m.group(1) or m.group(2)) if (m := _FIRST.match(line)) else "" for line in lines]
    mine: dict[str, list[str]] = {name: [] for name in objects}
    others: list[str] = []
    for line, thing in zip(lines, about, strict=True):
        (mine[thing] if thing in mine else others).append(line)
    facts = {name: [line for line in own if "," in line] for name, own in mine.items()}
    every = set.intersection(*({line[:line.find("(")] for line in own}
                               for own in facts.values()))
    places = {name for name, kind in world.things.items() if kind in ("furniture", "room")}
    of = {name: (sorts[name], all(_idle(line, every, places, fluents) for line in facts[name]),
                 {line[:line.find("(")] for line in facts[name]} - {"holds"},
                 set().union(*map(_NAME.findall, mine[name])))
          for name in objects}
    found = _Objects(lines, about, of,
                     {name: [line for line in facts[name] if line.startswith("holds(")]
                      for name in objects},
                     set.intersection(*sorts.values()), set().union(*map(_NAME.findall, others)))
    _objects_kept.clear()  # the last world's only: a request asks of one world at a time
    _objects_kept[id(text)] = (text, fluents, found)
    return found


def _idle(line: str, every: set[str], places: set[str], fluents: tuple[str, ...]) -> bool:
    """Whether an object's fact is one of an object nobody needs (needed_world).

    Where it is, of an unmoved fluent, on or in furniture or at a room; or a fact every
    object has (its size), unless the programs name its predicate (needed_world).
    """
    predicate = line[:line.find("(")]
    if predicate == "holds":
        fluent, _, rest = line[6:].partition("(")
        place = rest.split(",", 1)[1].split(")", 1)[0] if "," in rest else ""
        return fluent in fluents and place in places and line.endswith("),0).")
    return predicate in every


_reading: dict[int, tuple[Substrate, frozenset[str]]] = {}


def _reading_fixed(substrate: Substrate) -> frozenset[str]:
    """The names of what a program must not name for `needed_world` to leave things out.

    The substrate's rules that derive a fluent of an unmoved thing (a look sees the
    fixed things where it looks) name actions; what those actions derive, and every
    name of a rule or constraint that reads those fluents, is a program that can see
    an object left out. The `otherwise` offers of its goals (everything) too.
    """
    kept = _reading.get(id(substrate))
    if kept is not None and kept[0] is substrate:
        return kept[1]
    unmoved = substrate.unmoved
    texts = [str(s) for s in substrate.statements()]
    positive = re.compile(rf"(?<!not )\b{unmoved.things}\(" if unmoved else r"(?!)")
    actions = {a for text in texts if text.startswith("holds(") and positive.search(text)
               for a in re.findall(r"occurs\((\w+)\(", text)}
    fluents = {f for text in texts if text.startswith("holds(")
               and any(f"occurs({a}(" in text for a in actions)
               for f in re.findall(r"^holds\((\w+)", text)}
    reading = {name for text in texts for name in _NAME.findall(text)
               if any(f"holds({f}(" in text.partition(":-")[2] for f in fluents)}
    found = frozenset((actions | fluents | reading) - {"holds", "occurs", "not", "t"}
                      | {n.otherwise for n in substrate.goals if n.otherwise})
    _reading[id(substrate)] = (substrate, found)
    return found
