"""Small constructors over clingo.ast, so the engine never builds ASP as strings."""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence

import clingo
from clingo import ast
from clingo.ast import AST, ASTType

from kejia.transform.errors import CompileError

LOCATION = ast.Location(ast.Position("<lsnl>", 1, 1), ast.Position("<lsnl>", 1, 1))


def located(name: str, line: int = 1) -> ast.Location:
    """A location clingo reports in its messages (we use it to find the emitting rule)."""
    position = ast.Position(name, line, 1)
    return ast.Location(position, position)


def const(name: str) -> AST:
    """A constant term such as ``user``."""
    return ast.SymbolicTerm(LOCATION, clingo.Function(name))


def number(value: int) -> AST:
    return ast.SymbolicTerm(LOCATION, clingo.Number(value))


def var(name: str) -> AST:
    return ast.Variable(LOCATION, name)


def fun(name: str, args: Sequence[AST]) -> AST:
    """A function term ``name(args)``; a constant when there are no arguments."""
    if not args:
        return const(name)
    return ast.Function(LOCATION, name, list(args), 0)


def atom(name: str, args: Sequence[AST]) -> AST:
    return ast.SymbolicAtom(fun(name, args))


def literal(name: str, args: Sequence[AST], negated: bool = False) -> AST:
    sign = ast.Sign.Negation if negated else ast.Sign.NoSign
    return ast.Literal(LOCATION, sign, atom(name, args))


def holds(fluent: AST, time: AST, negated: bool = False) -> AST:
    """``holds(F,T)``, the substrate's fluent literal."""
    return literal("holds", [fluent, time], negated)


def compare(left: AST, operator: int, right: AST) -> AST:
    comparison = ast.Comparison(left, [ast.Guard(operator, right)])
    return ast.Literal(LOCATION, ast.Sign.NoSign, comparison)


def rule(head: AST | None, body: Sequence[AST], location: ast.Location = LOCATION) -> AST:
    """A rule; a head of None makes an integrity constraint."""
    if head is None:
        head = ast.Literal(location, ast.Sign.NoSign, ast.BooleanConstant(False))
    return ast.Rule(location, head, list(body))


class AspSyntaxError(CompileError):
    """clingo could not parse a piece of ASP; `line` is 1-based within that piece."""

    def __init__(self, origin: str, line: int, detail: str) -> None:
        self.line = line
        self.detail = detail
        super().__init__(f"{origin}: ASP syntax error: {detail}")


def parse_statements(text: str, origin: str) -> list[AST]:
    """Parse ASP text into statements; a syntax error raises AspSyntaxError."""
    messages: list[str] = []
    statements: list[AST] = []
    try:
        ast.parse_string(text, statements.append, logger=lambda _code, msg: messages.append(msg),
                         message_limit=5)
    except RuntimeError:
        first = messages[0].strip() if messages else "parsing failed"
        match = re.match(r"<string>:(\d+):[\d-]+: (?:error: )?(.*)", first, re.S)
        line, detail = (int(match.group(1)), match.group(2)) if match else (1, first)
        last = max(1, len(text.rstrip().splitlines()))
        raise AspSyntaxError(origin, min(line, last), detail.splitlines()[0]) from None
    return [s for s in statements if s.ast_type != ASTType.Program]


def walk(node: AST, visit: Callable[[AST], None]) -> None:
    """Call `visit` on every AST node below and including `node`."""
    visit(node)
    for key in node.child_keys:
        child = getattr(node, key)
        if isinstance(child, AST):
            walk(child, visit)
        elif isinstance(child, Sequence) and not isinstance(child, str):
            for item in child:
                if isinstance(item, AST):
                    walk(item, visit)


def has_external_call(node: AST) -> bool:
    """True when the AST contains an ``@f(...)`` call (script functions are never allowed)."""
    found = []

    def visit(item: AST) -> None:
        if item.ast_type == ASTType.Function and item.external:
            found.append(item)

    walk(node, visit)
    return bool(found)


def variables(node: AST) -> list[str]:
    """Variable names in `node`, in order of first appearance."""
    names: list[str] = []

    def visit(item: AST) -> None:
        if item.ast_type == ASTType.Variable and item.name not in names and item.name != "_":
            names.append(item.name)

    walk(node, visit)
    return names


class _Substitute(ast.Transformer):
    def __init__(self, mapping: dict[str, AST]) -> None:
        self.mapping = mapping

    def visit_Variable(self, node: AST) -> AST:  # noqa: N802 - clingo's visitor naming
        return self.mapping.get(node.name, node)


def substitute(node: AST, mapping: dict[str, AST]) -> AST:
    """Replace variables by terms."""
    return _Substitute(mapping)(node)
