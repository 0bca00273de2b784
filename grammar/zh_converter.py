"""What the Chinese converter gives the mixins that convert parts of its trees.

``grammar.zh_semantics.ToEnglish`` turns a Chinese tree into the English grammar's tree;
the conversions of the manual's sentences (``zh_actions``), the GPSR commands
(``zh_gpsr``) and a world's names (``zh_names``) are mixins of it. They call back into it
for noun phrases, words and errors: this base declares those once, for the type checker.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from lark import Token, Tree

if TYPE_CHECKING:
    from kejia.grammar.errors import SemanticError
    from kejia.grammar.zh_lexicon import ZhLexicon, ZhWord

Node = Tree | Token


class ZhConverter:
    """The state and the methods of ``ToEnglish`` its mixins use."""

    zh: ZhLexicon
    text: str

    if TYPE_CHECKING:  # provided by ToEnglish
        def np(self, node: Tree, definite: bool = True) -> Tree: ...  # noqa: D102
        def clause(self, node: Tree) -> Tree: ...  # noqa: D102
        def command(self, node: Tree) -> Tree: ...  # noqa: D102
        def commands(self, node: Tree) -> Tree: ...  # noqa: D102
        def negation(self, node: Tree) -> Tree: ...  # noqa: D102
        def place(self, node: Tree) -> Tree: ...  # noqa: D102
        def placed(self, node: Tree) -> tuple[Tree, Tree]: ...  # noqa: D102
        def pp(self, landmark: Tree, loc: Token | None, marker: str) -> Tree: ...  # noqa: D102
        def preposition(self, english: str, at: Node) -> Token: ...  # noqa: D102
        def determiner(self, word: str, at: Token) -> Tree: ...  # noqa: D102
        def entry(self, token: Token) -> ZhWord: ...  # noqa: D102
        def word(self, token: Token, kind: str = "WORD") -> Token: ...  # noqa: D102
        def verb(self, token: Token) -> Token: ...  # noqa: D102
        def grammar_verb(self, surface: str, at: Node) -> Token: ...  # noqa: D102
        def fail(self, node: Node, message: str, hint: str = "") -> SemanticError: ...  # noqa: D102
