"""clingo's parser and AST walking, for ASP read from disk.

Templates, lexicon terms and the expected ASP of golden files are parsed here.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence

from clingo import ast
from clingo.ast import AST, ASTType

from kejia.transform.errors import CompileError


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
