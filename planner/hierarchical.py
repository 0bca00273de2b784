"""Hierarchical planning with macro-actions (the paper's section 4).

Plan at the macro level, where a step is a macro of rules/macros (fetch a thing to a
place, carry two in one trip) or a primitive action, so the horizon counts macro steps,
not primitive ones; then refine each macro step into primitive actions.

- The macro level (planner/hier_compile.py) is one solve at a fixed horizon: one step
  per goal thing not yet where it is wanted (per closed door too, without routes), and
  one spare; steps left over are no-ops at the end. Its cost, minimised, is the number
  of primitive steps the plan substitutes to (a goto to where the robot already is is
  dropped; a goto opens the closed doors on its route, precomputed over the door graph
  by planner/hier_routes.py). It plans with the macros alone first, with the listed
  primitives too only if that finds nothing. No horizon is proven impossible.
- Order: from each plan the macro level found, local search (planner/hier_order.py)
  re-orders the steps to the shortest substitution it finds.
- Refinement: a macro step becomes its method's subtasks (substitution). The whole
  primitive plan is then checked against the flat model with everything taught, in one
  solve (planner/hier_check.py): the re-ordered plan, else the macro level's own. Where
  that fails, the plan is refined again step by step: a substitution valid in the
  actual state is kept, any other macro step becomes an induced sub-problem (the state
  before it, the macro's effects as goal, primitive actions only, everything taught)
  for the flat IncrementalPlanner. If that fails too, the caller plans flat.
"""

from __future__ import annotations

import re
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import clingo

from kejia.grammar.errors import KejiaError
from kejia.kb.world import World
from kejia.planner.compose import Parts
from kejia.planner.hier_check import check, flat_model
from kejia.planner.hier_compile import (
    AGENT_PREFIX,
    MOVE,
    NOOP,
    Compiled,
    bound_helpers,
    compile_macros,
    wanted_rules,
)
from kejia.planner.hier_order import Home, Item, improve
from kejia.planner.hier_routes import Route, route_facts, routes_between
from kejia.planner.incremental import IncrementalPlanner, unmoved_things
from kejia.planner.macros import TAUGHT, Macros, Method, default_macros
from kejia.planner.outcomes import NoPlanWithin, Plan, ProcedureUse
from kejia.planner.solving import Limits, OutOfTime, Solver
from kejia.planner.substrate import Substrate
from kejia.transform.engine import Translation
from kejia.transform.terms import Lit

__all__ = ["PLANNERS", "HierarchicalPlanner", "goal_things", "plan_with"]

# Conflicts the macro level's optimisation may take (deterministic, not a time); more
# only while no plan is found at all. Few: the order is improved afterwards (hier_order),
# and the plans found on the way are starts for that too. (With the robot's spot read as
# `_` in a macro's offer, 300 left the 16-room two-hand home at 68 steps, 400 at 65.)
BUDGETS = (400, 3200, 25600)
SPARE = 1  # macro steps beyond the estimate (a door nobody counted, a thing in the way)
GAP = 12  # primitive steps a sub-problem may add after the plan so far
# Landmarks one flat solve refines together (planner/hierarchical.py, through): the flat
# planner finds plans of a dozen steps in a fraction of a second, and each solve of its
# own grounds the world and the plan so far again.
SEGMENT_MARKS = 8
# Among the shortest refinements, the marks as early as they can be (the lowest
# priority): a step the next mark needs comes just before it ("open the door, put the food
# in": the food picked up between them, not before the door is opened).
EARLY = "#minimize {{ 1@-3,K,t : kejia_mark(K,_), not kejia_done(K,t), t > {n} }}."


@dataclass(frozen=True)
class MacroStep:
    """One step of the macro-level plan: a macro (with its method) or a primitive."""

    action: str
    method: Method | None = None
    values: dict[str, str] | None = None  # the method's variables, bound
    at: str = ""  # where the robot stands before it


def goal_things(world: World, parts: Parts, translations: list[Translation],
                substrate: Substrate) -> int:
    """How many things the goal wants elsewhere than they are now (for `auto`)."""
    solver = flat_model(world, parts, substrate, Limits.none(),
                        wanted_rules(translations, substrate, parts.fluents), reads=[])
    solver.ground([("base", []), ("state", [clingo.Number(0)])])
    return _unmet(solver.control)


