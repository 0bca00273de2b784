"""Errors of the rule engine."""

from __future__ import annotations

from kejia.grammar.errors import KejiaError, RuleModuleError

__all__ = ["CompileError", "RuleModuleError"]


class CompileError(KejiaError):
    """A sentence could not be turned into valid ASP; names the sentence and the rule module."""
