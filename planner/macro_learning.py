"""Macros learned from small problems of one domain (the paper's second kind of macro).

Optimal plans of small instances (the flat planner's) are cut into windows of a few
consecutive steps; each window's steps are explained by the action model
(planner/learn_model.py), composed into one STRIPS action, and lifted: every name of the
world in it becomes a variable, the same name the same variable. Windows that lift to the
same macro recur; those seen in enough of the instances learned from are candidates. A
candidate pays off when it shortens the macro-level plans of held-out instances (the
instances not learned from): each occurrence of a macro in a held-out optimal plan replaces
its primitive steps with one step. Candidates are kept greedily, best first, while each
still shortens the held-out plans by at least `min_payoff` of their steps beyond the
macros already kept: one more action to choose from at each step must buy a shorter
horizon.

Sequential composition (a, then b): pre = pre_a ∪ (pre_b − add_a), add = (add_a − del_b)
∪ add_b, del = (del_a − add_b) ∪ del_b. World facts the steps need become `where`
literals, as do the fluents that bind a variable no world fact binds (``holds(on(O,X))``);
the other fluents are `pre`. A `goto` to where the robot already is is dropped when a macro
is used (rules/macros schema), so a goto's "not where it is" is not part of a macro; and a
window that ends with a goto is not one: where to go next is the next task's choice.
"""

from __future__ import annotations

import re
from collections.abc import Collection, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from kejia.planner.learn_model import ActionModel, GroundStep, LearningError, split_term

GOTO = "goto"  # the schema's rule: a goto to the robot's own spot is dropped
PER_STEP = "kejia_step_"  # a name only read, made one step's own (_per_step)
_NAME = re.compile(r"(?<![A-Za-z0-9_])([a-z][A-Za-z0-9_]*)(?![A-Za-z0-9_(])")
_VARIABLE = re.compile(r"(?<![A-Za-z0-9_])([A-Z][A-Za-z0-9_]*)")


@dataclass(frozen=True)
class Trace:
    """An optimal plan of one instance: its actions and the state before each (and after)."""

    name: str
    actions: tuple[str, ...]
    states: tuple[frozenset[str], ...]  # len(actions) + 1 states of fluents (no holds())


@dataclass(frozen=True)
class Macro:
    """A learned macro in the words of the macro schema (rules/macros)."""

    task: str
    parameters: tuple[str, ...]
    where: tuple[str, ...]
    pre: tuple[str, ...]
    subtasks: tuple[str, ...]
    effects: tuple[str, ...]
    deletes: tuple[str, ...]
    lasting: tuple[str, ...] = ()  # effects still true at the end of the plans it was seen in
    free: tuple[str, ...] = ()  # variables of names no step changes, one a step (_per_step)

    @property
    def key(self) -> tuple[Any, ...]:
        """What makes two macros the same (not their name)."""
        return (self.parameters, self.where, self.pre, self.subtasks, self.effects,
                self.deletes)


@dataclass
class Learned:
    """A kept macro and its figures: windows seen, instances seen in, held-out payoff."""

    macro: Macro
    seen: int
    instances: int
    payoff: float = 0.0
    lasting: set[str] | None = None  # the effects that lasted in every window seen


@dataclass
class Settings:
    """How macros are learned."""

    min_length: int = 2
    max_length: int = 6
    min_payoff: float = 0.1  # of the held-out primitive steps, beyond the macros kept
    max_macros: int = 8
    held_out: float = 0.3  # the share of instances not learned from


@dataclass
class Result:
    """What learning found: kept macros, and the figures it judged them by."""

    kept: list[Learned]
    candidates: int
    learned_from: list[str]
    held_out: list[str]
    held_out_steps: int
    covered: dict[str, int] = field(default_factory=dict)  # held-out plan: steps saved
    # the actions the optimal plans still take beside the kept macros (their names)
    primitives: tuple[str, ...] = ()


def trace_of(name: str, initial: Sequence[str], steps: Sequence[tuple[str, Sequence[str]]]
             ) -> Trace:
    """A Trace from a plan's initial state and (action, state after) steps (holds(F) text)."""
    states = [_fluents(initial)] + [_fluents(state) for _, state in steps]
    return Trace(name, tuple(a for a, _ in steps), tuple(states))


def _fluents(state: Sequence[str]) -> frozenset[str]:
    return frozenset(s[len("holds("):-1] if s.startswith("holds(") else s for s in state)


