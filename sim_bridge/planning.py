"""Plans for the bridge from the workbench's own planner (workbench/dialogue/request.py).

The world's names are words (world_words.rules_for), as in ``kejia plan``; nothing is
planned here. A replan understands the task in the world it was first planned in (so
its referents stay the things first meant: "the can on the counter" is still can1 after
someone moved it) and plans it from the observed state: the world's time-0 ``holds``
facts replaced by what was observed (``observed_world``).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import replace
from typing import cast

import clingo
from clorm import FactBase

from kejia.kb.predicates import Holds
from kejia.kb.world import World
from kejia.planner import feasibility
from kejia.planner.incremental import IncrementalPlanner
from kejia.planner.outcomes import Infeasible, Plan
from kejia.planner.solving import Limits
from kejia.planner.substrate import Substrate, default_substrate
from kejia.sim_bridge.appliance import display_facts
from kejia.transform.engine import EmittedRule, Transformer, Translation
from kejia.transform.ruleset import RuleSet, load_rules
from kejia.transform.terms import Fn, Lit, Num, Rule
from kejia.workbench.dialogue.joint_request import conjoined
from kejia.workbench.dialogue.outcomes import RequestOutcome
from kejia.workbench.dialogue.request import Understood, plan_request, understand
from kejia.workbench.world_words import rules_for


def plan_task(world: World, task: str, teach: Sequence[str] = (), max_steps: int = 30,
              time_limit: float = 10.0) -> RequestOutcome:
    """The planner's outcome for `task` in `world` with the taught sentences (in process)."""
    transformer = Transformer(rules_for(load_rules([]), world))
    return plan_request(transformer, world, task, teach, None, max_steps, time_limit)


def observed_world(world: World, observed: Iterable[str], believed: Iterable[str],
                   observable: Iterable[str]) -> World:
    """`world` with its state at time 0 as observed.

    The substrate's inertial fluents the scene observes (`observable`, rules/sim's
    ``observe.observed``) come from `observed` (the
    ``holds(…)`` atoms of observe.observe; a fluent the substrate does not have, such as
    ``fallen``, is dropped: the planner derives its own); the inertial fluents it does not
    observe (``looked``, ``seen``) from `believed`, the plan's predicted state, else from
    the world as it was. A state an appliance's display shows (the world's facts
    ``shows(D,S,F)``, such as heating(M)) holds at time 0 exactly when the display is
    observed showing it (``displays(D,S)``): the display is how the robot sees it.
    """
    inertial = {f.name for f in default_substrate().fluents if f.inertial}
    seen_names = set(observable) & inertial
    seen = [s for s in map(_fluent, observed) if s.name in seen_names]
    kept_belief = [s for s in map(_fluent, believed)
                   if s.name in inertial and s.name not in seen_names]
    believed_names = {s.name for s in kept_belief}

    def stays(fact: object) -> bool:
        if not isinstance(fact, Holds) or fact.time != 0:
            return True
        name = cast(clingo.Symbol, fact.fluent).name
        return name not in seen_names and name not in believed_names

    facts = [f for f in world.facts if stays(f)]
    facts += [Holds(fluent=s, time=0) for s in sorted({*seen, *kept_belief})]
    shows = display_facts(world) if "displays" in set(observable) else []
    if shows:
        read = {(str(s.arguments[0]), str(s.arguments[1])) for s in map(_fluent, observed)
                if s.name == "displays" and len(s.arguments) == 2}
        states = {fluent for _, _, fluent in shows}
        facts = [f for f in facts if not (isinstance(f, Holds) and f.time == 0
                                          and str(f.fluent) in states)]
        facts += [Holds(fluent=clingo.parse_term(fluent), time=0)
                  for fluent in sorted({f for d, r, f in shows if (d, r) in read})]
    return replace(world, facts=FactBase(facts), _asp="", _blocks=())


def _fluent(atom: str) -> clingo.Symbol:
    """``holds(on(a,b))`` → the symbol ``on(a,b)``."""
    inner = atom[len("holds("):-1] if atom.startswith("holds(") else atom
    return clingo.parse_term(inner)


WAS = "kejia_was"  # kejia_was(F): F held at time 0 of the world the task was first planned in


def _at_zero(rule: Rule) -> Rule:
    """`rule` with each ``holds(F,0)`` of its body as ``kejia_was(F)`` (itself if none)."""
    def swap(item: object) -> object:
        if isinstance(item, Lit) and item.atom.name == "holds" and len(item.atom.args) == 2 \
                and item.atom.args[1] == Num(0):
            return Lit(Fn(WAS, (item.atom.args[0],)), item.negated)
        return item
    body = tuple(swap(item) for item in rule.body)
    return rule if body == rule.body else Rule(rule.head, body)  # type: ignore[arg-type]


def _meant(emitted: EmittedRule) -> EmittedRule:
    rule = _at_zero(emitted.rule)
    return emitted if rule is emitted.rule else replace(emitted, rule=rule, text=str(rule))


def _was(planner: IncrementalPlanner) -> list[str]:
    """``kejia_was(F).`` for every fluent F that holds at time 0 of `planner`'s world."""
    planner.fact(clingo.Function("goal"))  # grounds time 0
    atoms = planner.solver.control.symbolic_atoms.by_signature("holds", 2)
    return sorted(f"{WAS}({a.symbol.arguments[0]})." for a in atoms
                  if a.is_fact and a.symbol.arguments[1] == clingo.Number(0))


