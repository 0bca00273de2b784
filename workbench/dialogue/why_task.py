"""Which taught sentences a plan depends on, from one program instead of one plan each.

Every taught sentence's rules (and the facts of the things it introduced) are guarded by
``kejia_on(i)``; ``kejia_on(i)`` holds unless ``kejia_off(i)`` is chosen, and at most one
sentence may be off, only while the external ``kejia_explore`` is on. The horizons are
tried in order as the planner does, and at each horizon shorter than the plan the
solver is asked for a plan with one sentence off: each answer names a sentence whose
absence gives a shorter plan (and that plan), which is then excluded and the solver
asked again. At the plan's own length, the plan is pinned and the sentences whose rules
concluded something in it are turned off, in groups halved until each culprit is alone
(``kejia_group``): if the plan then fails, the plan relied on it. What the task comes to
without a sentence it relied on is found in the same program too: the relaxed model
without it first (a goal out of reach is said as the planner says it), then the
horizons from the plan's length on with one of those sentences off, each found
excluded, up to the planner's last (every shorter horizon has no plan without it
already: the search for a shorter plan proved it).

A sentence *matters* to the user when without it

- a shorter plan exists (a norm or a causal rule that made the robot take more steps),
- the plan found is no plan any more (a causal rule or a fact it relied on), or
- the task is understood differently (it introduced or moved a thing the task names).

A sentence whose absence only lets the solver pick another plan of the same length
does not matter: which of two equally short plans is found is the solver's choice, not
a reason. A sentence that moved a thing, or made one the task names, is planned again
without it, as before, so its "without it" is the whole outcome.

The plan explained must be a shortest one: the flat planner's, or one through a taught
procedure that is as short as the flat planner's (`shortest`).
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import clingo

from kejia.grammar.drs import DRS
from kejia.kb.store import Entry
from kejia.kb.world import World
from kejia.planner import feasibility
from kejia.planner.compose import Parts, compose, goal_topics
from kejia.planner.incremental import IncrementalPlanner
from kejia.planner.outcomes import Infeasible, NoPlanWithin, Plan
from kejia.planner.solving import Limits
from kejia.planner.substrate import ACTIVE, Substrate
from kejia.transform.engine import Translation
from kejia.transform.ruleset import RuleSet
from kejia.transform.terms import variables
from kejia.workbench.dialogue.referents import find_references_by_mode
from kejia.workbench.dialogue.request import Understood
from kejia.workbench.dialogue.snapshot import Knowledge
from kejia.workbench.dialogue.templates import Templates, replies, steps_listed
from kejia.workbench.dialogue.verbalise import task_words

ON, OFF, USED = "kejia_on", "kejia_off", "kejia_used"
_CHOICE = f"""
#external kejia_explore.
#external kejia_pin.
{{ {OFF}(I) : kejia_taught(I) }} 1 :- kejia_explore.
{ON}(I) :- kejia_taught(I), not {OFF}(I), not kejia_group(I).
#external kejia_group(I) : kejia_taught(I).
#external kejia_excluded(I) : kejia_taught(I).
:- {OFF}(I), kejia_excluded(I).
#external kejia_one_off.
kejia_some_off :- {OFF}(_).
:- kejia_one_off, not kejia_some_off.
#show {OFF}/1.
#show {USED}/2.
"""
# A head that is one atom (its variables bound by itself): ``holds(falling(X),t)``.
_ATOM = re.compile(r"^-?[a-z_][A-Za-z0-9_]*(\(.*\))?$")


# What the task comes to without a sentence: its plan's actions, or why it has none
Instead = str | Infeasible | NoPlanWithin


@dataclass
class Dependence:
    """What "Why?" found of each taught sentence (by KB id)."""

    shorter: dict[int, list[str]] = field(default_factory=dict)  # id → the shorter plan
    # id → what the task comes to without a sentence the plan relied on (said in words
    # by explain.py, in the dialogue's language)
    instead: dict[int, Instead] = field(default_factory=dict)
    again: list[int] = field(default_factory=list)  # to plan again without it
    complete: bool = True  # False: stopped at the deadline before every sentence was checked


def shortest(plan: Plan) -> bool:
    """Whether `plan` is a shortest one, as `dependence` needs.

    The flat planner's is; so is one through a taught procedure found at the flat
    planner's shortest length (its lower bound), not the macro level's for a large goal.
    """
    return plan.method == "flat" or plan.lower_bound == len(plan.steps)


def dependence(items: Sequence[tuple[Entry, Knowledge]], base: World, world: World,
               understood: Understood, structures: Sequence[DRS], plan: Plan,
               rules: RuleSet, substrate: Substrate | None, max_steps: int,
               limits: Limits) -> Dependence:
    """The sentences `plan` depends on, in one guarded program (see the module).

    `base` is the world file's world, `world` the world now (with every sentence).
    """
    named = _named_things(rules, structures, world, substrate)
    found = Dependence()
    guarded: list[tuple[int, Translation, set[str]]] = []
    placed_by: dict[str, int] = {}
    for _, knowledge in items:
        for p in knowledge.placements:
            placed_by[p.thing] = placed_by.get(p.thing, 0) + 1
    for entry, knowledge in items:
        fresh = {p.thing for p in knowledge.placements
                 if p.sorts and p.thing not in base.things and placed_by[p.thing] == 1}
        if len(fresh) < len(knowledge.placements) or fresh & named:
            found.again.append(entry.id)  # it moved a thing, or made one the task names
        else:
            guarded.append((entry.id, knowledge.translation, fresh))
    if not guarded:
        return found
    program_world, parts = _program(understood, guarded, plan, substrate)
    planner = _Explorer(program_world, parts, max_steps, substrate, limits,
                        [ident for ident, _, _ in guarded])
    relied = planner.explore(len(plan.steps), found.shorter)
    if relied is not None:
        unreached = _out_of_reach(understood, guarded, relied, substrate, limits)
        found.instead.update(unreached)
        pending = [ident for ident in relied if ident not in unreached]
        if not planner.without(pending, len(plan.steps), found.instead):
            found.again += [ident for ident in pending if ident not in found.instead]
            relied = None
    if relied is None:
        if limits.expired() or planner.solver.cancelled:
            found.complete = False
        else:  # the program did not behave as the planner's: plan again without each
            found.shorter.clear()
            found.instead.clear()
            found.again = sorted({*found.again, *(ident for ident, _, _ in guarded)})
    return found


def _out_of_reach(understood: Understood, guarded: list[tuple[int, Translation, set[str]]],
                  relied: list[int], substrate: Substrate | None, limits: Limits
                  ) -> dict[int, Infeasible]:
    """Of `relied`, those without which the task is out of reach even in the relaxed model.

    With the planner's reason (feasibility.check, as planning again would say it first):
    the world without the sentence's new things, the other sentences and the task.
    """
    found: dict[int, Infeasible] = {}
    for ident, translation, fresh in guarded:
        if ident not in relied or limits.expired():
            continue
        taught = [t for t in understood.taught if t is not translation]
        impossible = feasibility.check(understood.world.without_things(fresh), taught,
                                       understood.translations, substrate, limits,
                                       culprits=False)
        if impossible is not None:
            found[ident] = impossible
    return found


def _named_things(rules: RuleSet, structures: Sequence[DRS], world: World,
                  substrate: Substrate | None) -> set[str]:
    """The world things the task's noun phrases may mean, where their count is at stake.

    Every candidate of a definite ("the green can"), and those of an indefinite that has
    no more than it needs ("a red cup" when there is one): without one of them the task
    is understood differently.
    """
    things: set[str] = set()
    for drs in structures:
        if drs.mood != "command":
            continue
        modes = find_references_by_mode(rules, drs, world, (True, False), substrate)
        for references in modes.values():
            for reference in references:
                if reference.referent.definite or len(reference.candidates) <= reference.needed:
                    things |= set(reference.candidates)
    return things


def _program(understood: Understood, guarded: list[tuple[int, Translation, set[str]]],
             plan: Plan, substrate: Substrate | None) -> tuple[World, Parts]:
    """The task's program with each guarded sentence's rules and things under its guard."""
    parts = compose(understood.translations, substrate)
    parts = Parts(list(parts.base), list(parts.state), list(parts.step), list(parts.check),
                  dict(parts.fluents))
    parts.base.append(_CHOICE)
    owner: dict[str, int] = {}
    for ident, translation, fresh in guarded:
        parts.base.append(f"kejia_taught({ident}).")
        owner.update({thing: ident for thing in fresh})
        mine = compose([translation], substrate)
        # what a rule offers the planner to act on (relevant/1, everything) is no
        # knowledge: left on, a superset of what is relevant never changes which plans hold
        offers = {o for r in translation.rules if "T" in variables(r.rule)
                  for o in goal_topics(r.rule, substrate, goal=False)}
        parts.base += [line if line in offers else _guarded(line, ident) for line in mine.base]
        parts.base += [u for line in mine.base if line not in offers
                       for u in _used(line, ident, "base")]
        parts.state += [_guarded(line, ident) for line in mine.state]
        parts.state += [u for line in mine.state for u in _used(line, ident, "t")]
        parts.step += [_guarded(line, ident) for line in mine.step]
        parts.step += [u for line in mine.step for u in _used(line, ident, "t")]
        parts.check += [_guarded(line, ident) for line in mine.check]
        parts.fluents.update(mine.fluents)
    # the plan found, pinned while kejia_pin is on
    parts.base += [f"kejia_pinned({s.action},{s.t})." for s in plan.steps]
    parts.step.append(":- kejia_pin, kejia_pinned(A,t), not occurs(A,t).")
    text = understood.world.asp()
    kept, moved = [], []
    pattern = re.compile(r"\b(" + "|".join(map(re.escape, owner)) + r")\b") if owner else None
    for line in text.splitlines():
        match = pattern.search(line) if pattern is not None else None
        if match is None:
            kept.append(line)
        else:
            moved.append(_guarded(line, owner[match.group(1)]))
    parts.base += moved
    # the world without the guarded things' facts (they are in `parts`, under their guard)
    return replace(understood.world, _asp="\n".join(kept) + "\n"), parts


def _guarded(rule: str, ident: int) -> str:
    """The rule with ``kejia_on(ident)`` first in its body (a fact gets that body)."""
    text = rule.strip()
    head, arrow, body = text.partition(":-")
    if arrow:
        return f"{head}:- {ON}({ident}), {body.lstrip()}"
    return f"{text.removesuffix('.')} :- {ON}({ident})."


def _used(rule: str, ident: int, when: str) -> list[str]:
    """``kejia_used(ident,when)`` when the rule's head holds (its body may have fired).

    A constraint concludes nothing (leaving it out never breaks a plan); a head that is
    not one atom is taken as used.
    """
    head = rule.strip().partition(":-")[0].strip().removesuffix(".").strip()
    if not head:
        return []
    used = f"{USED}({ident},{when})"
    if _ATOM.match(head) and not any(c in head for c in "{;:|#"):
        return [f"{used} :- {ON}({ident}), {head}."]
    return [f"{used} :- {ON}({ident})."]


class _Explorer(IncrementalPlanner):
    """The planner's program and horizons, solved with one taught sentence off at a time."""

    def __init__(self, world: World, parts: Parts, max_steps: int,
                 substrate: Substrate | None, limits: Limits, taught: Sequence[int]) -> None:
        super().__init__(world, parts, max_steps, limits.seconds, substrate, limits)
        self._taught = list(taught)  # the KB ids of the guarded sentences
        self._values: dict[tuple[str, int], bool] = {}  # the horizon's externals as set

    def _external(self, name: str, value: bool, *arguments: int) -> None:
        symbol = clingo.Function(name, [clingo.Number(a) for a in arguments])
        self.solver.control.assign_external(symbol, value)

    def _horizon(self, t: int) -> None:
        """Steps 1..t on (grounded first) and the later ones off; only query(t) asked."""
        self._ground_to(t)
        for step in range(1, self._grounded + 1):
            self._set(ACTIVE, step <= t, step)
        for step in range(self._grounded + 1):
            self._set("query", step == t, step)

    def _ground_to(self, last: int) -> None:
        """Ground the steps up to `last` not grounded yet, in one call.

        A call costs much more than a step, and here the horizons to try are known.
        """
        last = min(last, self.max_steps)
        if last > self._grounded:
            self.solver.ground([(name, [clingo.Number(t)])
                                for t in range(self._grounded + 1, last + 1)
                                for name in ("step", "state", "check")])
            self._grounded = last

    def _set(self, name: str, value: bool, step: int) -> None:
        """`_external`, only when the value changes (a horizon changes few of them)."""
        if self._values.get((name, step)) is not value:
            self._values[name, step] = value
            self._external(name, value, step)

    def _models(self) -> list[clingo.Symbol] | None:
        """The shown atoms of the best model at the current settings, or None if none.

        The best, as the planner keeps the best plan of a horizon; None also when stopped.
        """
        best: list[list[clingo.Symbol]] = []

        def keep(model: clingo.Model) -> None:
            best[:] = [list(model.symbols(shown=True))]

        self.solver.solve(keep)
        return best[0] if best else None

    def _stopped(self) -> bool:
        return self.solver.cancelled or self.solver.limits.expired()

    def explore(self, length: int, shorter: dict[int, list[str]]) -> list[int] | None:
        """Fill `shorter`; the sentences the plan relies on (see the module).

        None when stopped at the deadline, or when the program is not the planner's.
        """
        self._ground_start()
        self._ground_to(length)  # the horizons up to the plan's, in one call
        self._external("kejia_explore", True)
        for t in range(length):
            self._horizon(t)
            if self._goal_needed and self._absent(clingo.Function("goal", [clingo.Number(t)])):
                continue
            while (symbols := self._models()) is not None:
                off = [s.arguments[0].number for s in symbols if s.name == OFF]
                if not off:  # a shorter plan with every sentence: not the planner's program
                    return None
                shorter[off[0]] = _actions(symbols)
                self._external("kejia_excluded", True, off[0])
            if self._stopped():
                return None
        self._horizon(length)
        # the plan itself, every sentence on: which sentences' rules concluded something
        self._external("kejia_explore", False)
        self._external("kejia_pin", True)
        symbols = self._models()
        if symbols is None:
            return None  # stopped, or the program is not the planner's: not decided
        used = sorted({s.arguments[0].number for s in symbols if s.name == USED}
                      - set(shorter))
        return self._relied_on(used)  # the plan fails without each of these

    def without(self, relied: list[int], length: int, instead: dict[int, Instead]) -> bool:
        """What the task comes to without each of `relied`, into `instead`.

        After `explore`: no horizon shorter than the plan has a plan without one of them
        (they were never excluded there). From the plan's length on, unpinned, the
        solver is asked for a plan with one of them off (the others excluded); each
        answer is that sentence's plan, and it is excluded in turn. Those still without
        a plan at the planner's last horizon have none within its steps, as the planner
        says. False when stopped at the deadline.
        """
        if not relied:
            return True
        self._external("kejia_pin", False)
        self._external("kejia_explore", True)
        self._external("kejia_one_off", True)
        for ident in self._taught:
            self._external("kejia_excluded", ident not in relied, ident)
        pending = set(relied)
        t = length
        for t in range(length, self.max_steps + 1):
            if t > self._grounded:  # as many steps again as grounded: few calls, and no
                self._ground_to(2 * self._grounded)  # more than twice the steps needed
            self._horizon(t)
            if self._goal_needed and self._absent(clingo.Function("goal", [clingo.Number(t)])):
                continue
            while pending and (symbols := self._models()) is not None:
                off = next(s.arguments[0].number for s in symbols if s.name == OFF)
                instead[off] = ", ".join(_actions(symbols))
                pending.discard(off)
                self._external("kejia_excluded", True, off)
            if self._stopped():
                return False
            if not pending:
                return True
        for ident in pending:  # as IncrementalPlanner.plan says it
            instead[ident] = NoPlanWithin(f"no plan within {t} steps", t, 0.0, 0.0)
        return True

    def _relied_on(self, used: list[int]) -> list[int] | None:
        """Those of `used` without which the pinned plan fails; None if stopped.

        Group testing: a group all off at once that keeps the plan has no culprit (taken
        as monotone: two sentences that cancel each other out are not looked for); a group
        that breaks it is halved until each culprit is alone. Few solves when few matter.
        """
        if not used:
            return []
        for ident in used:
            self._external("kejia_group", True, ident)
        holds = self._models() is not None
        for ident in used:
            self._external("kejia_group", False, ident)
        if self._stopped():
            return None
        if holds:
            return []
        if len(used) == 1:
            return used
        middle = len(used) // 2
        first = self._relied_on(used[:middle])
        second = self._relied_on(used[middle:]) if first is not None else None
        if first is None or second is None:
            return None
        return first + second


