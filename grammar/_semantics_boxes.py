"""The state of building one sentence's DRS: its boxes, its referents, errors at a node.

Every construct of the semantics (``_semantics_referents``, ``_semantics_nouns``,
``_semantics_clauses``, ``_semantics_tasks`` and the questions in ``semantics``) builds
on `BoxBuilder`: it adds conditions to the innermost open box, opens sub-boxes for
``not``, ``nothing`` and ``if``, and introduces referents ``x1``, ``x2`` … in the order
the words name them.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field, replace
from typing import TypeVar

from lark import Token, Tree

from kejia.grammar.drs import Atom, Box, Condition, Negation, Referent
from kejia.grammar.errors import KindMismatchError, SemanticError, caret
from kejia.grammar.language import is_cjk, language_of
from kejia.grammar.lexicon import Lexicon
from kejia.grammar.messages import messages

_E = TypeVar("_E", bound=SemanticError)
MAX_REFERENTS = 60  # and a sentence must not make thousands of them by coordination
# What a sentence method returns: the mood, the kind and the referent asked for (questions).
Sentence = tuple[str, str, str | None]


@dataclass
class Info:
    """What the builder knows of a referent, for anaphora and attachment."""

    name: str
    head: str | None
    person: bool = False
    core: bool = False
    term: bool = False
    adjectives: frozenset[str] = frozenset()
    of: str | None = None
    accessible: bool = True  # False under 'not'/'nothing' (DRT accessibility)
    gender: str | None = None


@dataclass
class Scope:
    """One box being built: its referents and conditions so far."""

    referents: list[Referent] = field(default_factory=list)
    conditions: list[Condition] = field(default_factory=list)

    def box(self) -> Box:
        """The finished box."""
        return Box(tuple(self.referents), tuple(self.conditions))


@dataclass
class Mention:
    """The referents one noun phrase denotes (several for "two cans")."""

    names: list[str]
    negative: bool = False  # "nothing", "no can"
    trailing: list[Token] = field(default_factory=list)
    definite: bool = True  # "the can", "Jim" (not "a can", "two cans": those are new)


class BoxBuilder:
    """The boxes and referents of one sentence while its DRS is built."""

    def __init__(self, lexicon: Lexicon, text: str, tree: Tree) -> None:
        self.lexicon = lexicon
        self.text = text
        self.tree = tree
        self.infos: dict[str, Info] = {}
        self.order: list[str] = []
        self.scopes: list[Scope] = [Scope()]
        self.referent_index: dict[str, Referent] = {}
        self.new: list[str] = []
        self.clause_start = 0  # referents from here on belong to the clause being built
        self.groups: list[list[str]] = []  # things named together: "two cans", "X and Y"
        self.siblings: set[str] = set()  # conjuncts a definite must not resolve to
        self.indefinites: dict[str, list[str]] = {}  # head noun → its indefinite referents
        self.previous_theme: tuple[str, ...] = ()  # the theme of the task before
        self.sent_to: str | None = None  # where the last "go to P" task sent the robot
        self.last_wanted: tuple[tuple[str, ...], tuple[str, ...]] | None = None  # goals, theme
        self.universals: dict[str, Tree | Token] = {}  # "every cup": its referent → phrase
        self.mood = "command" if tree.data == "commands" else "other"

    # --- boxes ------------------------------------------------------------------------
    @property
    def scope(self) -> Scope:
        """The scope being built: the innermost open box."""
        return self.scopes[-1]

    @contextmanager
    def sub_box(self, negated: bool = True) -> Iterator[Scope]:
        """Collect what is built inside into a new box (for not / nothing / if).

        Referents introduced under a negation are not accessible to later pronouns.
        """
        self.scopes.append(Scope())
        first = len(self.order)
        try:
            yield self.scope
        finally:
            self.scopes.pop()
            if negated:
                for name in self.order[first:]:
                    self.infos[name].accessible = False

    @contextmanager
    def negation(self, negated: bool) -> Iterator[None]:
        """Build inside ``not`` when `negated` (the box becomes a Negation), else in place."""
        if not negated:
            yield
            return
        with self.sub_box() as inner:
            yield
        self.add(Negation(inner.box()))

    def add(self, condition: Condition) -> None:
        """Add a condition to the box being built."""
        self.scope.conditions.append(condition)

    def relate(self, prep: str, subjects: list[str], targets: list[str], claim: bool) -> None:
        """``prep(subject, target)`` for each pair, e.g. on(can, table)."""
        source = self.lexicon.prepositions[prep].source
        for subject in subjects:
            for target in targets:
                self.add(Atom("relation", prep, (subject, target), source, claim))

    def new_referent(self, phrase: str, head: str | None, definite: bool = False,
                     **info: object) -> str:
        """Introduce a fresh referent ``xN`` in the current box; return its name."""
        if len(self.order) >= MAX_REFERENTS:
            raise self.fail(self.tree, "too_many_referents", count=MAX_REFERENTS)
        name = f"x{len(self.order) + 1}"
        referent = Referent(name, phrase, definite)
        self.scope.referents.append(referent)
        self.referent_index[name] = referent
        self.infos[name] = Info(name, head, **info)  # type: ignore[arg-type]
        self.order.append(name)
        return name

    def make_universal(self, name: str, node: Tree | Token) -> None:
        """Mark a referent as meaning each thing it describes ("every cup"), at `node`."""
        referent = self.referent_index[name]
        # "every red cup" → "red cup": what each of them is, as messages name it
        words = referent.phrase.split()
        while len(words) > 1 and words[0].lower() in ("every", "each", "all", "the", "of"):
            words = words[1:]
        universal = replace(referent, phrase=" ".join(words), universal=True)
        self.referent_index[name] = universal
        for scope in self.scopes:
            scope.referents = [universal if r.name == name else r for r in scope.referents]
        self.universals[name] = node

    # --- errors and words -------------------------------------------------------------
    def fail(self, node: Tree | Token, key: str, **fields: object) -> SemanticError:
        """The refusal `key` (rules/replies/semantics.*.yaml) at the node, with a caret.

        The message is in the sentence's language, its fields in the user's words.
        """
        return self.error(SemanticError, node, key, **fields)

    def mismatch(self, node: Tree | Token, key: str, **fields: object) -> KindMismatchError:
        """As `fail`, for a role filled by the wrong kind of thing ("find the waving")."""
        return self.error(KindMismatchError, node, key, **fields)

    def error(self, kind: type[_E], node: Tree | Token, key: str, **fields: object) -> _E:
        """The error `kind` with the message `key` at the node."""
        message, hint = self.say(node, key, **fields)
        line, column, width = position(node)
        error = kind(message, line=line, column=column, hint=hint, width=width,
                     context=caret(self.text, line, column, width))
        error.key = key
        return error

    def language(self) -> str:
        """The language of the sentence: the messages it gets are in it."""
        return language_of(self.text)

    def say(self, node: Tree | Token, key: str, **fields: object) -> tuple[str, str]:
        """The message `key` and its hint in the sentence's language, quoting its words."""
        language = self.language()
        if language == "zh":
            fields = {name: self.in_their_words(node, value) for name, value in fields.items()}
        return messages(language).say(key, **fields)

    def word(self, key: str, **fields: object) -> str:
        """A fixed word of the messages (``named_it``: it / 它) in the sentence's language."""
        return messages(self.language()).word(key, **fields)

    def in_their_words(self, node: Tree | Token, value: object) -> object:
        """A message's field `value` as the user said it (a Chinese sentence: in Chinese).

        A Chinese sentence comes as the English grammar's tree whose tokens are English
        lexicon words at the Chinese words' positions (grammar/zh_semantics.py): a field
        that is such a word ('fetch', 'red can') is said by the Chinese words of the
        sentence at that place (拿, 红罐子), else by the Chinese lexicon's word for it;
        'the', 'a' are left out. A value with no Chinese for one of its words stays as
        it is (English), as does one with Chinese in it already.
        """
        if not isinstance(value, str) or not value or any(is_cjk(char) for char in value):
            return value
        said = self._chinese_words(node)
        whole = said.get(value.lower())
        if whole is not None:
            return whole
        words = [w for w in value.lower().split() if w not in _LEFT_OUT]
        chinese = [said.get(w) for w in words]
        if not words or any(c is None for c in chinese):
            return value
        return "".join(c for c in chinese if c is not None)

    def left_out_at(self, token: Token) -> Token | None:
        """The word a word left out of a Chinese sentence stands at (拿给我: 'it' at 拿)."""
        if token.start_pos is None:
            return None
        return next((other for other in self.tree.scan_values(lambda v: isinstance(v, Token))
                     if other.start_pos == token.start_pos and other.end_pos == token.end_pos
                     and other.value != token.value
                     and str(other.value).lower() not in _LEFT_OUT), None)

    def _chinese_words(self, node: Tree | Token) -> dict[str, str]:
        """English lexicon word → its Chinese: the sentence's own first (`node`'s before all)."""
        table = dict(_zh_table(self.lexicon))
        tokens = list(self.tree.scan_values(lambda v: isinstance(v, Token)))
        if isinstance(node, Token):
            tokens.append(node)  # the node's own words win
        elif isinstance(node, Tree):
            tokens.extend(node.scan_values(lambda v: isinstance(v, Token)))
        spans: dict[tuple[int, int], set[str]] = {}
        for token in tokens:
            if token.start_pos is not None and token.end_pos is not None \
                    and str(token.value).lower() not in _LEFT_OUT:  # 按钮: 'the button'
                spans.setdefault((token.start_pos, token.end_pos), set()).add(
                    str(token.value).lower())
        for token in tokens:
            start, end = token.start_pos, token.end_pos
            if start is None or end is None or len(spans.get((start, end), ())) > 1:
                continue  # 拿给我: 'it' is left out, at 拿; 拿 is not its word
            surface = "".join(self.text[start:end].split())
            english = str(token.value).lower()
            if surface and surface != english and any(is_cjk(char) for char in surface):
                table[english] = surface
        return table

    def words_of(self, node: Tree | Token) -> str:
        """The words of the sentence a node covers, with spacing normalised."""
        if isinstance(node, Token):
            return str(node.value)
        meta = node.meta
        if getattr(meta, "empty", True):
            return ""
        return " ".join(self.text[meta.start_pos:meta.end_pos].split())


