"""The engine's own immutable ASP terms, literals and rules.

Walking clingo's AST from Python crosses the C boundary at every attribute, which
made renaming and substitution the slowest part of the engine. So the engine works
on these small values, built only from validated identifiers, and hands the result
to clingo's parser and grounder (``engine.validate``) before anyone sees it.
Templates and lexicon terms are parsed with clingo at load time and converted here.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import TypeVar, cast

from clingo import SymbolType
from clingo.ast import AST, ASTType, ComparisonOperator

from kejia.transform.errors import CompileError


@dataclass(frozen=True, slots=True)
class Var:
    """A variable."""

    name: str

    def __str__(self) -> str:
        return self.name


@dataclass(frozen=True, slots=True)
class Fn:
    """A function term, or a constant when it has no arguments."""

    name: str
    args: tuple[Term, ...] = ()

    def __str__(self) -> str:
        if not self.args:
            return self.name
        return f"{self.name}({','.join(str(a) for a in self.args)})"


@dataclass(frozen=True, slots=True)
class Num:
    """An integer."""

    value: int

    def __str__(self) -> str:
        return str(self.value)


@dataclass(frozen=True, slots=True)
class BinOp:
    """Arithmetic: ``T+1``."""

    left: Term
    op: str
    right: Term

    def __str__(self) -> str:
        def operand(term: Term) -> str:
            return f"({term})" if isinstance(term, BinOp) else str(term)

        return f"{operand(self.left)}{self.op}{operand(self.right)}"


Term = Var | Fn | Num | BinOp


@dataclass(frozen=True, slots=True)
class Lit:
    """An atom, possibly under negation as failure."""

    atom: Fn
    negated: bool = False

    def __str__(self) -> str:
        return f"not {self.atom}" if self.negated else str(self.atom)


@dataclass(frozen=True, slots=True)
class Cmp:
    """A comparison such as ``U != Y``."""

    left: Term
    op: str
    right: Term

    def __str__(self) -> str:
        return f"{self.left} {self.op} {self.right}"


BodyItem = Lit | Cmp


@dataclass(frozen=True, slots=True)
class Rule:
    """``head :- body.``; no head makes an integrity constraint."""

    head: Lit | None
    body: tuple[BodyItem, ...] = ()

    def __str__(self) -> str:
        body = ", ".join(str(item) for item in self.body)
        if self.head is None:
            return f":- {body}."
        return f"{self.head} :- {body}." if body else f"{self.head}."


# --- constructors (the names the interpreter uses) ------------------------------------
def const(name: str) -> Fn:
    """The constant ``name``."""
    return Fn(name)


def number(value: int) -> Num:
    """The integer term `value`."""
    return Num(value)


def var(name: str) -> Var:
    """The variable ``name``."""
    return Var(name)


def fun(name: str, args: Iterable[Term]) -> Fn:
    """The function term ``name(args)``."""
    return Fn(name, tuple(args))


def literal(name: str, args: Iterable[Term], negated: bool = False) -> Lit:
    """The literal ``name(args)``, under negation as failure when `negated`."""
    return Lit(Fn(name, tuple(args)), negated)


def holds(fluent: Term, time: Term, negated: bool = False) -> Lit:
    """``holds(F,T)``, the substrate's fluent literal."""
    return Lit(Fn("holds", (fluent, time)), negated)


def compare(left: Term, op: str, right: Term) -> Cmp:
    """The comparison ``left op right``."""
    return Cmp(left, op, right)


def rule(head: Lit | None, body: Iterable[BodyItem]) -> Rule:
    """The rule ``head :- body.``; no head makes an integrity constraint."""
    return Rule(head, tuple(body))


# --- operations -------------------------------------------------------------------------
Node = TypeVar("Node", Term, Lit, Cmp, Rule)
Change = Callable[[Term], "Term | None"]


def map_terms(node: Node, change: Change) -> Node:
    """`node` (a term, literal, comparison or rule) with `change` applied to its terms.

    `change` sees every term, outermost first (an atom counts as a term), and gives its
    replacement, or None to keep the term and walk into its arguments.
    """
    if isinstance(node, Rule):
        head = None if node.head is None else _map_lit(node.head, change)
        return Rule(head, tuple(_map_lit(item, change) if isinstance(item, Lit)
                                else _map_cmp(item, change) for item in node.body))
    if isinstance(node, Lit):
        return _map_lit(node, change)
    if isinstance(node, Cmp):
        return _map_cmp(node, change)
    return _map_term(node, change)


def _map_lit(lit: Lit, change: Change) -> Lit:
    # an atom is a term to `change`: a constant atom is renamed like any constant
    return Lit(cast(Fn, _map_term(lit.atom, change)), lit.negated)


def _map_cmp(comparison: Cmp, change: Change) -> Cmp:
    return Cmp(_map_term(comparison.left, change), comparison.op,
               _map_term(comparison.right, change))