def replan(world: World, rules: RuleSet, task: str, teach: Sequence[str],
           observed: Sequence[str], believed: Sequence[str], learned: Sequence[str],
           observable: Sequence[str], max_steps: int, limits: Limits,
           first: Plan | None = None, requests: Sequence[str] = (),
           knowledge: Sequence[Translation] = (), answer: str | None = None
           ) -> RequestOutcome:
    """`task` planned again from the observed state, with what execution taught (`learned`).

    As request.plan_request after its understanding (feasibility first, so a task the
    observed world makes impossible is Infeasible with the reason), but planned flat:
    the rest of a task is short. `learned` are sentences the monitor adds from what it
    saw ("Do not open the kitchen door." after a door that did not open).

    A goal the relaxed model cannot judge ("every can": a goal of a negated auxiliary)
    that finds no plan after something was learned is judged by the changes `first` (the
    task's first plan) made of the goal's fluents: when one of them is now out of reach
    (the kitchen's cans behind a door that will not open), the task is infeasible, with
    that reason.

    `requests` are tasks that arrived during execution: each is understood in the
    observed world and planned together with what is left of `task`, their goals
    conjoined (joint_request.conjoined). `knowledge` are sentences already translated (a
    KB's) and `answer` the task's answer to its question back, as plan_request takes them.
    """
    transformer = Transformer(rules_for(rules, world))
    understood = understand(transformer, world, task, [*teach, *learned], answer, knowledge)
    if not isinstance(understood, Understood):
        return understood
    now = observed_world(understood.world, observed, believed, observable)
    substrate = default_substrate()
    taught, translations = understood.taught, understood.translations
    if any(_at_zero(r.rule) is not r.rule for t in translations for r in t.rules):
        # "the sponge from the desk": which sponge is read at time 0 of the world it was
        # first planned in, not of the observed one (someone may have moved it since)
        meant = IncrementalPlanner(understood.world, understood.parts(substrate), 0,
                                   limits.seconds, substrate, limits)
        now = replace(now, extra=(*now.extra, *_was(meant)), _asp="", _blocks=())
        translations = [replace(t, rules=tuple(_meant(r) for r in t.rules))
                        for t in translations]
        understood = replace(understood, translations=translations)
    parts = [(task, translations)]  # each task's own translations, for the reason
    for request in requests:  # understood in the world as observed, then one goal
        later = understand(transformer, now, request, (), None, taught)
        if not isinstance(later, Understood):
            return later
        now = later.world
        parts.append((request, later.translations))
    if requests:
        translations = conjoined([t for _, own in parts for t in own])
        understood = replace(understood, translations=translations)
    relaxed = feasibility.relaxed_rules(taught, translations, substrate)
    planner = IncrementalPlanner(now, understood.parts(substrate), max_steps,
                                 limits.seconds, substrate, limits,
                                 relaxed.rules if relaxed is not None else ())
    impossible = feasibility.check_planned(planner, now, taught, translations, relaxed, limits)
    if impossible is not None:
        return _whose(impossible, parts, now, taught, substrate, limits) if requests \
            else impossible
    found = planner.plan()
    if isinstance(found, Plan):
        return replace(found, lower_bound=len(found.steps))
    if learned and first is not None and found.status.value == "unknown":
        impossible = _out_of_reach(now, taught, translations, first, substrate, limits)
        if impossible is not None:
            return impossible
    return found


def _whose(impossible: Infeasible, parts: list[tuple[str, list[Translation]]], now: World,
           taught: list[Translation], substrate: Substrate, limits: Limits) -> Infeasible:
    """The joint task's impossibility told as the task's that is impossible on its own.

    With a new request, the joint goal's reason would speak of the first task; the first
    task or request that is impossible alone is named instead (both, when only together).
    """
    for n, (said, own) in enumerate(parts):
        alone = feasibility.check(now, taught, own, substrate, limits)
        if alone is not None:
            which = "what is left of the task" if n == 0 else f"the new request {said!r}"
            return replace(alone, reason=f"{which}: {alone.reason}")
    tasks = " and ".join(repr(said) for said, _ in parts)
    return replace(impossible, reason=f"{tasks} together: {impossible.reason}")


def _out_of_reach(now: World, taught: list[Translation], translations: list[Translation],
                  first: Plan, substrate: Substrate, limits: Limits) -> Infeasible | None:
    """Infeasible when a goal-fluent change of the first plan is out of reach now."""
    named = {str(item.atom.args[0].name) for t in translations for r in t.rules
             for item in r.rule.body if isinstance(item, Lit) and item.atom.name == "holds"
             and item.atom.args and isinstance(item.atom.args[0], Fn)}
    changes = sorted(set(first.final_state) - set(first.initial_state))
    wanted = [_fluent(a) for a in changes if _fluent(a).name in named]
    if not wanted or not translations:
        return None
    # with the things' sorts (true facts), so the explanation knows the task names them
    ids = {str(a) for f in wanted for a in f.arguments}
    sorts = sorted((p, t) for p, t in now.unary if t in ids and p != t)
    goal = Rule(Lit(Fn("goal")), (*(Lit(Fn("holds", (_term(f), Fn("lasttime"))))
                                    for f in wanted),
                                  *(Lit(Fn(p, (Fn(t),))) for p, t in sorts)))
    task = translations[0]
    emitted = EmittedRule(goal, str(goal), replace(task.rules[0].provenance, auxiliary=True))
    return feasibility.check(now, taught, [replace(task, rules=(emitted,))], substrate, limits)


def _term(symbol: clingo.Symbol) -> Fn | Num:
    """A clingo symbol as the transformation's term (constants, functions, numbers)."""
    if symbol.type == clingo.SymbolType.Number:
        return Num(symbol.number)
    return Fn(symbol.name, tuple(_term(a) for a in symbol.arguments))
