"""One exception tree for the whole workbench.

Every error a user can cause is a `KejiaError`; the CLI catches the root once,
prints the message and exits 2. Each layer has its own class.
"""

from __future__ import annotations


class KejiaError(Exception):
    """Root of every error caused by bad input (sentences, rule modules, files, options)."""


class LsnlSyntaxError(KejiaError, ValueError):
    """A sentence is not in the LSNL: bad structure or an unknown word.

    Attributes:
        line: 1-based line of the offending token in the input text.
        column: 1-based column.
        context: the input line with a caret under the offending token.
        expected: human words for what could come next (may be empty).
        expected_as: how the line of `expected` is said, ``{words}`` the words joined by
            `expected_and` (the Chinese parser says it in Chinese: zh_errors.py).
    """

    def __init__(
        self,
        message: str,
        *,
        line: int = 0,
        column: int = 0,
        context: str = "",
        expected: tuple[str, ...] = (),
        hint: str = "",
        width: int = 1,
        expected_as: str = "expected {words}",
        expected_and: str = ", ",
    ) -> None:
        self.line = line
        self.column = column
        self.context = context
        self.expected = expected
        self.hint = hint
        self.width = width
        self.expected_as = expected_as
        self.expected_and = expected_and
        self.reason = message
        super().__init__(self._render())

    def with_context(self, text: str) -> LsnlSyntaxError:
        """The same error with the caret context drawn from the whole input `text`."""
        return type(self)(self.reason, line=self.line, column=self.column,
                          context=caret(text, self.line, self.column, self.width),
                          expected=self.expected, hint=self.hint, width=self.width,
                          expected_as=self.expected_as, expected_and=self.expected_and)

    def _render(self) -> str:
        parts = [f"{self.line}:{self.column}: {self.reason}" if self.line else self.reason]
        if self.context:
            parts.append(self.context.rstrip("\n"))
        if self.expected:
            parts.append(self.expected_as.format(words=self.expected_and.join(self.expected)))
        if self.hint:
            parts.append(self.hint)
        return "\n".join(parts)


def caret(text: str, line: int, column: int, width: int = 1) -> str:
    """The input line `line` with carets under its characters `column` … `column + width - 1`.

    Columns count characters; a terminal shows a wide (CJK) character in two cells, so the
    carets stand under the cells the characters take: 书 gets ``^^``.
    """
    if not line:
        return ""
    lines = text.splitlines() or [""]
    shown = lines[min(line, len(lines)) - 1]
    before = cells(shown[:max(column - 1, 0)]) + max(column - 1 - len(shown), 0)
    under = cells(shown[column - 1:column - 1 + max(1, width)])
    return f"  {shown}\n  {' ' * before}{'^' * max(1, under)}"


def cells(text: str) -> int:
    """How many terminal cells `text` takes: two for a wide or full-width character."""
    import unicodedata

    return sum(2 if unicodedata.east_asian_width(char) in ("W", "F") else 1 for char in text)


class UnknownWordError(LsnlSyntaxError):
    """A word that no lexicon file defines."""


class SemanticError(LsnlSyntaxError):
    """A well-formed sentence that cannot be given a meaning (e.g. 'it' with no antecedent).

    Attributes:
        key: the message's key in rules/replies/semantics.*.yaml (grammar/messages.py),
            the same in every language ("no_antecedent_thing"); "" for a plain message.
    """

    key = ""


class MissingRoleError(SemanticError):
    """A task that leaves out a part its verb needs ("Go and find the can.": go where?).

    Attributes:
        question: what to ask back in the sentence's language, e.g. "Where should I go?",
            我应该去哪里？ (the templates ``ask_*`` of rules/replies/semantics.*.yaml).
        role: the role left out ("place", "recipient", "theme").
        verb: the verb's lemma ("go").
        named: how the question names what was said: "it", "him", "her", "them", a name,
            or "" when nothing was.
    """

    role = ""
    verb = ""
    named = ""

    question = ""


class KindMismatchError(SemanticError):
    """A role filled by the wrong kind of thing ("find the waving": a gesture, no thing)."""


class RuleModuleError(KejiaError):
    """A lexicon or transformation module on disk is malformed; the message names file:line."""