def _actions(symbols: list[clingo.Symbol]) -> list[str]:
    """The actions of a model in their order."""
    steps = sorted((s.arguments[1].number, str(s.arguments[0])) for s in symbols
                   if s.name == "occurs" and len(s.arguments) == 2)
    return [action for _, action in steps]


def origin_of(entries: Iterable[Entry], sentence: str) -> str:
    """Where a taught sentence was read ("manual.txt:44"); "" when said, or not in the KB."""
    return next((e.origin for e in entries if e.text == sentence), "")


def through(entries: Iterable[Entry], plan: Plan, world: World,
            say: Templates | None = None) -> list[str]:
    """The procedures a plan went through, a line each, with where each was read.

    The task as its term and in words (``doing``: "为加热牛奶", verbalise.task_words).
    """
    say = say or replies("en")
    lines = []
    for use in plan.procedures:
        source = origin_of(entries, use.sentence)
        fields: dict[str, Any] = {"procedure": use.name, "task": use.task,
                                  "doing": task_words(world, say, use.task),
                                  "steps": steps_listed(say, [t for _, t in use.steps])}
        lines.append(say("planned_by_from", source=source, **fields) if source
                     else say("planned_by", **fields))
    return lines


def followed(items: Sequence[tuple[Entry, Knowledge]], plan: Plan, world: World,
             say: Templates | None = None) -> dict[int, str]:
    """The KB ids of the procedures the plan went through: what of the plan each gave."""
    say = say or replies("en")
    found: dict[int, str] = {}
    for use in plan.procedures:
        for entry, _ in items:
            if entry.text == use.sentence:
                found[entry.id] = say("plan_follows", task=use.task,
                                      doing=task_words(world, say, use.task),
                                      steps=steps_listed(say, [t for _, t in use.steps]))
    return found