@dataclass
class _Composite:
    """Ground steps composed in sequence."""

    actions: list[str] = field(default_factory=list)
    static: set[str] = field(default_factory=set)
    pre: set[str] = field(default_factory=set)
    pre_not: set[str] = field(default_factory=set)
    add: set[str] = field(default_factory=set)
    delete: set[str] = field(default_factory=set)
    distinct: set[tuple[str, str]] = field(default_factory=set)
    values: set[str] = field(default_factory=set)

    def then(self, step: GroundStep) -> None:
        """Compose `step` after what is here."""
        self.actions.append(step.action)
        self.static |= step.static
        self.pre |= step.pre - self.add
        self.pre_not |= step.pre_not - self.delete
        self.add = (self.add - step.delete) | step.add
        self.delete = (self.delete - step.add) | step.delete
        if split_term(step.action)[0] != GOTO:
            self.distinct |= step.distinct
        self.values |= step.values


def compose(steps: Sequence[GroundStep]) -> _Composite:
    """The ground composition of consecutive steps."""
    composite = _Composite()
    for step in steps:
        composite.then(step)
    return composite


def lift(composite: _Composite, model: ActionModel, final: frozenset[str] = frozenset()
         ) -> Macro | None:
    """The macro of a composition: world names as variables; None if it cannot be written.

    `final` is what holds from the window's end to the end of the plan: the effects among
    them are what the macro did for the task (`lasting`), not on the way (where the robot
    stood).
    """
    names: dict[str, str] = {}
    taken: set[str] = set()

    def variable(value: str, letter: str) -> str:
        if value not in names:
            name, number = letter, 2
            while name in taken:
                name, number = f"{letter}{number}", number + 1
            names[value] = name
            taken.add(name)
        return names[value]

    for action in composite.actions:
        action_name, arguments = split_term(action)
        sorts = model.sorts.get(action_name, [])
        for i, value in enumerate(arguments):
            letter = (sorts[i][:1] if i < len(sorts) and sorts[i] else "x").upper()
            variable(value, letter if letter.isalpha() else "X")
    for literal in sorted(composite.static | composite.pre | composite.pre_not
                          | composite.delete | composite.add):
        for value in _NAME.findall(literal):
            if value in composite.values:
                variable(value, "X")

    def lifted(text: str) -> str:
        return _NAME.sub(lambda m: names.get(m.group(1), m.group(1)), text)

    subtasks = tuple(lifted(a) for a in composite.actions)
    derived = model.derived
    effects = sorted({lifted(f) for f in composite.add if _head(f) not in derived})
    deletes = sorted({lifted(f) for f in composite.delete if _head(f) not in derived})
    parameters = _parameters(subtasks, effects)
    if not parameters:
        return None
    static = sorted({lifted(s) for s in composite.static})
    fluents = sorted({lifted(f) for f in composite.pre})
    # Every variable, parameters too, is bound by a positive literal of `where` (the
    # schema's safety): a world fact, else the fluent before the macro that names it; a
    # fluent naming a helper (where the thing is now) binds it there too.
    bound = {v for s in static if not s.startswith("not ") for v in _VARIABLE.findall(s)}
    where = list(static)
    pre = []
    for fluent in fluents:
        named = set(_VARIABLE.findall(fluent))
        if named - bound or named - set(parameters):
            where.append(f"holds({fluent})")
            bound |= set(_VARIABLE.findall(fluent))
        else:
            pre.append(fluent)
    pre += sorted(f"not {lifted(f)}" for f in composite.pre_not)
    distinct = {(min(lifted(a), lifted(b)), max(lifted(a), lifted(b)))
                for a, b in composite.distinct if lifted(a) != lifted(b)}
    free = tuple(sorted(v for value, v in names.items() if value.startswith(PER_STEP)))
    distinct |= _twice(subtasks, free)
    where += sorted(f"{a} != {b}" for a, b in distinct)
    used = {v for text in (*subtasks, *effects, *deletes, *pre, *where)
            for v in _VARIABLE.findall(text)}
    if used - bound:
        return None  # a variable nothing binds (the schema's safety): not a macro
    lasting = tuple(sorted({lifted(f) for f in composite.add & final}
                           & set(effects)))
    return Macro("_".join(split_term(a)[0] for a in composite.actions), parameters,
                 tuple(where), tuple(pre), subtasks, tuple(effects), tuple(deletes), lasting,
                 free)


