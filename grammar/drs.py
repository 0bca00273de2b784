"""Discourse Representation Structures, as KeJia's semantic analysis builds them.

A DRS is a box: discourse referents and conditions over them. Conditions are
lexical (they name lexicon words); sub-boxes hold what ``not``, ``nothing`` and
``if`` scope over. The rule engine interprets the words through the lexicon's
interpretation rules and the transformation modules.

All types are small immutable values; ``to_json`` gives the ``--json`` form.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

Mood = Literal["assertion", "command", "conditional", "question"]

# Atom kinds: what a condition's word is, in the lexicon.
#   noun, name, adjective: a restriction of one referent (book(x1))
#   pronoun: a referent that is a fixed term (me → user)
#   of: a relational noun's argument (end(x2) of board(x3))
#   relation: a preposition between two referents (on(x1,x2))
#   distinct: "other" (x4 differs from x2); ordered: the members of "two cans"
#   about, count: terms to talk about ("something about yourself", "how many ...")
#   belongs: a thing and the place the world gives it ("where it belongs": belongs(x1,x2))
AtomKind = Literal["noun", "name", "adjective", "pronoun", "of", "relation", "distinct",
                   "ordered", "about", "count", "belongs"]


@dataclass(frozen=True)
class Referent:
    """A discourse referent; `phrase` is the words that introduced it, for messages."""

    name: str
    phrase: str
    definite: bool = False  # "the can", "Jim": one thing the hearer can tell apart
    universal: bool = False  # "every cup", "all the cans", "everything": each of them


@dataclass(frozen=True)
class Atom:
    """A condition ``word(args)``; `claim` marks what the sentence asserts (not describes)."""

    kind: AtomKind
    word: str
    args: tuple[str, ...]
    source: str = ""
    claim: bool = False
    extra: str = ""

    def __str__(self) -> str:
        text = f"{self.word}({','.join(self.args)})"
        return f"{self.kind}:{text}" if self.kind in ("of", "distinct", "ordered") else text


@dataclass(frozen=True)
class Task:
    """An imperative: the verb sense and the referents that fill its roles."""

    verb: str
    sense: int
    roles: tuple[tuple[str, tuple[str, ...]], ...]
    source: str
    negated: bool = False
    phrase: str = ""

    def role(self, name: str) -> tuple[str, ...]:
        """The referents filling role `name` (several for "two cans" or "X and Y")."""
        return dict(self.roles).get(name, ())

    def __str__(self) -> str:
        roles = " ".join(f"{role}={'+'.join(refs)}" for role, refs in self.roles)
        return f"{'NOT ' if self.negated else ''}{self.verb}[{roles}]"


@dataclass(frozen=True)
class Happening:
    """A verb of happening about a subject: "an object will fall"."""

    verb: str
    sense: int
    subject: str
    source: str

    def __str__(self) -> str:
        return f"{self.verb}({self.subject})"


@dataclass(frozen=True)
class Negation:
    """``not`` or ``nothing``: the sub-box does not hold (negation as failure)."""

    box: Box

    def __str__(self) -> str:
        return f"NOT {self.box}"


@dataclass(frozen=True)
class Implication:
    """``if``: when the antecedent box holds, so does the consequent box."""

    antecedent: Box
    consequent: Box

    def __str__(self) -> str:
        return f"{self.antecedent} => {self.consequent}"


Condition = Atom | Task | Happening | Negation | Implication


@dataclass(frozen=True)
class Box:
    """Referents introduced here and the conditions that hold of them."""

    referents: tuple[Referent, ...] = ()
    conditions: tuple[Condition, ...] = ()

    def __str__(self) -> str:
        refs = " ".join(r.name for r in self.referents)
        return f"[{refs} | {', '.join(str(c) for c in self.conditions)}]"


@dataclass(frozen=True)
class DRS:
    """The meaning of one sentence."""

    text: str
    mood: Mood
    kind: str
    box: Box
    line: int = 1
    column: int = 1
    questioned: str | None = None
    new: tuple[str, ...] = ()
    referents: dict[str, Referent] = field(default_factory=dict, compare=False)

    @property
    def shape(self) -> str:
        """The sentence's shape, as transformation modules match it: ``command/task``."""
        return f"{self.mood}/{self.kind}"

    def to_json(self) -> dict[str, Any]:
        """The DRS as plain data (``kejia parse --json``)."""
        return {"sentence": self.text, "mood": self.mood, "shape": self.shape,
                "questioned": self.questioned, "new": list(self.new), "box": _box_json(self.box)}


def _box_json(box: Box) -> dict[str, Any]:
    return {"referents": [{"name": r.name, "phrase": r.phrase, "definite": r.definite,
                           **({"universal": True} if r.universal else {})}
                          for r in box.referents],
            "conditions": [_condition_json(c) for c in box.conditions]}


def _condition_json(condition: Condition) -> dict[str, Any]:
    if isinstance(condition, Atom):
        data: dict[str, Any] = {"type": "atom", "kind": condition.kind, "word": condition.word,
                                "args": list(condition.args), "source": condition.source}
        if condition.claim:
            data["claim"] = True
        return data
    if isinstance(condition, Task):
        return {"type": "task", "verb": condition.verb, "sense": condition.sense,
                "negated": condition.negated, "source": condition.source,
                "roles": {role: list(refs) for role, refs in condition.roles}}
    if isinstance(condition, Happening):
        return {"type": "happening", "verb": condition.verb, "subject": condition.subject,
                "source": condition.source}
    if isinstance(condition, Negation):
        return {"type": "not", "box": _box_json(condition.box)}
    return {"type": "if", "antecedent": _box_json(condition.antecedent),
            "consequent": _box_json(condition.consequent)}


def linked(start: set[str], links: list[set[str]]) -> set[str]:
    """The referents of `start` and those joined to them through `links`, transitively."""
    reached = set(start)
    changed = True
    while changed:
        changed = False
        for link in links:
            if link & reached and not link <= reached:
                reached |= link
                changed = True
    return reached
