"""Printing ASP the way the paper writes it: X, Y, Z … in order of appearance, ``,`` in bodies."""

from __future__ import annotations

import itertools
from collections.abc import Iterator

from clingo.ast import AST, ASTType

from kejia.transform import _ast

_LETTERS = ("X", "Y", "Z", "U", "V", "W")


def _names() -> Iterator[str]:
    yield from _LETTERS
    for index in itertools.count(1):
        for letter in _LETTERS:
            yield f"{letter}{index}"


def rename_variables(rule: AST) -> AST:
    """Name the engine's referent variables X, Y, Z …, its time variables T1, T2 …."""
    names = _ast.variables(rule)
    taken = {n for n in names if "__" not in n}
    fresh = (n for n in _names() if n not in taken)
    mapping: dict[str, AST] = {}
    time_index = 0
    for name in names:
        if name.startswith("R__"):
            mapping[name] = _ast.var(next(fresh))
        elif name.startswith("T__"):
            time_index += 1
            while f"T{time_index}" in taken:
                time_index += 1
            mapping[name] = _ast.var(f"T{time_index}")
    return _ast.substitute(rule, mapping) if mapping else rule


def is_constraint(rule: AST) -> bool:
    head = rule.head
    return (head.ast_type == ASTType.Literal and head.atom.ast_type == ASTType.BooleanConstant
            and not head.atom.value)


def _body_rank(item: AST) -> int:
    if item.ast_type == ASTType.Literal and item.atom.ast_type == ASTType.Comparison:
        return 1
    return 2 if item.ast_type == ASTType.Literal and item.sign != 0 else 0


def order_body(rule: AST) -> AST:
    """Positive literals first, then comparisons, then negation as failure (stable)."""
    return rule.update(body=sorted(rule.body, key=_body_rank))


def rule_text(rule: AST) -> str:
    """One rule in the paper's notation: ``head :- a, b.`` or ``:- a, b.``."""
    body = ", ".join(str(item) for item in rule.body)
    if is_constraint(rule):
        return f":- {body}."
    return f"{rule.head} :- {body}." if body else f"{rule.head}."
