"""The state of building one sentence's DRS: its boxes, its referents, errors at a node.

Every construct of the semantics (``_semantics_referents``, ``_semantics_nouns``,
``_semantics_clauses``, ``_semantics_tasks`` and the questions in ``semantics``) builds
on `BoxBuilder`: it adds conditions to the innermost open box, opens sub-boxes for
``not``, ``nothing`` and ``if``, and introduces referents ``x1``, ``x2`` … in the order
the words name them.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field, replace

from lark import Token, Tree

from kejia.grammar.drs import Atom, Box, Condition, Negation, Referent
from kejia.grammar.errors import SemanticError, caret
from kejia.grammar.language import is_cjk
from kejia.grammar.lexicon import Lexicon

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
            raise self.fail(self.tree, f"this sentence names more than {MAX_REFERENTS} things",
                            "split it into several sentences")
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
    def fail(self, node: Tree | Token, message: str, hint: str = "") -> SemanticError:
        """A semantic error at the node, with its source line and a caret under its words."""
        line, column, width = position(node)
        return SemanticError(self.in_their_words(node, message), line=line, column=column,
                             hint=self.in_their_words(node, hint), width=width,
                             context=caret(self.text, line, column, width))

    def in_their_words(self, node: Tree | Token, message: str) -> str:
        """`message` quoting the words of `node` as the user wrote them.

        A Chinese sentence comes as the English grammar's tree whose tokens are English
        lexicon words at the Chinese words' positions (grammar/zh_semantics.py): a message
        that quotes such a word ('fetch', 'it') quotes 拿, 它 instead (only a word quoted
        alone: a hint's English phrase, 'red can' to add to the lexicon, stays English).
        """
        if isinstance(node, Token):
            start, end, english = node.start_pos, node.end_pos, str(node.value)
        elif not getattr(node.meta, "empty", True):
            start, end = node.meta.start_pos, node.meta.end_pos
            english = " ".join(str(t.value) for t in node.scan_values(
                lambda v: isinstance(v, Token)))
        else:
            return message
        if start is None or end is None or not english:
            return message
        surface = "".join(self.text[start:end].split())
        if surface == english or not any(is_cjk(char) for char in surface):
            return message
        if isinstance(node, Token) and any(  # 拿给我: 'it' is left out, at 拿; not its word
                other.start_pos == start and other.end_pos == end and other.value != english
                for other in self.tree.scan_values(lambda v: isinstance(v, Token))):
            return message
        quoted = re.compile(rf"'{re.escape(english)}'")
        return quoted.sub(lambda _: f"'{surface}'", message)

    def words_of(self, node: Tree | Token) -> str:
        """The words of the sentence a node covers, with spacing normalised."""
        if isinstance(node, Token):
            return str(node.value)
        meta = node.meta
        if getattr(meta, "empty", True):
            return ""
        return " ".join(self.text[meta.start_pos:meta.end_pos].split())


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
