"""Loading the LSNL grammar and parsing text into lark trees.

The grammar (``lsnl.lark``) fixes the structure; the lexicon decides which words
are verbs, prepositions, numbers, pronouns and quantifiers through a postlexer,
so a new word is a YAML edit. Unknown words are caught before parsing, with
spelling suggestions, as Attempto's APE does.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Iterable, Iterator
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken
from lark.lexer import PatternStr

from kejia.grammar.errors import (
    KejiaError,
    LsnlSyntaxError,
    RuleModuleError,
    UnknownWordError,
    caret,
)
from kejia.grammar.language import language_of
from kejia.grammar.lexicon import Lexicon

if TYPE_CHECKING:
    from kejia.grammar.zh_parser import ZhParser

MAX_TEXT = 10_000
MAX_WORDS = 120

_RETAG = (
    ("verbs", "VERB"),
    ("prepositions", "PREP"),
    ("pronouns", "PRONOUN"),
)


# Signs no word of several parts spans (its first part is a WORD; later parts may be
# words of the grammar itself: "on top of").
_SIGNS = frozenset({"_COMMA", "_END", "INT"})


class LexiconPostlex:
    """Retags WORD tokens by the lexicon and merges several-word verbs and prepositions."""

    always_accept: tuple[str, ...] = ()

    def __init__(self, lexicon: Lexicon) -> None:
        self.lexicon = lexicon
        self.multiword = lexicon.multiword()
        self.vocabulary = lexicon.vocabulary()

    def process(self, stream: Iterator[Token]) -> Iterator[Token]:
        """Yield the tokens of `stream` with lexicon categories; raise on unknown words."""
        tokens = list(stream)
        if len(tokens) > MAX_WORDS * 4:
            raise LsnlSyntaxError(f"the text has {len(tokens)} words and signs; the limit is "
                                  f"{MAX_WORDS * 4}: split it into shorter sentences")
        index = 0
        while index < len(tokens):
            token = tokens[index]
            if token.type != "WORD":
                yield token
            elif (numbered := self._numbered(tokens, index)) is not None:
                yield numbered  # "ball 1", "ball1": the world's id ball1
                index += 2
                continue
            else:
                merged, used = self._merge(tokens, index)
                if merged is not None:
                    yield merged
                    index += used
                    continue
                yield self._retag(token, tokens[index + 1] if index + 1 < len(tokens) else None)
            index += 1

    def _numbered(self, tokens: list[Token], index: int) -> Token | None:
        """A word and the number after it as one noun, when the lexicon has it (``table2``)."""
        if index + 1 >= len(tokens) or tokens[index + 1].type != "INT":
            return None
        word, number = tokens[index], tokens[index + 1]
        joined = word.value.lower() + number.value
        if self.lexicon.noun(joined) is None and joined not in self.lexicon.names:
            return None
        return Token("WORD", joined, word.start_pos, word.line, word.column, number.end_line,
                     number.end_column, number.end_pos)

    def _merge(self, tokens: list[Token], index: int) -> tuple[Token | None, int]:
        first = tokens[index]
        for parts, category in self.multiword.get(first.value.lower(), ()):
            window = tokens[index:index + len(parts)]
            if len(window) == len(parts) and all(
                tok.type not in _SIGNS and tok.value.lower() == part
                for tok, part in zip(window, parts, strict=True)
            ):
                last = window[-1]
                token = Token(category, " ".join(parts), first.start_pos, first.line,
                              first.column, last.end_line, last.end_column, last.end_pos)
                return token, len(parts)
        return None, 0

    def _retag(self, token: Token, following: Token | None) -> Token:
        word = token.value.lower()
        for table, category in _RETAG:
            if word in getattr(self.lexicon, table):
                return Token.new_borrow_pos(category, word, token)
        if word in self.lexicon.quantifiers:
            # "everything" is a noun phrase as "something" is; its kind makes it universal
            positive = self.lexicon.quantifiers[word].kind in ("some", "every")
            kind = "SOMETHING" if positive else "NOTHING"
            return Token.new_borrow_pos(kind, word, token)
        if word in self.lexicon.numbers and (word != "one" or _counts(following, self.lexicon)):
            return Token.new_borrow_pos("NUMBER", word, token)
        self._check_known(token)
        return token

    def _check_known(self, token: Token) -> None:
        word = token.value.lower()
        stem = word[:-2] if word.endswith("'s") else word
        if stem in self.vocabulary:
            return
        suggestions = _suggest(stem, self.vocabulary, self.lexicon)
        hint = ("did you mean " + " or ".join(f"'{s}'" for s in suggestions) + "?"
                if suggestions else
                "add it to a lexicon file (nouns:, adjectives:, names:, verbs:) under --rules DIR")
        raise UnknownWordError(f"unknown word '{token.value}'", line=token.line or 0,
                               column=token.column or 0, hint=hint, width=len(token.value))



def _counts(following: Token | None, lexicon: Lexicon) -> bool:
    """Whether 'one' counts: before a noun or adjective ("one can"), not otherwise.

    Otherwise it is a noun: "the red one", "the red one on the table".
    """
    if following is None or following.type != "WORD":
        return False
    word = following.value.lower()
    return word not in lexicon.prepositions and word not in lexicon.verbs


def _suggest(word: str, vocabulary: set[str], lexicon: Lexicon) -> list[str]:
    """Close words, plurals folded into their singular, at most three."""
    close = difflib.get_close_matches(word, sorted(vocabulary), n=8, cutoff=0.6)
    folded = dict.fromkeys(lexicon.plurals.get(w, w) for w in close)
    # A world's numbered ids (table1) are no spelling to suggest: "the table" is.
    return [w for w in folded if " " not in w and not w[-1].isdigit()][:3]


def _caret(text: str, token: Token | UnexpectedInput) -> str:
    line = getattr(token, "line", 1) or 1
    column = getattr(token, "column", 1) or 1
    width = len(str(token.value)) if isinstance(token, Token) else 1
    return caret(text, line, column, width)


# What the user sees instead of terminal names.
_TERMINAL_WORDS = {
    "VERB": "a verb (give, bring, put, go, …)",
    "PREP": "a preposition (on, in, to, from, …)",
    "WORD": "a noun, adjective or name",
    "NUMBER": "a number",
    "INT": "a number",
    "PRONOUN": "a pronoun (me, it, him, her)",
    "NOTHING": "'nothing'",
    "SOMETHING": "'something'",
    "_END": "'.'",
    "_COMMA": "','",
    "$END": "the end of the sentence",
}


def describe_terminal(name: str) -> str:
    """Human words for a grammar terminal."""
    if name in _TERMINAL_WORDS:
        return _TERMINAL_WORDS[name]
    return ("'" + name.lstrip("_").lower().replace("dont", "don't").replace("doesnt", "doesn't")
            + "'")


_DETERMINERS = {"THE", "A", "AN", "ANY", "NO", "SOME", "YOUR", "MY", "EVERY", "ANOTHER"}


def describe_expected(names: set[str]) -> tuple[str, ...]:
    """What could come next, in words, determiners folded into one item."""
    words = []
    if names & _DETERMINERS:
        words.append("a determiner (the, a, …)")
    words.extend(describe_terminal(name) for name in sorted(names - _DETERMINERS))
    return tuple(dict.fromkeys(words))


def grammar_text() -> str:
    """The LSNL grammar, as shipped.

    Read beside this file, not with importlib.resources, whose ``files()`` imports
    zipfile and importlib's readers (a few ms of every request).
    """
    return Path(__file__).with_name("lsnl.lark").read_text("utf-8")


def grammar_keywords() -> set[str]:
    """The words of the LSNL grammar itself ("the", "is", "then"), which no entry may be."""
    return {m.group(1).lower() for m in
            re.finditer(r'^[A-Z_]+:\s*"([A-Za-z\']+)"i', grammar_text(), re.M)}


def check_keywords(lexicon: Lexicon) -> None:
    """Refuse lexicon words that are words of the grammar itself (``then``, ``is``).

    The lexer reserves those, so such an entry could never be reached.
    """
    keywords = grammar_keywords()
    for category in ("nouns", "adjectives", "names", "prepositions", "pronouns", "verbs"):
        for word, entry in getattr(lexicon, category).items():
            # A verb, preposition or adjective of several words may hold one after its
            # first ("on top of", "pointing to the left"): the postlexer merges those
            # whatever the later tokens are.
            parts = word.split()[:1] if category != "nouns" and category != "names" \
                else word.split()
            clash = next((part for part in parts if part in keywords), None)
            if clash is not None:
                raise RuleModuleError(
                    f"{entry.source}: {word!r} cannot be one of the {category}: '{clash}' is a "
                    "word of the LSNL grammar itself")


class LsnlParser:
    """The LALR parser for one lexicon. Build once, parse many sentences."""

    def __init__(self, lexicon: Lexicon) -> None:
        self.lexicon = lexicon
        self.postlex = LexiconPostlex(lexicon)

    @cached_property
    def lark(self) -> Lark:
        """The lark LALR parser; its tables are cached in the user's own cache folder."""
        grammar = grammar_text()
        return Lark(grammar, parser="lalr", lexer="basic", postlex=self.postlex,
                    propagate_positions=True, maybe_placeholders=False,
                    cache=_cache_file(grammar))

    @cached_property
    def zh(self) -> ZhParser:
        """The Chinese LSNL over the same lexicon (rules/lexicon/zh/), built on first use."""
        from kejia.grammar.zh_parser import ZhParser

        return ZhParser(self.lexicon)

    def parse(self, text: str) -> Tree:
        """Parse a text of one or more sentences; raise LsnlSyntaxError with a caret."""
        if len(text) > MAX_TEXT:
            raise LsnlSyntaxError(f"the text is {len(text)} characters long; the limit is "
                                  f"{MAX_TEXT}: split it into sentences, one per line")
        if not text.strip():
            raise LsnlSyntaxError("the text is empty: type a sentence such as "
                                  "'The book is on the table.'")
        if language_of(text) == "zh":  # the Chinese LSNL, onto the same trees and DRS
            return self.zh.parse(text)
        try:
            return self.lark.parse(text)
        except UnknownWordError as error:
            raise error.with_context(text) from None
        except UnexpectedInput as error:
            raise self._explain(text, error) from None

    def next_words(self, text: str) -> set[str] | None:
        """The words the grammar lets come after `text` (None: `text` does not parse so far).

        For completion as the user types: after "Nothing may" a verb ("fall"), not "for".
        Words of several parts ("pick up") give their first part.
        """
        if language_of(text) == "zh":
            return self.zh.next_words(text)
        try:
            interactive = self.lark.parse_interactive(text)
            interactive.exhaust_lexer()
            accepted = interactive.accepts()
        except (UnexpectedInput, KejiaError):
            return None
        lexicon = self.lexicon
        by_terminal: dict[str, Iterable[str]] = {
            "VERB": lexicon.verbs, "PREP": lexicon.prepositions, "PRONOUN": lexicon.pronouns,
            "NUMBER": lexicon.numbers,
            "WORD": [*lexicon.nouns, *lexicon.plurals, *lexicon.adjectives, *lexicon.names]}
        words: set[str] = set()
        for name in accepted:
            if name in by_terminal:
                words |= {word.split()[0] for word in by_terminal[name]}
                continue
            try:
                pattern = self.lark.get_terminal(name).pattern
            except KeyError:
                continue
            if isinstance(pattern, PatternStr):  # a keyword: "the", "is", "don't"
                words.add(pattern.value.lower())
        return words

    def _explain(self, text: str, error: UnexpectedInput) -> LsnlSyntaxError:
        from kejia.grammar.mistakes import known_mistake

        context = _caret(text, error.token if isinstance(error, UnexpectedToken) else error)
        line, column = getattr(error, "line", 0) or 0, getattr(error, "column", 0) or 0
        if isinstance(error, UnexpectedCharacters):
            position = error.pos_in_stream or 0
            char = text[position] if position < len(text) else "?"
            shown = repr(char) if not char.isprintable() or char == " " else f"'{char}'"
            return LsnlSyntaxError(
                f"unexpected character {shown}", line=line, column=column, context=context,
                hint="a sentence holds only words, numbers and the signs . , ? ! '")
        assert isinstance(error, UnexpectedToken)
        token = error.token
        if token.type == "$END":
            line, column = _end_position(text)
            context = _caret(text, Token("$END", " ", line=line, column=column))
            found = ""
        else:
            found = f"unexpected '{token.value}'"
        expected = describe_expected(error.accepts or error.expected)
        reason = known_mistake(self, error) or found or "the sentence ends too soon"
        return LsnlSyntaxError(reason, line=line, column=column, context=context,
                               expected=expected)


def _cache_file(grammar: str) -> str | bool:
    """A cache path only this user can write (lark's cache is a pickle: never in shared /tmp)."""
    import hashlib
    import os
    from pathlib import Path

    import lark

    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "kejia"
    try:
        base.mkdir(mode=0o700, parents=True, exist_ok=True)
        if base.stat().st_uid != os.getuid() or base.stat().st_mode & 0o022:
            return False
    except OSError:
        return False
    digest = hashlib.sha256(f"{lark.__version__}\n{grammar}".encode()).hexdigest()[:16]
    return str(base / f"lsnl-{digest}.lark")


def _end_position(text: str) -> tuple[int, int]:
    lines = text.rstrip().splitlines() or [""]
    return len(lines), len(lines[-1]) + 1
