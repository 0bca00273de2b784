"""Comparing ASP programs up to variable names and literal order, for golden suites.

Two rules are the same when a one-to-one renaming of variables turns one into the
other with the body literals in any order. That is checked directly: literals are
matched by shape (the literal with its variables blanked) and a backtracking search
extends a consistent renaming. Rules of the two programs are then paired by
bipartite matching, so the result does not depend on rule order.
"""

from __future__ import annotations

import re
from collections import Counter
from dataclasses import dataclass

from clingo.ast import AST, ASTType

from kejia.transform import _ast
from kejia.transform.errors import CompileError

_VARIABLE = re.compile(r"\b_*[A-Z][A-Za-z0-9_']*")
_MAX_STEPS = 200_000


@dataclass(frozen=True)
class _Literal:
    shape: str
    variables: tuple[str, ...]


@dataclass(frozen=True)
class _Rule:
    head: _Literal
    body: tuple[_Literal, ...]
    shown: str


def _literal(text: str) -> _Literal:
    return _Literal(_VARIABLE.sub("_", text), tuple(_VARIABLE.findall(text)))


def _is_constraint(rule: AST) -> bool:
    head = rule.head
    return (head.ast_type == ASTType.Literal and head.atom.ast_type == ASTType.BooleanConstant
            and not head.atom.value)


def display(rule: AST) -> str:
    """A rule as a person writes it: ``, `` between body literals, ``:-`` for constraints."""
    body = ", ".join(str(item) for item in rule.body)
    if _is_constraint(rule):
        return f":- {body}."
    return f"{rule.head} :- {body}." if body else f"{rule.head}."


def checked_rules(text: str, origin: str) -> list[AST]:
    """The rules of a hand-written program (a golden 'asp').

    Directives are refused before clingo's parser could follow an #include.
    """
    for directive in ("#include", "#script"):
        if directive in text:
            raise CompileError(f"{origin}: '{directive}' is not allowed in expected ASP")
    statements = _ast.parse_statements(text, origin)
    for statement in statements:
        if statement.ast_type not in (ASTType.Rule, ASTType.Comment):
            raise CompileError(f"{origin}: expected ASP may hold only rules, not "
                               f"{statement.ast_type.name}")
    return [s for s in statements if s.ast_type == ASTType.Rule]


def _rules(text: str, origin: str) -> list[_Rule]:
    result = []
    for rule in checked_rules(text, origin):
        head = _literal("" if _is_constraint(rule) else str(rule.head))
        result.append(_Rule(head, tuple(_literal(str(b)) for b in rule.body), display(rule)))
    return result


def _bind(mapping: dict[str, str], reverse: dict[str, str], left: tuple[str, ...],
          right: tuple[str, ...]) -> list[str] | None:
    """Extend the renaming so `left` maps onto `right`; the names added, or None."""
    added = []
    for a, b in zip(left, right, strict=True):
        if a in mapping:
            if mapping[a] != b:
                break
        elif b in reverse:
            break
        else:
            mapping[a], reverse[b] = b, a
            added.append(a)
    else:
        return added
    for a in added:
        del reverse[mapping.pop(a)]
    return None


def same_rule(first: _Rule, second: _Rule) -> bool:
    """True when a renaming of variables and a reordering of the body make them equal."""
    if first.head.shape != second.head.shape or len(first.body) != len(second.body):
        return False
    if Counter(lit.shape for lit in first.body) != Counter(lit.shape for lit in second.body):
        return False
    mapping: dict[str, str] = {}
    reverse: dict[str, str] = {}
    if _bind(mapping, reverse, first.head.variables, second.head.variables) is None:
        return False
    candidates = {shape: [i for i, lit in enumerate(second.body) if lit.shape == shape]
                  for shape in {lit.shape for lit in first.body}}
    order = sorted(first.body, key=lambda lit: len(candidates[lit.shape]))
    used: set[int] = set()
    steps = 0

    def search(index: int) -> bool:
        nonlocal steps
        if index == len(order):
            return True
        literal = order[index]
        for candidate in candidates[literal.shape]:
            steps += 1
            if candidate in used or steps > _MAX_STEPS:
                continue
            added = _bind(mapping, reverse, literal.variables, second.body[candidate].variables)
            if added is None:
                continue
            used.add(candidate)
            if search(index + 1):
                return True
            used.discard(candidate)
            for name in added:
                del reverse[mapping.pop(name)]
        return False

    return search(0)


def _pairing(wanted: list[_Rule], produced: list[_Rule]) -> dict[int, int]:
    """A maximum matching of equal rules (augmenting paths): wanted index → produced index."""
    matches = {i: [j for j, p in enumerate(produced) if same_rule(w, p)]
               for i, w in enumerate(wanted)}
    owner: dict[int, int] = {}

    def augment(i: int, seen: set[int]) -> bool:
        for j in matches[i]:
            if j not in seen:
                seen.add(j)
                if j not in owner or augment(owner[j], seen):
                    owner[j] = i
                    return True
        return False

    for i in range(len(wanted)):
        augment(i, set())
    return {i: j for j, i in owner.items()}


def difference(expected: str, actual: str, origin: str = "<asp>") -> tuple[list[str], list[str]]:
    """(missing, unexpected): rules of one program with no counterpart in the other, as written."""
    wanted, produced = _rules(expected, origin), _rules(actual, "output")
    pairs = _pairing(wanted, produced)
    matched = set(pairs.values())
    missing = [w.shown for i, w in enumerate(wanted) if i not in pairs]
    unexpected = [p.shown for j, p in enumerate(produced) if j not in matched]
    return missing, unexpected


def same_program(expected: str, actual: str) -> bool:
    """True when the two programs are equal up to variable names and literal order."""
    missing, unexpected = difference(expected, actual)
    return not missing and not unexpected