def _unmet(control: clingo.Control) -> int:
    atoms = control.symbolic_atoms
    things = set()
    for atom in atoms.by_signature("kejia_goal_wanted", 1):
        fluent = atom.symbol.arguments[0]
        now = atoms[clingo.Function("holds", [fluent, clingo.Number(0)])]
        if (now is None or not now.is_fact) and fluent.arguments:
            things.add(fluent.arguments[0])
    return len(things)


def _closed_doors(control: clingo.Control) -> int:
    atoms = control.symbolic_atoms
    return sum(1 for atom in atoms.by_signature("door", 1)
               if atoms[clingo.Function("holds", [clingo.Function(
                   "open", [atom.symbol.arguments[0]]), clingo.Number(0)])] is None)


class HierarchicalPlanner:
    """Plans a task with macros, refines it, and checks it against the flat model."""

    def __init__(self, world: World, parts: Parts, translations: list[Translation],
                 macros: Macros, substrate: Substrate, limits: Limits,
                 max_steps: int = 120, alone: bool = True, plan_steps: int | None = None,
                 exactly: int | None = None,
                 refine: Callable[[list[str]], Plan | None] | None = None) -> None:
        self.world, self.parts, self.translations = world, parts, translations
        self.macros, self.substrate, self.limits = macros, substrate, limits
        self.max_steps = max_steps
        # the longest plan the request asked for (--max-steps): a refinement through a
        # taught procedure searches no further (a segment may add GAP steps to a longer
        # plan so far)
        self.plan_steps = plan_steps if plan_steps is not None else max_steps
        # a plan through a taught procedure of this many steps, or none (the length of
        # the flat planner's shortest: the procedure's plan is kept only as short)
        self.exactly = exactly
        # the whole refinement through a taught procedure in one call: its marks (the
        # flat planner's own program, at the length of its plan: IncrementalPlanner.in_order)
        self.refiner = refine
        # The macro level plans with the macros alone first (a much smaller program: no
        # primitive's preconditions and effects at every step), and with the listed
        # primitives beside them only when that finds no plan (without `alone`: with the
        # primitives at once, when the caller tried the macros alone already).
        # Of the methods of a task with the same `where` and `pre` (one trip, its subtasks
        # in other orders), the macro level plans with the first; which order is
        # shortest is for the local search afterwards (hier_order), which tries them all.
        self.siblings: dict[Method, tuple[Method, ...]] = {}
        for task in macros.tasks:
            for method in task.methods:
                group = tuple(m for m in task.methods
                              if (m.where, m.pre) == (method.where, method.pre))
                self.siblings[method] = group
        planned = replace(macros, tasks=tuple(
            replace(task, methods=tuple(m for m in task.methods
                                        if self.siblings[m][0] is m))
            for task in macros.tasks))
        self.levels = [compile_macros(replace(planned, primitives=()), substrate, max_steps)
                       ] if alone or macros.primitives == () else []
        if macros.primitives != ():
            self.levels.append(compile_macros(planned, substrate, max_steps))
        self.methods = [m for task in planned.tasks for m in task.methods]
        self.tasks = {task.name: task for task in macros.tasks}
        # a taught procedure's steps leave out what they need (a goto, a pick-up): its
        # plans are refined through it, the gaps filled by the flat planner (through)
        self.taught = any(task.origin == TAUGHT for task in macros.tasks)

    def plan(self) -> Plan | NoPlanWithin | None:
        """A checked plan; None when the macro level finds none (then plan flat)."""
        start = time.perf_counter()
        try:
            steps = self.macro_plan()
            if steps is None:
                return None
            if any(self._taught(step) for step in steps):
                plan = self.through(steps)
                return None if plan is None else replace(
                    plan, time_s=time.perf_counter() - start, method="hierarchical")
            actions = self.substitute(steps)
            plan = None
            shorter = self.reorder(steps)
            if shorter is not None and len(shorter) < len(actions):  # else as planned
                plan = check(self.world, self.parts, self.substrate, shorter, self.limits)
            if plan is None:
                plan = check(self.world, self.parts, self.substrate, actions, self.limits)
            if plan is None:  # taught knowledge forbids a substitution: refine step by step
                plan = self.refine(steps)
        except OutOfTime:
            return None
        if plan is None:
            return None
        return replace(plan, time_s=time.perf_counter() - start, method="hierarchical")

    def macro_plan(self) -> list[MacroStep] | None:
        """The macro-level plan of least primitive cost at a fixed horizon, or None."""
        for number, compiled in enumerate(self.levels, 1):
            # A level before the last is tried within the first budget only: the macros
            # alone may have no plan at all (learned PDDL macros that never go back
            # empty-handed), and proving that costs more than the next level's plan
            # (PDDL gripper, 12 balls: 8 s of 3,600 conflicts, against 0.4 s).
            steps = self._macro_plan(compiled, number == len(self.levels))
            if steps is not None:
                return steps
        return None

    def _macro_plan(self, compiled: Compiled, last: bool = True) -> list[MacroStep] | None:
        substrate = self.substrate
        solver = flat_model(self.world, self.parts, substrate, self.limits,
                            [*wanted_rules(self.translations, substrate, self.parts.fluents),
                             compiled.base],
                            preferences=False, given=True, reads=[compiled.step])
        if compiled.relaxed:
            solver.add_statements(substrate.relaxed_statements())
        solver.add("step", ["t"], compiled.step)
        solver.add("base", [], "#show occurs/2. #show kejia_use/4.")
        solver.add("state", ["t"], "#show holds(at(agent,X),t) : holds(at(agent,X),t).")
        solver.ground([("base", []), ("state", [clingo.Number(0)])])
        things = _unmet(solver.control)
        if not things:
            return None
        routes = self.macros.routes
        found = routes_between(solver.control, routes) if routes is not None else {}
        if routes is not None:  # doors are opened on the way: no macro step of their own
            solver.add("kejia_routes", [], route_facts(found))
            solver.ground([("kejia_routes", [])])
        self._home = self._home_of(solver, found)
        doors = _closed_doors(solver.control) if routes is None else 0
        hands = max([a.symbol.arguments[0].number
                     for a in solver.control.symbolic_atoms.by_signature("hands", 1)] or [1])
        # Fewest steps first: a trip per `hands` things when they can be carried together;
        # a trip per thing if not (each horizon is solved once, never proven too short
        # one step at a time).
        grounded = 0
        own = {min(self.max_steps, -(-things // hands) + doors + SPARE),
               min(self.max_steps, things + doors + SPARE)}
        # a taught procedure's goal may want primitives beside it: at their level, one
        # horizon long enough (no-ops end a shorter plan)
        horizons = [min(self.max_steps, self._primitive_horizon(things, doors))] \
            if self.taught and compiled.primitives else sorted(own)
        for horizon in horizons:
            # The last horizon may take more conflicts for a first plan (each budget
            # eight times the one before), the shorter one only the first budget.
            budgets = BUDGETS if horizon == horizons[-1] and last else BUDGETS[:1]
            steps = self._solve_at(solver, horizon, budgets, grounded)
            grounded = horizon
            if steps is not None:
                return steps
        return None

    def _primitive_horizon(self, things: int, doors: int) -> int:
        """Macro steps for a goal a taught procedure achieves only part of.

        "Heat the milk and bring it to me.": heat(milk1) is one macro step, and the milk
        is brought with primitives (no written macro hands a thing over): per thing the
        procedure's step and as many primitive steps as the longest written method has
        subtasks (a fetch: goto, pick up, goto, put), then the doors and the spare.
        """
        longest = max([len(m.subtasks) for task in self.tasks.values()
                       if task.origin != TAUGHT for m in task.methods] or [1])
        return things * (1 + longest) + doors + SPARE

    def _taught(self, step: MacroStep) -> bool:
        task = self.tasks.get(_head(step.action)) if step.method is not None else None
        return task is not None and task.origin == TAUGHT

    def through(self, steps: Sequence[MacroStep]) -> Plan | None:
        """The macro plan refined in order, a taught procedure by its steps.

        The macro plan is cut into segments: each macro step one (a taught procedure's
        steps bound to the world's things, a written macro's subtasks), the primitive
        steps between them one. A segment's actions, but its gotos (a means of getting
        there, never an end), are landmarks: the flat planner, with everything taught,
        extends the plan so far by the shortest way that does them in their order, with
        what they need between them (the goto and the pick-up a manual's procedure leaves
        out, the pause pressed before the door may open). The last segment reaches the
        task's goal too.
        """
        # each segment: its marks, and where a taught procedure's marks are among them
        segments: list[tuple[list[str], list[tuple[MacroStep, int, int]]]] = []
        for step in steps:
            items = [step.action] if step.method is None or step.values is None else \
                [_bind(s, step.values) for s in step.method.subtasks]
            marks = [a for a in items if _head(a) != MOVE]
            if not segments or len(segments[-1][0]) + len(marks) > SEGMENT_MARKS \
                    and self.refiner is None:
                segments.append(([], []))
            if self._taught(step):
                segments[-1][1].append((step, len(segments[-1][0]), len(marks)))
            segments[-1][0].extend(marks)
        actions: list[str] = []
        uses: list[ProcedureUse] = []
        plan: Plan | None = None
        for number, (marks, taught) in enumerate(segments, 1):
            before = len(actions)
            plan = self.refiner(marks) if self.refiner is not None else \
                self._segment(actions, marks, number == len(segments))
            if plan is None:
                return None
            actions = [s.action for s in plan.steps]
            placed = _placed(marks, actions, before)
            for step, first, count in taught:
                task = self.tasks[_head(step.action)]
                uses.append(ProcedureUse(step.action, task.description,
                                         placed[first:first + count]))
        # the last segment's plan reaches the goal, with everything taught
        return None if plan is None else replace(plan, procedures=tuple(uses))

    def _segment(self, prefix: list[str], marks: list[str], last: bool) -> Plan | None:
        """The prefix, then the shortest way that does `marks` in order (and the goal, last).

        ``kejia_done(K,t)``: the first K marks were done, in order, after the prefix.
        """
        n, k = len(prefix), len(marks)
        facts = [f"occurs({a},{t})." for t, a in enumerate(prefix, 1)]
        facts += [f"kejia_mark({i},{a})." for i, a in enumerate(marks, 1)]
        facts.append(f"kejia_done(0,{n}).")
        step = [f"kejia_done(K,t) :- kejia_done(K,t-1), t > {n}.",
                f"kejia_done(K,t) :- kejia_done(K-1,t-1), kejia_mark(K,A), occurs(A,t), t > {n}.",
                *EARLY.format(n=n).splitlines()]
        goal = [*self.parts.check, f":- query(t), not kejia_done({k},t)."] if last else \
            [f"goal(t) :- kejia_done({k},t).", ":- query(t), not goal(t)."]
        if self.exactly is not None:  # as long as the flat planner's shortest, no longer
            goal.append(f":- query(t), t < {self.exactly}.")
        parts = replace(self.parts, base=[*self.parts.base, *facts],
                        step=[*self.parts.step, *step], check=goal)
        longest = min(self.max_steps, n + GAP * max(1, k), max(self.plan_steps, n + GAP),
                      self.exactly if self.exactly is not None else self.max_steps)
        planner = IncrementalPlanner(self.world, parts, longest,
                                     substrate=self.substrate, limits=self.limits)
        found = planner.plan()
        return found if isinstance(found, Plan) else None

    def _home_of(self, solver: Solver, found: dict[tuple[str, str], Route]) -> Home | None:
        """What re-ordering the macro steps needs (hier_order), from time 0."""
        control = solver.control
        atoms = control.symbolic_atoms
        inertial = frozenset(f.name for f in self.substrate.fluents if f.inertial)
        # The unmoved things' fluents are left out: no step changes them, and no macro's
        # condition on a relevant thing reads them (a thing on a relevant one is relevant).
        # Each atom is read from its text (one call into clingo, not one per argument):
        # a world of 1,000 unrelated things has thousands of them at time 0.
        unmoved = self.substrate.unmoved
        kept = unmoved_things(solver, unmoved)
        kept_fluents = frozenset(unmoved.fluents) if unmoved is not None else frozenset()
        state, start = set(), None
        for atom in atoms.by_signature("holds", 2):
            fluent, _, when = str(atom.symbol)[len("holds("):-1].rpartition(",")
            if when != "0":  # time 0 is given: every atom of it holds
                continue
            name, _, rest = fluent.partition("(")
            if fluent.startswith(AGENT_PREFIX):
                start = fluent[len(AGENT_PREFIX):-1]
            elif name in inertial and not (name in kept_fluents
                                           and rest.partition(",")[0] in kept):
                state.add(fluent)
        if start is None:
            return None
        room_of = {str(a.symbol.arguments[0]): str(a.symbol.arguments[1])
                   for a in atoms.by_signature("room_of", 2)}
        opener = self.macros.routes.open if self.macros.routes is not None else ""
        return Home(start, room_of, found, frozenset(state), inertial, opener)

    def reorder(self, steps: Sequence[MacroStep]) -> list[str] | None:
        """The shortest substitution local search finds from the macro level's plans.

        Each plan the macro level found on its way to `steps` (the best) is a start:
        another choice of which things go together may re-order to a shorter plan.
        """
        home = getattr(self, "_home", None)
        if home is None:
            return None
        found: list[str] | None = None
        for start in [*getattr(self, "candidates", [])[:-1], steps]:
            shorter = improve([Item(s.action, s.method, s.values or {},
                                    self.siblings.get(s.method, ()) if s.method else ())
                               for s in start], home)
            if shorter is not None and (found is None or len(shorter) < len(found)):
                found = shorter
        return found

    def _solve_at(self, solver: Solver, horizon: int, budgets: Sequence[int], grounded: int
                  ) -> list[MacroStep] | None:
        """The best macro plan of `horizon` steps (no-ops at the end), within a budget."""
        solver.ground([*((name, [clingo.Number(t)]) for t in range(grounded + 1, horizon + 1)
                         for name in ("state", "step")), ("check", [clingo.Number(horizon)])])
        query = clingo.Function("query", [clingo.Number(horizon)])
        solver.control.assign_external(query, True)
        # The optimisation stops after a fixed number of conflicts (deterministic, not a
        # time): the first models are already close, proving the optimum is the slow part.
        solver.set_option("solver", "heuristic", "Domain")  # the #heuristic above
        # clasp's equivalence preprocessing of the whole program costs more than the few
        # hundred conflicts the search takes (the order is improved afterwards)
        solver.set_option("asp", "eq", "0")
        best: list[list[clingo.Symbol]] = []

        def keep(model: clingo.Model) -> None:  # each better than the one before
            best.append(list(model.symbols(shown=True)))

        for budget in budgets:
            solver.set_option("solve", "solve_limit", str(budget))
            result = solver.solve(keep)
            if best or result is None or result.unsatisfiable:
                break
        solver.control.release_external(query)
        # every model found is a start for re-ordering (reorder); the last is the best
        # (a plan through a taught procedure is not re-ordered: its best only)
        self.candidates = [self._steps(symbols, horizon)
                           for symbols in (best[-1:] if self.taught else best)]
        return self.candidates[-1] if best else None

    def _steps(self, symbols: list[clingo.Symbol], horizon: int) -> list[MacroStep]:
        occurs: dict[int, clingo.Symbol] = {}
        uses: dict[int, clingo.Symbol] = {}
        at: dict[int, str] = {}
        for symbol in symbols:
            if symbol.name == "occurs":
                occurs[symbol.arguments[1].number] = symbol.arguments[0]
            elif symbol.name == "kejia_use":
                uses[symbol.arguments[3].number] = symbol
            elif symbol.name == "holds":
                at[symbol.arguments[1].number] = str(symbol.arguments[0].arguments[1])
        steps = []
        for t in range(1, horizon + 1):
            action = occurs[t]
            if str(action) == NOOP:
                continue
            use = uses.get(t)
            if use is None:
                steps.append(MacroStep(str(action), at=at.get(t - 1, "")))
                continue
            method = self.methods[use.arguments[0].number - 1]
            task = self.tasks[action.name]
            values = dict(zip(task.parameters, map(str, action.arguments), strict=True))
            values.update(zip(bound_helpers(method), map(str, use.arguments[2].arguments),
                              strict=True))
            steps.append(MacroStep(str(action), method, values, at.get(t - 1, "")))
        return steps

    def substitute(self, steps: Sequence[MacroStep]) -> list[str]:
        """The primitive actions of the macro steps, gotos to where the robot is dropped."""
        actions: list[str] = []
        for step in steps:
            actions += self._subtasks(step, step.at, actions)
        return actions

    def _subtasks(self, step: MacroStep, here: str, before: Sequence[str] = ()) -> list[str]:
        """The step's subtasks from `here`, after the actions `before` (doors they opened).

        With routes, a goto first opens the closed doors on its route (hier_routes): a
        goto into the room each is opened from, unless the robot is there, and the opening.
        """
        if step.method is None or step.values is None:
            return [step.action]
        home, routes = getattr(self, "_home", None), self.macros.routes
        opener = routes.open if routes is not None else ""
        opened = {a[len(opener) + 1:-1] for a in before if _head(a) == opener}
        found: list[str] = []
        for subtask in step.method.subtasks:
            action = _bind(subtask, step.values)
            target = re.fullmatch(rf"{MOVE}\((.*)\)", action)
            if target is not None:
                spot = target.group(1)
                route = home.routes.get((home.room_of.get(here, here),
                                         home.room_of.get(spot, spot)), ()) \
                    if home is not None and routes is not None else ()
                for door, room in route:
                    if door in opened:
                        continue
                    if home is not None and home.room_of.get(here, here) != room:
                        found.append(f"{MOVE}({room})")
                        here = room
                    found.append(f"{opener}({door})")
                    opened.add(door)
                if spot == here:
                    continue
                here = spot
            found.append(action)
        return found

    def refine(self, steps: Sequence[MacroStep]) -> Plan | None:
        """Step by step: a valid substitution, else an induced sub-problem per macro."""
        actions: list[str] = []
        start = steps[0].at if steps else ""
        for step in steps:
            here = self._position(actions, start)
            substituted = self._subtasks(step, here, actions)
            if step.method is not None and self._valid(actions + substituted, step) \
                    and not self._calls_task(step):
                actions += substituted
                continue
            if step.method is None:
                actions.append(step.action)
                continue
            sub = self._subproblem(actions, step)
            if sub is None:
                return None
            actions = sub
        return check(self.world, self.parts, self.substrate, actions, self.limits)

    def _calls_task(self, step: MacroStep) -> bool:
        return step.method is not None and any(
            _head(s) in self.tasks for s in step.method.subtasks)

    def _position(self, actions: Sequence[str], start: str) -> str:
        """Where the robot stands after `actions` (the last goto, else where it started)."""
        for action in reversed(actions):
            target = re.fullmatch(rf"{MOVE}\((.*)\)", action)
            if target is not None:
                return target.group(1)
        return start

    def _effects_goal(self, step: MacroStep, after: int) -> list[str]:
        assert step.method is not None and step.values is not None
        effects = [f"holds({_bind(e, step.values)},t)" for e in step.method.effects
                   if not e.startswith(AGENT_PREFIX)]
        return [f"kejia_sub(t) :- t >= {after}, {', '.join(effects)}.",
                ":- query(t), not kejia_sub(t)."]

    def _valid(self, actions: list[str], step: MacroStep) -> bool:
        """Whether `actions` are valid with everything taught and reach the step's effects."""
        parts = replace(self.parts, check=self._effects_goal(step, len(actions)))
        return check(self.world, parts, self.substrate, actions, self.limits) is not None

    def _subproblem(self, prefix: list[str], step: MacroStep) -> list[str] | None:
        """The prefix, then the macro's effects reached with primitive actions only."""
        facts = [f"occurs({a},{t})." for t, a in enumerate(prefix, 1)]
        parts = replace(self.parts, base=[*self.parts.base, *facts],
                        check=self._effects_goal(step, len(prefix)))
        planner = IncrementalPlanner(self.world, parts, min(self.max_steps, len(prefix) + GAP),
                                     substrate=self.substrate, limits=self.limits)
        found = planner.plan()
        return [s.action for s in found.steps] if isinstance(found, Plan) else None


def achieves(macros: Macros, translations: Sequence[Translation]) -> bool:
    """Whether a taught procedure of `macros` achieves a fluent the task's goal names."""
    made = {_head(effect) for task in macros.tasks if task.origin == TAUGHT
            for method in task.methods for effect in method.effects}
    if not made:
        return False
    for translation in translations:
        for emitted in translation.rules:
            head = emitted.rule.head
            if head is None or head.atom.name != "goal":
                continue
            for item in emitted.rule.body:
                if isinstance(item, Lit) and item.atom.name == "holds" and item.atom.args \
                        and getattr(item.atom.args[0], "name", "") in made:
                    return True
    return False


def _placed(marks: Sequence[str], actions: Sequence[str], after: int
            ) -> tuple[tuple[str, int], ...]:
    """Each mark with the plan step (t) that does it: in order, after the first `after`."""
    found, t = [], after
    for mark in marks:
        t = next(i for i in range(t + 1, len(actions) + 1) if actions[i - 1] == mark)
        found.append((mark, t))
    return tuple(found)


def _bind(term: str, values: dict[str, str]) -> str:
    return re.sub(r"\b[A-Z][A-Za-z0-9_']*", lambda m: values.get(m.group(0), m.group(0)), term)


def _head(term: str) -> str:
    return term.partition("(")[0]


PLANNERS = ("flat", "hierarchical", "auto")
# `auto` plans hierarchically from this many goal things on: below it the flat planner is
# fast and optimal (a 10-step task plans in well under a second).
AUTO_THINGS = 5


def small(world: World, parts: Parts, translations: list[Translation],
          substrate: Substrate) -> bool:
    """Whether the goal is the flat planner's (fewer than AUTO_THINGS things to move).

    Counted before any macro is read: a short task pays nothing.
    """
    if sum(kind == "object" for kind in world.things.values()) < AUTO_THINGS:
        return True
    wanted = [r for r in wanted_rules(translations, substrate) if r.startswith("kejia_")
              and not r.startswith("kejia_goal_wanted")]
    facts = [r for r in wanted if ":-" not in r]
    # a few named things are flat's; a quantified goal is counted in the world
    if len(facts) == len(wanted):
        return len(facts) < AUTO_THINGS
    return goal_things(world, parts, translations, substrate) < AUTO_THINGS


def plan_with(planner: str, world: World, parts: Parts, translations: list[Translation],
              substrate: Substrate, limits: Limits, max_steps: int = 120,
              macros: Macros | None = None, lean: World | Callable[[], World] | None = None,
              exactly: int | None = None,
              refine: Callable[[list[str]], Plan | None] | None = None) -> Plan | None:
    """A hierarchical plan when `planner` asks for one (auto: a large goal); else None.

    `macros`: a macro file of the user's (``kejia plan --macros``) instead of the
    substrate's; `lean`: the world the planner's Controls read (without things no plan
    moves, incremental.lean_world) or a function making it (called only when a hierarchical
    plan is tried), `world` by default. None means: plan flat (the flat planner, the goal
    small, no macros, or no hierarchical plan found). `exactly`: a plan through a taught
    procedure only of this many steps (the flat planner's shortest); `refine`: how a plan
    through one is refined, given its marks in order (HierarchicalPlanner.refiner).
    """
    if planner not in PLANNERS:
        raise KejiaError(f"unknown planner {planner!r}: one of {', '.join(PLANNERS)}")
    if planner == "flat":
        return None
    # a goal a taught procedure achieves is planned through it, however small
    through = macros is not None and achieves(macros, translations)
    if planner == "auto" and not through and small(world, parts, translations, substrate):
        return None
    macros = macros or default_macros(substrate)
    if macros is None:
        return None
    if callable(lean):
        lean = lean()
    # With `exactly` (a small goal through a taught procedure) the macro level plans with the
    # primitives at once: such a goal mostly wants them too (the milk brought), and one
    # macro-level program costs less than two (the macros alone first).
    found = HierarchicalPlanner(lean or world, parts, translations, macros, substrate, limits,
                                max(max_steps, 120), plan_steps=max_steps,
                                exactly=exactly, refine=refine, alone=exactly is None).plan()
    return found if isinstance(found, Plan) else None