def _twice(subtasks: Sequence[str], free: Collection[str] = ()) -> set[tuple[str, str]]:
    """Variables in the same place of one action twice: different things (two balls).

    They were different names in every window the macro was lifted from; one ball picked
    up twice is no carry of two. A step's own variables (`free`, _per_step) may be equal.
    """
    seen: dict[tuple[str, int], set[str]] = {}
    for subtask in subtasks:
        name, arguments = split_term(subtask)
        for i, argument in enumerate(arguments):
            if _VARIABLE.fullmatch(argument) and argument not in free:
                seen.setdefault((name, i), set()).add(argument)
    return {(a, b) for names in seen.values() for a in names for b in names if a < b}


def _head(fluent: str) -> str:
    return fluent.split("(")[0]


def _parameters(subtasks: Sequence[str], effects: Sequence[str]) -> tuple[str, ...]:
    """The variables of what the macro achieves, in the order the subtasks name them."""
    achieved = {v for e in effects for v in _VARIABLE.findall(e)}
    order = dict.fromkeys(v for s in subtasks for v in _VARIABLE.findall(s))
    return tuple(v for v in order if v in achieved)


def _grounded(model: ActionModel, trace: Trace) -> list[GroundStep]:
    return [model.ground(action, trace.states[i]) for i, action in enumerate(trace.actions)]


def canonical(model: ActionModel, trace: Trace) -> Trace:
    """The trace with independent neighbours of one action in the order their things came.

    An optimal plan may put two carried balls down in either order; in one order the
    same carry recurs as one macro. Two neighbouring steps of the same action are swapped
    when neither touches what the other needs or changes, so that the thing named first in
    the plan goes first; the state between them is recomputed.
    """
    actions, states = list(trace.actions), list(trace.states)
    first: dict[str, int] = {}
    for i, action in enumerate(actions):
        for value in split_term(action)[1]:
            first.setdefault(value, i)
    changed = True
    while changed:
        changed = False
        for i in range(len(actions) - 1):
            (name_a, args_a), (name_b, args_b) = split_term(actions[i]), split_term(actions[i + 1])
            if name_a != name_b or not args_a or first[args_b[0]] >= first[args_a[0]]:
                continue
            step_a, step_b = model.ground(actions[i], states[i]), model.ground(actions[i + 1],
                                                                               states[i + 1])
            if not _independent(step_a, step_b, model.derived):
                continue
            actions[i], actions[i + 1] = actions[i + 1], actions[i]
            states[i + 1] = (states[i] - step_b.delete) | (step_b.add - _derived(step_b.add,
                                                                                model.derived))
            changed = True
    return Trace(trace.name, tuple(actions), tuple(states))


def _derived(fluents: frozenset[str], derived: frozenset[str]) -> frozenset[str]:
    return frozenset(f for f in fluents if _head(f) in derived)


def _independent(a: GroundStep, b: GroundStep, derived: frozenset[str]) -> bool:
    """Whether two steps commute: neither changes what the other needs or changes."""
    def touched(step: GroundStep) -> frozenset[str]:
        return (step.add | step.delete) - _derived(step.add | step.delete, derived)

    def needed(step: GroundStep) -> frozenset[str]:
        return (step.pre | step.pre_not) - _derived(step.pre | step.pre_not, derived)

    return not (touched(a) & (needed(b) | touched(b)) or touched(b) & needed(a))


def _from_anywhere(step: GroundStep) -> GroundStep:
    """A first goto whose start is its own: where the robot was is the last task's doing.

    Else a carry learned after a trip back (the robot at the target to start with) would
    need the robot at the target.
    """
    if split_term(step.action)[0] != GOTO:
        return step
    arguments = set(split_term(step.action)[1])
    fresh = {v: f"kejia_start_{i}" for i, v in enumerate(sorted(step.values - arguments))}

    def renamed(items: frozenset[str]) -> frozenset[str]:
        return frozenset(_NAME.sub(lambda m: fresh.get(m.group(1), m.group(1)), i)
                         for i in items)

    return GroundStep(step.action, renamed(step.static), renamed(step.pre),
                      renamed(step.pre_not), renamed(step.add), renamed(step.delete),
                      frozenset((fresh.get(a, a), fresh.get(b, b)) for a, b in step.distinct),
                      frozenset(fresh.get(v, v) for v in step.values))


