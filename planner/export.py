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
from kejia.planner.solving import Solver
from kejia.planner.substrate import Substrate, default_substrate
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


def _substrate_now(substrate: Substrate) -> list[str]:
    """The substrate's base part and its state(t) part at t = 0, as text."""
    lines: list[str] = []
    part = "base"
    to_zero = _AtZero()
    for statement in substrate.statements():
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


def export(world: World, knowledge: Sequence[tuple[str, Translation]], origin: str,
           substrate: Substrate | None = None) -> str:
    """The standalone program; `knowledge` is (label, translation) per taught sentence."""
    substrate = substrate or default_substrate()
    programs = ", ".join(p.name for p in substrate.programs)
    out = [f"% KeJia knowledge base, exported: the world ({origin}), the substrate at time 0",
           "% and the taught sentences in force. Run it with: clingo THIS_FILE", "",
           "% --- the world", world.asp().rstrip(), "",
           f"% --- the substrate ({comment_text(substrate.folder.name)}: "
           f"{comment_text(programs)}): actions, and the state at 0",
           *_substrate_now(substrate), ""]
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
    solver = Solver(warnings=True, message_limit=10_000)  # every undefined input, however many
    solver.add("base", [], text)
    solver.ground([("base", [])])
    for message in solver.messages:
        if message.code == clingo.MessageCode.AtomUndefined:
            atom = re.sub(r"#?\b[A-Z_]\w*", "x", message.text.strip().splitlines()[-1].strip())
            try:
                symbol = clingo.parse_term(atom)
            except RuntimeError:
                continue
            found.add((symbol.name, len(symbol.arguments)))
    return sorted(found)
