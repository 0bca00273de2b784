"""Several tasks planned as one: their goal programs conjoined (issue 11: a new request).

Each task is understood on its own (request.understand: its referents, its questions
back, what it says of where things are); their translations are then joined so that the
plan's goal is every task's goal at once. Each sentence's program says ``goal :- …`` and
``:- not goal.``: put side by side, two such programs would be met by either goal, so
the goal rules are conjoined (their variables renamed apart, one rule for each choice of
a goal rule of every task, when a task has several), and the other rules kept.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import replace

from kejia.transform.engine import EmittedRule, Translation
from kejia.transform.terms import Lit, Rule, Var, map_terms, variables


def conjoined(translations: Sequence[Translation]) -> list[Translation]:
    """`translations` with one goal: every translation's goal holding at once.

    A translation without a goal (knowledge) is kept as it is; with one goal program
    among them nothing changes.
    """
    goals = [[r for r in t.rules if _is_goal(r.rule)] for t in translations]
    tasks = [i for i, g in enumerate(goals) if g]
    if len(tasks) < 2:
        return list(translations)
    renamed = [[_apart(r, n) for r in goals[i]] for n, i in enumerate(tasks)]
    joined: list[EmittedRule] = []
    for choice in itertools.product(*renamed):
        body = tuple(item for rule in choice for item in rule.rule.body)
        rule = Rule(choice[0].rule.head, body)
        joined.append(replace(choice[0], rule=rule, text=str(rule)))
    result = []
    for i, translation in enumerate(translations):
        if i not in tasks:
            result.append(translation)
            continue
        kept = [r for r in translation.rules if not _is_goal(r.rule)]
        if i == tasks[0]:
            kept = [*joined, *kept]
        else:  # the one ":- not goal." is the first task's
            kept = [r for r in kept if not _needs_goal(r.rule)]
        result.append(replace(translation, rules=tuple(kept)))
    return result


def _is_goal(rule: Rule) -> bool:
    return rule.head is not None and rule.head.atom.name == "goal" and not rule.head.atom.args


def _needs_goal(rule: Rule) -> bool:
    """Whether `rule` is ``:- not goal.``."""
    return rule.head is None and len(rule.body) == 1 and isinstance(rule.body[0], Lit) \
        and rule.body[0].negated and rule.body[0].atom.name == "goal"


def _apart(emitted: EmittedRule, n: int) -> EmittedRule:
    """The rule with each variable ``X`` renamed ``X_n`` (so two tasks' X stay two)."""
    names = set(variables(emitted.rule))
    rule = map_terms(emitted.rule, lambda term: Var(f"{term.name}_{n}")
                     if isinstance(term, Var) and term.name in names
                     and term.name != "_" else None)
    return replace(emitted, rule=rule, text=str(rule))
