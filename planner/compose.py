"""Composing taught knowledge and a task into the parts of an incremental program.

The language pipeline emits the standalone form (``lasttime``, ``holds(F,T)``); the
planner grounds one step at a time, so each rule goes where its time lives:

- ``base``: information at time 0;
- ``state(t)``: causal knowledge over ``holds(F,T)`` (and its auxiliaries), T := t;
- ``step(t)``: prohibitions over ``occurs(A,T)``, T := t;
- ``check(t)``: the goal, ``lasttime`` := t, ``goal`` := ``goal(t)``, and
  ``:- query(t), not goal(t).`` in place of ``:- not goal.``
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass, field

from kejia.planner.substrate import GoalNeed, Substrate, default_substrate
from kejia.transform.engine import Translation
from kejia.transform.terms import (
    BodyItem,
    Fn,
    Lit,
    Rule,
    Term,
    Var,
    rename_constants,
    substitute,
    variables,
)

STEP = Fn("t")


@dataclass
class Parts:
    """Rules (as text) for each program part, and where each came from."""

    base: list[str] = field(default_factory=list)
    state: list[str] = field(default_factory=list)
    step: list[str] = field(default_factory=list)
    check: list[str] = field(default_factory=list)
    fluents: dict[str, int] = field(default_factory=dict)  # taught ones: name → arity


def replace_constant(rule: Rule, name: str, value: Term) -> Rule:
    """The rule with every constant `name` replaced by `value`."""
    renamed: Rule = rename_constants(rule, {name: value})
    return renamed


def _mentions(rule: Rule, predicate: str) -> bool:
    items = ([rule.head] if rule.head else []) + list(rule.body)
    return any(isinstance(i, Lit) and i.atom.name == predicate for i in items)


def _goal_rule(rule: Rule) -> Rule:
    rule = replace_constant(rule, "lasttime", STEP)
    rule = replace_constant(rule, "goal", Fn("goal", (STEP,)))
    if rule.head is None:  # ":- not goal." → ":- query(t), not goal(t)."
        return Rule(None, (Lit(Fn("query", (STEP,))), *rule.body))
    return rule


def _static(item: BodyItem, derived: set[str]) -> bool:
    """A body item that is no fluent, or an inertial fluent at time 0 (a description of now).

    A derived fluent at time 0 may itself be grounded only for what a need offers
    (samelocation for the pairs of paired/2), so it is no condition of an offer; nor is
    an auxiliary of a time (``something_on(U,T)``).
    """
    if isinstance(item, Lit) and item.atom.name == "holds":
        fluent = item.atom.args[0]
        name = fluent.name if isinstance(fluent, Fn) else str(fluent)
        return len(item.atom.args) == 2 and str(item.atom.args[1]) == "0" \
            and name not in derived
    return "T" not in variables(item)


def goal_topics(rule: Rule, substrate: Substrate | None = None,
                goal: bool = True, derived_now: bool = False) -> list[str]:
    """What a goal needs the substrate to offer, as its declaration's ``goals`` say.

    In the household: ``topic(C) :- …`` per ``told(P,C)`` (what to say), ``asked.`` to
    answer a question, ``led.`` to guide or follow someone, ``recipient(P) :- …`` for whom
    a thing is brought (the substrate prefers handing it to them), ``paired(X,Y) :- …``
    for the pairs whose samelocation a rule reads, ``relevant(X) :- …`` for the things
    the plan may act on (``everything.`` when a rule reads a fluent of things it does
    not name). Not a `goal`: a taught rule, which has only the needs declared with
    ``otherwise``. `derived_now`: a derived fluent at time 0 is a condition of an offer too
    (for needs that are no substrate's, read in a Control where the substrate's own offers
    ground that fluent: "the person in the kitchen" wants one person told, not each).
    """
    substrate = substrate or default_substrate()
    needs = [n for n in substrate.goals if goal or n.otherwise]
    derived = set() if derived_now else {f.name for f in substrate.fluents if not f.inertial}
    static = [item for item in rule.body if _static(item, derived)]
    result = []
    for item in rule.body:
        if not isinstance(item, Lit) or item.atom.name != "holds":
            continue
        fluent = item.atom.args[0]
        for need in needs:
            if isinstance(fluent, Fn) and fluent.name == need.fluent \
                    and len(fluent.args) == need.arity and _when(item, need) \
                    and (need.negated or not item.negated):
                result.extend(_offer(need, fluent, static))
    return result


# The fact that tells the substrate to ground only what the rules given need (no pair of
# things together at time 0 unless a need offers it), as the planner does.
PLANNING = "planning."


def only_needed(rules: list[Rule], substrate: Substrate | None = None) -> list[str]:
    """Rules over time 0 (descriptions of now) with what they need, and only that.

    "The beer in the dining room" reads samelocation at time 0: the pairs it names are
    offered (``paired``), and ``planning.`` leaves out every other pair of things, which
    in a world of hundreds of things is most of the grounding.
    """
    return [*map(str, rules), *(o for r in rules for o in goal_topics(r, substrate)), PLANNING]


def _when(item: Lit, need: GoalNeed) -> bool:
    """Whether the goal literal is at the time the need is for (any, or the last step)."""
    return not need.final or (len(item.atom.args) == 2
                              and str(item.atom.args[1]) == "lasttime")


def _offer(need: GoalNeed, fluent: Fn, static: list[BodyItem]) -> list[str]:
    """``needs.``, or ``needs(A) :- …`` with what the goal says of A (if it binds A)."""
    if not need.about:
        return [f"{need.needs}."]
    about = tuple(fluent.args[n - 1] for n in need.about)
    wanted = {name for term in about for name in variables(term)}
    body = _binding(static, wanted)
    # Only a positive atom binds a variable; a condition over others is left out (the
    # rule then offers more, never less).
    bound = {name for item in body if isinstance(item, Lit) and not item.negated
             for name in variables(item)}
    body = [item for item in body if set(variables(item)) <= bound]
    if not wanted <= bound:
        return [f"{need.otherwise}."] if need.otherwise else []
    return [str(Rule(Lit(Fn(need.needs, about)), tuple(body)))]


def _binding(items: list[BodyItem], wanted: set[str]) -> list[BodyItem]:
    """The items connected to the `wanted` variables (and nothing about other things)."""
    chosen: list[BodyItem] = []
    reached = set(wanted)
    changed = True
    while changed:
        changed = False
        for item in items:
            names = set(variables(item))
            if item not in chosen and names & reached:
                chosen.append(item)
                reached |= names
                changed = True
    return chosen


def _taught_fluent(rule: Rule) -> dict[str, int]:
    """{name: arity} of the fluent a causal rule concludes (``holds(falling(X),T) :- …``)."""
    head = rule.head
    if head is None or head.negated or head.atom.name != "holds" or not head.atom.args:
        return {}
    fluent = head.atom.args[0]
    return {fluent.name: len(fluent.args)} if isinstance(fluent, Fn) else {}


# Said when a taught rule makes a state start a step after its conditions: the substrate
# may then offer a step that does nothing (the household's wait, appliances.lp).
DELAYED = "delayed."


def _delayed(rule: Rule) -> bool:
    """Whether a causal rule starts its fluent a step after other fluents, no action read.

    "Food in the microwave becomes hot while the microwave is heating.":
    ``holds(hot(X),T) :- holds(in(X,Y),T-1), holds(heating(Y),T-1), …`` (hot one step
    after heating starts). A frame axiom reads its own fluent at T-1, and an action's
    effect reads ``occurs``: neither is delayed.
    """
    fluent = _taught_fluent(rule)
    if not fluent or _mentions(rule, "occurs"):
        return False
    return any(isinstance(item, Lit) and not item.negated and item.atom.name == "holds"
               and len(item.atom.args) == 2 and str(item.atom.args[1]) == "T-1"
               and isinstance(item.atom.args[0], Fn) and item.atom.args[0].name not in fluent
               for item in rule.body)


def compose(translations: list[Translation], substrate: Substrate | None = None) -> Parts:
    """Place every rule of the translations into its program part.

    Each translation's parts are made once and kept (translations never change): a KB
    of a thousand sentences is composed again at the cost of joining lists.
    """
    parts = Parts()
    substrate = substrate or default_substrate()  # once: finding it costs a path lookup
    for translation in translations:
        mine = _composed(translation, substrate)
        parts.base += mine.base
        parts.state += mine.state
        parts.step += mine.step
        parts.check += mine.check
        parts.fluents.update(mine.fluents)
    return parts


_KEPT = 4096  # translations whose parts are kept (a KB's, and the last requests')
_kept: OrderedDict[tuple[int, int], tuple[Translation, Substrate, Parts]] = OrderedDict()


def _composed(translation: Translation, substrate: Substrate) -> Parts:
    """The parts of one translation, from the cache when this very one was composed."""
    key = (id(translation), id(substrate))
    kept = _kept.get(key)
    if kept is not None and kept[0] is translation and kept[1] is substrate:
        _kept.move_to_end(key)
        return kept[2]
    parts = _compose_one(translation, substrate)
    _kept[key] = (translation, substrate, parts)  # holding both keeps their ids unique
    if len(_kept) > _KEPT:
        _kept.popitem(last=False)
    return parts


def _compose_one(translation: Translation, substrate: Substrate) -> Parts:
    parts = Parts()
    for emitted in translation.rules:
        rule = emitted.rule
        if _mentions(rule, "goal"):
            parts.check.append(str(_goal_rule(rule)))
            parts.base.extend(goal_topics(rule, substrate))
        elif "T" in variables(rule):
            parts.base.extend(goal_topics(rule, substrate, goal=False))
            timed = substitute(rule, {"T": STEP})
            (parts.step if _mentions(rule, "occurs") else parts.state).append(str(timed))
            parts.fluents.update(_taught_fluent(rule))
            if _delayed(rule) and DELAYED not in parts.base:
                parts.base.append(DELAYED)
        else:
            parts.base.append(str(rule))
    return parts


__all__ = ["PLANNING", "Parts", "compose", "only_needed", "replace_constant", "Var"]
