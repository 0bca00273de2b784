"""Printing ASP the way the paper writes it: X, Y, Z … in order of appearance, ``,`` in bodies."""

from __future__ import annotations

import itertools
from collections.abc import Iterator

from kejia.transform.terms import Cmp, Lit, Rule, Term, Var, substitute, variables

_LETTERS = ("X", "Y", "Z", "U", "V", "W")


def _names() -> Iterator[str]:
    yield from _LETTERS
    for index in itertools.count(1):
        for letter in _LETTERS:
            yield f"{letter}{index}"


def rename_variables(rule: Rule) -> Rule:
    """Name the engine's referent variables X, Y, Z …, its time variables T1, T2 …."""
    names = variables(rule)
    taken = {n for n in names if "__" not in n}
    fresh = (n for n in _names() if n not in taken)
    mapping: dict[str, Term] = {}
    time_index = 0
    for name in names:
        if name.startswith("R__"):
            mapping[name] = Var(next(fresh))
        elif name.startswith("T__"):
            time_index += 1
            while f"T{time_index}" in taken:
                time_index += 1
            mapping[name] = Var(f"T{time_index}")
    return substitute(rule, mapping) if mapping else rule


def _body_rank(item: Lit | Cmp) -> int:
    if isinstance(item, Cmp):
        return 1
    return 2 if item.negated else 0


def order_body(rule: Rule) -> Rule:
    """Positive literals first, then comparisons, then negation as failure (stable)."""
    return Rule(rule.head, tuple(sorted(rule.body, key=_body_rank)))
