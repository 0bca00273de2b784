"""Parsing Chinese LSNL text into the trees of the English grammar.

The segmenter (``zh_lexicon.segment``) gives the words, the LALR parser of
``lsnl_zh.lark`` the structure, and ``zh_semantics.ToEnglish`` the tree of the English
sentence that means the same, which the English semantics turns into the DRS.
"""

from __future__ import annotations

from functools import cached_property, lru_cache

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedInput, UnexpectedToken

from kejia.grammar.errors import KejiaError, LsnlSyntaxError, UnknownWordError, caret
from kejia.grammar.lexicon import Lexicon
from kejia.grammar.zh_errors import zh_errors
from kejia.grammar.zh_lexicon import ZhLexicon, grammar_path, keywords, read_zh_lexicon, segment
from kejia.grammar.zh_semantics import ToEnglish


@lru_cache(maxsize=1)
def _lark() -> Lark:
    """The LALR parser of the Chinese grammar; fed tokens by the segmenter."""
    from kejia.grammar.parser import _cache_file

    grammar = grammar_path().read_text("utf-8")
    return Lark(grammar, parser="lalr", lexer="basic", propagate_positions=True,
                maybe_placeholders=False, cache=_cache_file(grammar))


class ZhParser:
    """The Chinese LSNL for one (English) lexicon and the Chinese words that name its entries."""

    def __init__(self, lexicon: Lexicon) -> None:
        self.lexicon = lexicon

    @cached_property
    def zh(self) -> ZhLexicon:
        """The Chinese lexicon, read and checked on first use."""
        return read_zh_lexicon(self.lexicon)

    def parse(self, text: str) -> Tree:
        """The English-shaped tree of a Chinese text; LsnlSyntaxError with a caret."""
        try:
            tokens = list(segment(text, self.zh))
            tree = self.parse_tokens(text, tokens)
            return ToEnglish(self.zh, text).start(tree)
        except UnknownWordError as error:
            raise error.with_context(text) from None

    def parse_tokens(self, text: str, tokens: list[Token]) -> Tree:
        """The Chinese parse tree of segmented `tokens`."""
        interactive = _lark().parse_interactive("")
        try:
            for token in tokens:
                interactive.feed_token(token)
            end = tokens[-1] if tokens else Token("$END", "")
            return interactive.feed_eof(end)
        except UnexpectedToken as error:
            raise self._explain(text, error, tokens) from None
        except UnexpectedInput as error:  # pragma: no cover - tokens come segmented
            raise LsnlSyntaxError(str(error)) from None

    def words(self, text: str) -> list[str]:
        """The words of `text` as the segmenter cuts it (for messages and completion)."""
        return [str(token.value) for token in segment(text, self.zh)]

    def next_words(self, text: str) -> set[str] | None:
        """The Chinese words the grammar lets come after `text` (None: it does not parse)."""
        try:
            interactive = _lark().parse_interactive("")
            for token in segment(text, self.zh):
                interactive.feed_token(token)
            accepted = interactive.accepts()
        except (UnexpectedInput, KejiaError):
            return None
        by_category: dict[str, set[str]] = {}
        for surface, word in self.zh.words.items():
            by_category.setdefault(word.category, set()).add(surface)
        by_category.setdefault("NUM", set()).update(self.zh.numbers)
        terminals: dict[str, set[str]] = {}
        for surface, terminal in keywords().items():
            terminals.setdefault(terminal, set()).add(surface)
        words: set[str] = set()
        for name in accepted:
            words |= by_category.get(name, set()) | terminals.get(name, set())
        return words

    def _explain(self, text: str, error: UnexpectedToken, tokens: list[Token]) -> LsnlSyntaxError:
        token = error.token
        said = zh_errors()
        said_as, said_and = said.messages["expected"], said.say("expected_and")
        expected = tuple(dict.fromkeys(_describe(name) for name in sorted(error.accepts
                                                                        or error.expected)))
        if token.type == "$END" or not token.value:
            last = tokens[-1] if tokens else None
            line = last.end_line if last is not None and last.end_line else 1
            column = last.end_column if last is not None and last.end_column else 1
            return LsnlSyntaxError(said.say("ends_too_soon"), line=line, column=column,
                                   context=caret(text, line, column, 1), expected=expected,
                                   expected_as=said_as, expected_and=said_and)
        line, column = token.line or 1, token.column or 1
        width = len(str(token.value))
        return LsnlSyntaxError(said.say("unexpected", word=token.value), line=line,
                               column=column, context=caret(text, line, column, width),
                               expected=expected, width=width, expected_as=said_as,
                               expected_and=said_and)


def _describe(name: str) -> str:
    """What the list of what may come calls a terminal: its words (rules/replies/errors.zh.yaml)."""
    said = zh_errors()
    described = said.terminal(name)
    if described is not None:
        return described
    words = [w for w, t in keywords().items() if t == name]
    return said.keywords(words[:2]) if words else name
