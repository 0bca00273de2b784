"""A KB as one standalone ASP program that plain ``clingo`` runs.

The program holds the world's facts, the substrate's base part and its state rules at
time 0, and every taught sentence in force in its standalone form (``holds(F,T)``),
with its provenance as comments. Its answer
set is what the robot knows now (``holds(F,0)``, ``falling``, …); planning, which adds
steps one at a time, stays with ``kejia``.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

import clingo
from clingo import ast
from clingo.ast import AST, ASTType

from kejia.kb.world import World
from kejia.planner import substrate
from kejia.transform.engine import Translation, comment_text


class _AtZero(ast.Transformer):
    """Replace the program parameter ``t`` by 0."""

    def visit_SymbolicTerm(self, node: AST) -> AST:  # noqa: N802 - clingo's visitor names
        symbol = node.symbol
        if symbol.type == clingo.SymbolType.Function and symbol.name == "t" \
                and not symbol.arguments:
            return ast.SymbolicTerm(node.location, clingo.Number(0))
        return node

    def visit_Function(self, node: AST) -> AST:  # noqa: N802
        if node.name == "t" and not node.arguments and not node.external:
            return ast.SymbolicTerm(node.location, clingo.Number(0))
        return node.update(**self.visit_children(node))


def _substrate_now() -> list[str]:
    """The substrate's base part and its state(t) part at t = 0, as text."""
    lines: list[str] = []
    part = "base"
    to_zero = _AtZero()
    for statement in substrate.statements("household.lp"):
        if statement.ast_type == ASTType.Program:
            part = statement.name
            continue
        if statement.ast_type == ASTType.Comment:
            continue
        if part == "base":
            lines.append(str(statement))
        elif part == "state":
            lines.append(str(to_zero(statement)))
    return lines


def export(world: World, knowledge: Sequence[tuple[str, Translation]], origin: str) -> str:
    """The standalone program; `knowledge` is (label, translation) per taught sentence."""
    out = [f"% KeJia knowledge base, exported: the world ({origin}), the substrate at time 0",
           "% and the taught sentences in force. Run it with: clingo THIS_FILE", "",
           "% --- the world", world.asp().rstrip(), "",
           "% --- the substrate (rules/substrate/household.lp): actions, and the state at 0",
           *_substrate_now(), ""]
    out.append("% --- taught sentences")
    for label, translation in knowledge:
        out.append(f"% {comment_text(label)}")
        for rule in translation.rules:
            out.append(f"{rule.text}  % {comment_text(rule.provenance.rule)} "
                       f"({comment_text(rule.provenance.source)})")
    text = "\n".join(out) + "\n"
    undefined = _undefined(text)
    if undefined:  # inputs of the substrate this world does not have (no doors, …)
        text += ("\n% --- inputs this world leaves empty\n"
                 + "".join(f"#defined {name}/{arity}.\n" for name, arity in undefined))
    return text


def _undefined(text: str) -> list[tuple[str, int]]:
    """Predicates used in bodies that no rule defines (clingo would say so on stderr)."""
    found: set[tuple[str, int]] = set()

    def note(_code: clingo.MessageCode, message: str) -> None:
        if "atom does not occur in any rule head" in message:
            atom = re.sub(r"#?\b[A-Z_]\w*", "x", message.strip().splitlines()[-1].strip())
            try:  # a logger must not raise: clingo calls it from C
                symbol = clingo.parse_term(atom)
            except RuntimeError:
                return
            found.add((symbol.name, len(symbol.arguments)))

    control = clingo.Control(logger=note)
    control.add("base", [], text)
    control.ground([("base", [])])
    return sorted(found)
