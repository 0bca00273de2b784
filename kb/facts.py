"""What a world file's ``facts:`` may say: plain ground facts of its own predicates.

They reach clingo as written, so each is checked for what it could do there: an interval
(``big(1..100000000).``) or a pool (``q(1;2).``) makes many facts from one; a number
beyond clingo's 32-bit range is silently wrapped by its parser (a 40-digit number became
``p(-834729262)``); terms nested thousands deep exhaust the recursion of every walker;
and the planner's own atoms (``occurs/2``, ``goal`` …) or a fluent the file's keys state
(``holds(on(X,Y),0)``) would let a file say what the plan and the keys decide, such as a
thing in two places. The initial value of a substrate's own fluent (``holds(lit(lamp2),0)``)
has no key, so it may be a fact.
"""

from __future__ import annotations

import re

from clingo.ast import AST, ASTType

from kejia.transform._ast import walk

MAX_DEPTH = 20  # nesting of terms in one fact
MAX_NUMBER = 2**31 - 1  # clingo's integers
RESERVED = {("occurs", 2), ("goal", 0), ("goal", 1), ("query", 1), ("answer", 1)}
# Fluents the world file's own keys state (on:, in:, at:, closed:, the robot's hands): a
# fact of them would contradict the keys, such as a thing in two places.
KEYED_FLUENTS = {"at", "on", "in", "with", "holding", "open", "samelocation"}
_NUMBER = re.compile(r"(?<![A-Za-z0-9_])\d+")


def text_problem(text: str) -> tuple[int, str] | None:
    """(line within `text`, what is wrong) for what must be refused before parsing."""
    for number, row in enumerate(text.splitlines(), start=1):
        for digits in _NUMBER.findall(row):
            if int(digits) > MAX_NUMBER:
                return number, (f"the number {digits[:20]}{'…' if len(digits) > 20 else ''} "
                                f"is beyond clingo's range (at most {MAX_NUMBER})")
    depth, line = 0, 1
    for char in text:
        line += char == "\n"
        depth += (char == "(") - (char == ")")
        if depth > MAX_DEPTH:
            return line, f"terms are nested more than {MAX_DEPTH} deep"
    return None


def statement_problem(statement: AST) -> str | None:
    """What is wrong with one parsed fact, or None."""
    found: list[str] = []

    def visit(node: AST) -> None:
        if node.ast_type == ASTType.Interval:
            found.append(f"an interval ({node}) makes many facts; list them one by one")
        elif node.ast_type == ASTType.Pool:
            found.append(f"a pool ({node}) makes several facts; write one fact each")

    walk(statement, visit)
    if found:
        return found[0]
    symbol = statement.head.atom.symbol
    arguments: list[AST] = list(getattr(symbol, "arguments", ()))
    signature = (getattr(symbol, "name", ""), len(arguments))
    if signature in RESERVED or signature[0].startswith("kejia_"):
        return f"{signature[0]}/{signature[1]} is the planner's own predicate"
    if signature == ("holds", 2):  # the initial value of a substrate's own fluent
        fluent, time = arguments
        if str(time) != "0":
            return "a world file says what holds at time 0 only: holds(F,0)"
        if getattr(fluent, "name", "") in KEYED_FLUENTS:
            return (f"where things are is said with on:, in: and at: (not {fluent}), so a "
                    "thing is in one place")
    return None
