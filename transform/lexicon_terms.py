"""The lexicon's ASP fragments, parsed once into clingo Term and checked.

The fragments are verb goals, actions and states, and noun and pronoun terms; a failure
names the file:line of the entry.
"""

from __future__ import annotations

import functools
import re

from kejia.grammar.drs import Task
from kejia.grammar.lexicon import Lexicon, Sense
from kejia.transform import _ast
from kejia.transform.errors import CompileError, RuleModuleError
from kejia.transform.terms import Fn, Term, term_from_ast, variables

# A lexicon term is a plain ASP term: no directives, strings, operators or statements.
_TERM_TEXT = re.compile(r"[A-Za-z0-9_(), ]+\Z")
_ROLE_VARIABLES = {"Theme": "theme", "Recipient": "recipient", "Place": "place",
                   "Subject": "subject"}


def parse_term(text: str, source: str, allowed: set[str], *, function: bool = True) -> Term:
    """Parse an ASP term written in a lexicon entry; only `allowed` variables may occur.

    With `function`, the term must be a constant or a function term (a fluent, an action).
    """
    if not _TERM_TEXT.match(text) or not _balanced(text):
        raise RuleModuleError(f"{source}: {text!r} is not a plain ASP term (letters, digits, _, "
                              "balanced parentheses and commas only)")
    term = _parsed(text)
    if term is None:
        raise RuleModuleError(f"{source}: {text!r} is not one valid ASP term")
    if function and not isinstance(term, Fn):
        raise RuleModuleError(f"{source}: {text!r} must be a constant or a function term such "
                              "as holding(Theme), not a variable or a number")
    unknown = [v for v in variables(term) if v not in allowed]
    if unknown:
        raise RuleModuleError(f"{source}: {text!r} uses {', '.join(unknown)}; allowed here: "
                              + (", ".join(sorted(allowed)) or "no variables"))
    return term


@functools.lru_cache(maxsize=4096)
def _parsed(text: str) -> Term | None:
    """The term `text` writes, or None; once per text (verbs share their senses' goals)."""
    try:
        [statement] = _ast.parse_statements(f"kejia_term({text}).", "<lexicon>")
        symbol = statement.head.atom.symbol
        [argument] = symbol.arguments
        if symbol.name != "kejia_term" or list(statement.body):
            return None
        return term_from_ast(argument)
    except (CompileError, ValueError, AttributeError, RuntimeError):
        return None


def _balanced(text: str) -> bool:
    depth = 0
    for char in text:
        depth += {"(": 1, ")": -1}.get(char, 0)
        if depth < 0:
            return False
    return depth == 0


class CompiledLexicon:
    """Parsed ASP fragments of a lexicon, keyed by word (and verb sense)."""

    def __init__(self, lexicon: Lexicon) -> None:
        self.lexicon = lexicon
        self._pronouns = {word: parse_term(p.term, p.source, set())
                          for word, p in lexicon.pronouns.items() if p.term}
        self._nouns = {word: parse_term(n.term, n.source, {"Of"})
                       for word, n in lexicon.nouns.items() if n.term}
        self._goals: dict[tuple[str, int], list[tuple[Term, bool]]] = {}
        self._actions: dict[tuple[str, int], Term | None] = {}
        self._states: dict[tuple[str, int], Term] = {}
        for lemma, verb in lexicon.verbs.items():
            for index, sense in enumerate(verb.senses):
                self._compile_sense(lemma, index, sense)

    def _compile_sense(self, lemma: str, index: int, sense: Sense) -> None:
        roles = {slot.role for slot in sense.frame} | {role for role, _ in sense.defaults}
        allowed = {name for name, role in _ROLE_VARIABLES.items() if role in roles}
        goals = []
        for text in sense.goals:
            negated = text.startswith("not ")
            goals.append((parse_term(text[4:] if negated else text, sense.source, allowed),
                          negated))
        self._goals[(lemma, index)] = goals
        self._actions[(lemma, index)] = (parse_term(sense.action, sense.source, allowed)
                                         if sense.action else None)
        if sense.state:
            self._states[(lemma, index)] = parse_term(sense.state, sense.source, {"Subject"})

    def pronoun_term(self, word: str) -> Term:
        """The parsed term a pronoun stands for (me → user)."""
        return self._pronouns[word]

    def noun_term(self, word: str) -> Term:
        """The parsed term a term noun stands for; it may use ``Of``."""
        return self._nouns[word]

    def goals(self, task: Task) -> list[tuple[Term, bool]]:
        """The parsed goals of a task's verb sense, each with whether it is negated."""
        return self._goals[(task.verb, task.sense)]

    def action(self, task: Task) -> Term | None:
        """The parsed primitive action of a task's verb sense, or None."""
        return self._actions[(task.verb, task.sense)]

    def state(self, lemma: str, sense: int) -> Term:
        """The parsed state of a verb sense, over ``Subject``, for happenings."""
        return self._states[(lemma, sense)]