_LEFT_OUT = frozenset({"the", "a", "an"})  # English words a Chinese phrase has no word for
_ZH_TABLES: dict[int, tuple[Lexicon, dict[str, str]]] = {}


def _zh_table(lexicon: Lexicon) -> dict[str, str]:
    """English lexicon word → the first Chinese word for it (rules/lexicon/zh/), per lexicon."""
    kept = _ZH_TABLES.get(id(lexicon))
    if kept is None or kept[0] is not lexicon:
        from kejia.grammar.zh_lexicon import read_zh_lexicon

        table: dict[str, str] = {}
        for surface, word in read_zh_lexicon(lexicon).words.items():
            table.setdefault(word.english.lower(), surface)
        _ZH_TABLES.clear()
        kept = _ZH_TABLES[id(lexicon)] = (lexicon, table)
    return kept[1]


def as_token(node: Tree | Token) -> Token:
    """A parse-tree child the grammar guarantees to be a token."""
    assert isinstance(node, Token), node
    return node


def as_tree(node: Tree | Token) -> Tree:
    """A parse-tree child the grammar guarantees to be a subtree."""
    assert isinstance(node, Tree), node
    return node


def tokens_of(nodes: list, strict: bool = True) -> list[Token]:
    """The token children (all of them must be tokens unless `strict` is False)."""
    if strict:
        return [as_token(node) for node in nodes]
    return [node for node in nodes if isinstance(node, Token)]


def has_child(children: list, rule: str) -> bool:
    """Whether one of the children is a subtree of `rule` (e.g. ``negation``)."""
    return any(isinstance(c, Tree) and c.data == rule for c in children)


def position(node: Tree | Token) -> tuple[int, int, int]:
    """Line, column and width of a node in the text (zeros when it covers nothing)."""
    if isinstance(node, Token):  # the characters it spans (a Chinese word's, for zh)
        start, end = node.column, node.end_column
        spans = start is not None and end is not None and node.end_line == node.line
        width = end - start if spans and end and start else len(str(node.value))
        return node.line or 0, node.column or 0, width
    meta = node.meta
    if getattr(meta, "empty", True):
        return 0, 0, 0
    width = meta.end_column - meta.column if meta.end_line == meta.line else 1
    return meta.line, meta.column, width