def _per_step(window: Sequence[GroundStep]) -> list[GroundStep]:
    """The window with each name that no step changes made a name of each step's own.

    A name in no step's effects is only read (a door a route passes, the room of a place,
    a padding door of the PDDL export's goto): the composition is the same whether two
    steps read the same one or two, so each step's are lifted to variables of its own.
    Else the same carry over one door and over two, or the trip there and back through
    the same doors, would be different macros. So is the place the first step leaves
    when no later step names it: a fetch that ends where it started is the same fetch.
    """
    changed = {value for step in window for literal in step.add | step.delete
               for value in _NAME.findall(literal)}
    # and where the first step left (a move's start), which no other step names: a trip
    # that ends where it began is the same macro
    later = {value for step in window[1:] for text in (step.action, *step.static, *step.pre,
                                                       *step.pre_not, *step.add, *step.delete)
             for value in _NAME.findall(text)}
    left = {value for literal in window[0].delete for value in _NAME.findall(literal)} \
        - {value for literal in window[0].add for value in _NAME.findall(literal)} - later
    renamed = []
    for number, step in enumerate(window):
        own = {v: f"{PER_STEP}{number}_{v}"
               for v in step.values - changed | (step.values & left if number == 0 else set())}
        if not own:
            renamed.append(step)
            continue

        def rename(text: str, own: dict[str, str] = own) -> str:
            return _NAME.sub(lambda m: own.get(m.group(1), m.group(1)), text)

        renamed.append(GroundStep(
            rename(step.action), frozenset(map(rename, step.static)),
            frozenset(map(rename, step.pre)), frozenset(map(rename, step.pre_not)),
            frozenset(map(rename, step.add)), frozenset(map(rename, step.delete)),
            frozenset((own.get(a, a), own.get(b, b)) for a, b in step.distinct),
            frozenset(own.get(v, v) for v in step.values)))
    return renamed


def candidates(model: ActionModel, traces: Sequence[Trace], settings: Settings
               ) -> list[Learned]:
    """Every macro some window of the plans lifts to, with how often and where it was seen."""
    found: dict[tuple[Any, ...], Learned] = {}
    where_seen: dict[tuple[Any, ...], set[str]] = {}
    for trace in traces:
        steps = _grounded(model, trace)
        for start in range(len(steps)):
            for length in range(settings.min_length, settings.max_length + 1):
                if start + length > len(steps):
                    break
                if split_term(trace.actions[start + length - 1])[0] == GOTO:
                    continue  # a move at the end is towards the next task: its choice
                window = _per_step([_from_anywhere(steps[start]),
                                    *steps[start + 1:start + length]])
                # what the window makes and nothing undoes until the end of the plan
                lasting = frozenset.intersection(*trace.states[start + length:])
                macro = lift(compose(window), model, lasting)
                if macro is None:
                    continue
                learned = found.setdefault(macro.key, Learned(macro, 0, 0))
                learned.seen += 1
                learned.lasting = (set(macro.lasting) if learned.lasting is None
                                   else learned.lasting & set(macro.lasting))
                where_seen.setdefault(macro.key, set()).add(trace.name)
    for key, learned in found.items():
        learned.instances = len(where_seen[key])
    return list(found.values())


def _match(macro: Macro, trace: Trace, start: int) -> int:
    """The primitive steps of `trace` from `start` that one use of `macro` stands for (0: none).

    Subtasks unify with the steps (a goto may be left out where the robot already is);
    the macro's fluent preconditions must hold before and its effects after.
    """
    best = 0
    for binding, end, skipped in _unify(macro.subtasks, trace, start, {}, [],
                                        frozenset(macro.free)):
        if end - start < 2 or end - start <= best:
            continue
        binding = dict(binding)
        if not all(_at(binding, v, trace.states[at]) for v, at in skipped):
            continue
        if _holds_all(macro, binding, trace.states[start], trace.states[end]):
            best = end - start
    return best


def _unify(subtasks: Sequence[str], trace: Trace, position: int, binding: dict[str, str],
           skipped: list[tuple[str, int]], free: frozenset[str] = frozenset()) -> Any:
    if not subtasks:
        yield binding, position, skipped
        return
    name, arguments = split_term(subtasks[0])
    if name == GOTO:
        yield from _unify(subtasks[1:], trace, position, binding,
                          [*skipped, (arguments[0], position)], free)
    if position < len(trace.actions):
        step_name, values = split_term(trace.actions[position])
        if step_name == name and len(values) == len(arguments):
            extended = dict(binding)
            if all(extended.setdefault(a, v) == v for a, v in zip(arguments, values,
                                                                    strict=True)):
                # distinct variables differ, but a step's own (free) may be the same
                kept = [v for k, v in extended.items() if k not in free]
                if len(set(kept)) == len(kept):
                    yield from _unify(subtasks[1:], trace, position + 1, extended, skipped,
                                      free)


