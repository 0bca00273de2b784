"""Canonical forms of ASP programs, so goldens compare up to variable names and literal order.

Two rules are the same when one becomes the other by renaming variables and
reordering body literals. The canonical text of a rule sorts its body by the
literals' shapes (variables blanked), tries the orders of literals that share a
shape, renames variables in order of appearance, and keeps the smallest text.
"""

from __future__ import annotations

import itertools
import re
from collections import Counter

from clingo.ast import AST, ASTType

from kejia.transform import _ast

_VARIABLE = re.compile(r"\b_*[A-Z][A-Za-z0-9_']*")
_MAX_ORDERS = 2_000


def _shape(text: str) -> str:
    return _VARIABLE.sub("_", text)


def _rename(texts: list[str]) -> str:
    mapping: dict[str, str] = {}

    def replace(match: re.Match[str]) -> str:
        name = match.group(0)
        if name not in mapping:
            mapping[name] = f"V{len(mapping)}"
        return mapping[name]

    return "\x00".join(_VARIABLE.sub(replace, text) for text in texts)


def _is_constraint(rule: AST) -> bool:
    head = rule.head
    return (head.ast_type == ASTType.Literal and head.atom.ast_type == ASTType.BooleanConstant
            and not head.atom.value)


def canonical_rule(rule: AST) -> str:
    """The canonical text of one rule."""
    head = "" if _is_constraint(rule) else str(rule.head)
    body = sorted((str(item) for item in rule.body), key=lambda t: (_shape(t), t))
    groups = [list(group) for _, group in itertools.groupby(body, key=_shape)]
    best: str | None = None
    orders = itertools.product(*(itertools.permutations(g) for g in groups))
    for order in itertools.islice(orders, _MAX_ORDERS):
        flat = [text for group in order for text in group]
        candidate = _rename([head, *flat])
        if best is None or candidate < best:
            best = candidate
    assert best is not None
    head_text, *body_texts = best.split("\x00")
    return f"{head_text} :- {', '.join(body_texts)}." if body_texts else f"{head_text}."


def canonical_program(text_or_rules: str | list[AST], origin: str = "<asp>") -> Counter[str]:
    """The multiset of canonical rules of a program (text, or rules as AST)."""
    if isinstance(text_or_rules, str):
        statements = _ast.parse_statements(text_or_rules, origin)
    else:
        statements = text_or_rules
    return Counter(canonical_rule(s) for s in statements if s.ast_type == ASTType.Rule)


def display(rule: AST) -> str:
    """A rule as a person writes it: ``, `` between body literals, ``:-`` for constraints."""
    body = ", ".join(str(item) for item in rule.body)
    if _is_constraint(rule):
        return f":- {body}."
    return f"{rule.head} :- {body}." if body else f"{rule.head}."


def difference(expected: str, actual: str, origin: str = "<asp>") -> tuple[list[str], list[str]]:
    """(missing, unexpected): rules of one program with no counterpart in the other, as written."""
    def keyed(text: str, where: str) -> list[tuple[str, str]]:
        statements = _ast.parse_statements(text, where)
        return [(canonical_rule(s), display(s)) for s in statements if s.ast_type == ASTType.Rule]

    wanted, produced = keyed(expected, origin), keyed(actual, "output")
    remaining = Counter(key for key, _ in produced)
    missing = []
    for key, shown in wanted:
        if remaining[key]:
            remaining[key] -= 1
        else:
            missing.append(shown)
    available = Counter(key for key, _ in wanted)
    unexpected = []
    for key, shown in produced:
        if available[key]:
            available[key] -= 1
        else:
            unexpected.append(shown)
    return missing, unexpected