def _map_term(term: Term, change: Change) -> Term:
    new = change(term)
    if new is not None:
        return new
    if isinstance(term, Fn) and term.args:
        return Fn(term.name, tuple(_map_term(arg, change) for arg in term.args))
    if isinstance(term, BinOp):
        return BinOp(_map_term(term.left, change), term.op, _map_term(term.right, change))
    return term


def substitute(node: Node, mapping: Mapping[str, Term]) -> Node:
    """Replace variables by terms, in a term, literal, comparison or rule."""
    return map_terms(node, lambda term: mapping.get(term.name) if isinstance(term, Var)
                     else None)


def rename_constants(node: Node, mapping: Mapping[str, Term]) -> Node:
    """Replace constants (functions without arguments) by terms, like `substitute`."""
    return map_terms(node, lambda term: mapping.get(term.name)
                     if isinstance(term, Fn) and not term.args else None)


def variables(node, into: list[str] | None = None) -> list[str]:  # noqa: ANN001
    """Variable names in order of first appearance."""
    names = [] if into is None else into
    if isinstance(node, Var):
        if node.name not in names:
            names.append(node.name)
    elif isinstance(node, Fn):
        for arg in node.args:
            variables(arg, names)
    elif isinstance(node, Lit):
        variables(node.atom, names)
    elif isinstance(node, Cmp | BinOp):
        variables(node.left, names)
        variables(node.right, names)
    elif isinstance(node, Rule):
        if node.head is not None:
            variables(node.head, names)
        for item in node.body:
            variables(item, names)
    return names


# --- from clingo's AST (load time only) -------------------------------------------------
_COMPARISONS = {ComparisonOperator.Equal: "=", ComparisonOperator.NotEqual: "!=",
                ComparisonOperator.LessThan: "<", ComparisonOperator.LessEqual: "<=",
                ComparisonOperator.GreaterThan: ">", ComparisonOperator.GreaterEqual: ">="}
_OPERATORS = {0: "^", 1: "?", 2: "&", 3: "+", 4: "-", 5: "*", 6: "/", 7: "\\", 8: "**"}


def term_from_ast(node: AST) -> Term:
    """A clingo AST term as an engine term; anything outside plain terms is refused."""
    kind = node.ast_type
    if kind == ASTType.Variable:
        return Var(node.name)
    if kind == ASTType.SymbolicTerm:
        symbol = node.symbol
        if symbol.type == SymbolType.Number:
            return Num(symbol.number)
        if symbol.type == SymbolType.Function and not symbol.arguments:
            return Fn(symbol.name)
        raise CompileError(f"only plain terms are allowed here, not {symbol}")
    if kind == ASTType.Function:
        if node.external:
            raise CompileError("'@' calls are not allowed")
        if not node.name:
            raise CompileError(f"tuples are not allowed here: '{node}'")
        return Fn(node.name, tuple(term_from_ast(a) for a in node.arguments))
    if kind == ASTType.BinaryOperation and node.operator_type in (3, 4):
        return BinOp(term_from_ast(node.left), _OPERATORS[node.operator_type],
                     term_from_ast(node.right))
    raise CompileError(f"only plain terms are allowed here, not '{node}'")


def body_from_ast(node: AST) -> BodyItem:
    """A body literal or comparison from clingo's AST."""
    if node.ast_type != ASTType.Literal:
        raise CompileError(f"only literals and comparisons are allowed here, not '{node}'")
    atom = node.atom
    negated = node.sign != 0
    if node.sign == 2:
        raise CompileError(f"double negation is not allowed: '{node}'")
    if atom.ast_type == ASTType.Comparison:
        if len(atom.guards) != 1 or negated:
            raise CompileError(f"write one comparison at a time: '{node}'")
        guard = atom.guards[0]
        return Cmp(term_from_ast(atom.term), _COMPARISONS[guard.comparison],
                   term_from_ast(guard.term))
    if atom.ast_type == ASTType.SymbolicAtom:
        term = term_from_ast(atom.symbol)
        if not isinstance(term, Fn):
            raise CompileError(f"'{node}' is not an atom")
        return Lit(term, negated)
    raise CompileError(f"only literals and comparisons are allowed here, not '{node}'")


def rule_from_ast(node: AST) -> Rule:
    """A normal rule or integrity constraint from clingo's AST."""
    head = node.head
    if head.ast_type != ASTType.Literal:
        raise CompileError(f"a rule head must be one atom (no choices, disjunctions or "
                           f"aggregates): '{node}'")
    body = tuple(body_from_ast(item) for item in node.body)
    if head.atom.ast_type == ASTType.BooleanConstant:
        if head.atom.value:
            raise CompileError(f"'#true' heads are not allowed: '{node}'")
        return Rule(None, body)
    item = body_from_ast(head)
    if not isinstance(item, Lit) or item.negated:
        raise CompileError(f"a rule head must be one atom (no choices, disjunctions or "
                           f"aggregates): '{node}'")
    return Rule(item, body)