def _at(binding: dict[str, str], variable: str, state: frozenset[str]) -> bool:
    """Whether the robot is at the goto's place (a place no step names: where it is)."""
    here = [f[len("at(agent,"):-1] for f in state if f.startswith("at(agent,")]
    if variable not in binding and here:
        binding[variable] = here[0]
    return f"at(agent,{binding.get(variable, variable)})" in state


def _holds_all(macro: Macro, binding: dict[str, str], before: frozenset[str],
               after: frozenset[str]) -> bool:
    def ground(text: str) -> str:
        return _VARIABLE.sub(lambda m: binding.get(m.group(1), m.group(1)), text)

    stated = [w[len("holds("):-1] for w in macro.where if w.startswith("holds(")]
    for fluent in (*macro.pre, *stated):
        text = ground(fluent)
        if _VARIABLE.search(text) or "(" not in text and not text.startswith("not "):
            continue  # a derived fluent (handempty) is not in a plan's states
        if text.startswith("not "):
            if text[4:] in before:
                return False
        elif text not in before:
            return False
    return all(ground(e) in after for e in macro.effects if not _VARIABLE.search(ground(e)))


def saved(macros: Sequence[Macro], trace: Trace) -> int:
    """How many steps shorter the trace's plan is with these macros (greedy, left to right)."""
    return _cover(macros, trace)[0]


def uncovered(macros: Sequence[Macro], trace: Trace) -> set[str]:
    """The names of the trace's actions that no macro stands for (greedy, left to right)."""
    return _cover(macros, trace)[1]


def _cover(macros: Sequence[Macro], trace: Trace) -> tuple[int, set[str]]:
    position, shorter, left = 0, 0, set()
    ordered = sorted(macros, key=lambda m: -len(m.subtasks))
    while position < len(trace.actions):
        length = max((_match(m, trace, position) for m in ordered), default=0)
        if length >= 2:
            shorter += length - 1
            position += length
        else:
            left.add(split_term(trace.actions[position])[0])
            position += 1
    return shorter, left


def split(traces: Sequence[Trace], share: float) -> tuple[list[Trace], list[Trace]]:
    """Learned-from and held-out instances: every k-th instance held out (k from `share`)."""
    if len(traces) < 2:
        raise LearningError("learning macros needs at least two instances: some to learn "
                            "from, one to check the macros on")
    every = max(2, round(1 / share)) if share > 0 else len(traces) + 1
    held = [t for i, t in enumerate(traces) if i % every == every - 1] or [traces[-1]]
    return [t for t in traces if t not in held], held


def learn(model: ActionModel, traces: Sequence[Trace], settings: Settings | None = None
          ) -> Result:
    """The macros that recur in the plans learned from and pay off on the held-out ones."""
    settings = settings or Settings()
    train, held = split([canonical(model, t) for t in traces], settings.held_out)
    found = candidates(model, train, settings)
    needed = max(2, (len(train) + 1) // 2) if len(train) > 1 else 1
    recurring = [c for c in found if c.instances >= needed]
    total = sum(len(t.actions) for t in held)
    for candidate in recurring:
        candidate.payoff = sum(saved([candidate.macro], t) for t in held) / max(total, 1)
    recurring.sort(key=lambda c: (-c.payoff, -len(c.macro.subtasks), -c.seen, c.macro.key))
    kept: list[Learned] = []
    base = 0.0
    for candidate in recurring:
        if len(kept) == settings.max_macros or candidate.payoff < settings.min_payoff:
            break
        trial = [k.macro for k in kept] + [candidate.macro]
        joint = sum(saved(trial, t) for t in held) / max(total, 1)
        if joint - base >= settings.min_payoff:
            macro = replace(candidate.macro, lasting=tuple(sorted(candidate.lasting or ())))
            kept.append(Learned(macro, candidate.seen, candidate.instances,
                                round(joint - base, 3)))
            base = joint
    final = [k.macro for k in kept]
    left = sorted(set().union(*(uncovered(final, t) for t in (*train, *held))))
    return Result(_named(kept), len(found), [t.name for t in train], [t.name for t in held],
                  total, {t.name: saved(final, t) for t in held}, tuple(left))


def _named(kept: list[Learned]) -> list[Learned]:
    """The kept macros with distinct task names."""
    counts: dict[str, int] = {}
    for learned in kept:
        name = learned.macro.task
        counts[name] = counts.get(name, 0) + 1
        if counts[name] > 1:
            learned.macro = replace(learned.macro, task=f"{name}_{counts[name]}")
    return kept
