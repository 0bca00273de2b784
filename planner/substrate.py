"""The substrate programs (rules/substrate/*.lp), parsed once per process.

Parsing into clingo AST objects is the slow part of setting up a Control; the parsed
statements are immutable and can be added to any number of Controls.
"""

from __future__ import annotations

import functools
from importlib import resources

import clingo
from clingo import ast
from clingo.ast import AST


@functools.cache
def statements(name: str) -> tuple[AST, ...]:
    """The statements of rules/substrate/NAME (e.g. "household.lp")."""
    text = resources.files("kejia.rules").joinpath(f"substrate/{name}").read_text("utf-8")
    parsed: list[AST] = []
    ast.parse_string(text, parsed.append)
    return tuple(parsed)


def add(control: clingo.Control, *names: str) -> None:
    """Add the named substrate programs to a Control."""
    with ast.ProgramBuilder(control) as builder:
        for name in names:
            for statement in statements(name):
                builder.add(statement)
