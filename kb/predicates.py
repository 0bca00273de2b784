"""The world model's predicates: the Python ↔ ASP interface, declared once with clorm.

Nowhere else does Python spell these predicate names. Sorts (``can(c1)``) and
attributes (``red(c1)``) come from the world file's words and are simple predicates.
"""

from __future__ import annotations

import functools
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any, TypeVar, cast

import clingo
from clorm import (
    BaseField,
    ConstantField,
    ConstantStr,
    IntegerField,
    Predicate,
    Raw,
    RawField,
    unify,
)


@functools.lru_cache(maxsize=65536)
def _constant(name: str) -> clingo.Symbol:
    # A symbol costs a call into clingo; a world names each thing and place many times.
    return clingo.Function(name)


class Constant(BaseField):  # type: ignore[misc]
    """clorm's ConstantField, with each constant's symbol made once.

    A world of a thousand things makes some 3,000 facts, each naming a thing and a place
    or a sort: their constants repeat, and a symbol costs a call into clingo.
    """

    @staticmethod
    def pytocl(v: Any) -> clingo.Symbol:  # noqa: D102 (clorm's converter, as ConstantField's)
        if isinstance(v, str) and not v.startswith("-"):
            return _constant(v)
        return cast(clingo.Symbol, ConstantField.pytocl(v))  # its errors, its negation

    @staticmethod
    def cltopy(symbol: clingo.Symbol) -> Any:  # noqa: D102
        return ConstantField.cltopy(cast(Any, symbol))


class Room(Predicate):
    """``room(R)``: a room of the home."""

    name = Constant

    class Meta:
        name = "room"


class Door(Predicate):
    """``door(D)``: a door; whether it is open is the fluent ``open(D)``."""

    name = Constant

    class Meta:
        name = "door"


class Connects(Predicate):
    """``connects(D,A,B)``: door D leads from room A to room B (both directions are facts)."""

    door = Constant
    source = Constant
    target = Constant

    class Meta:
        name = "connects"


class Located(Predicate):
    """``located(X,R)``: a thing that never moves (furniture, a board's ends) stands in R."""

    thing = Constant
    room = Constant

    class Meta:
        name = "located"


class Beside(Predicate):
    """``beside(F,G)``: furniture F is reached from G's place (a board lying on the table)."""

    thing = Constant
    other = Constant

    class Meta:
        name = "beside"


class Surface(Predicate):
    """``surface(S)``: objects can be put on S."""

    name = Constant

    class Meta:
        name = "surface"


class Container(Predicate):
    """``container(C)``: objects can be put in C."""

    name = Constant

    class Meta:
        name = "container"


class Portable(Predicate):
    """``object(O)``: a thing the robot may move."""

    name = Constant

    class Meta:
        name = "object"


class Person(Predicate):
    """``person(P)``: someone things can be handed to (the user is one)."""

    name = Constant

    class Meta:
        name = "person"


class Stated(Predicate):
    """``stated(P,gesture)``: the world says the person's gesture (pose, gender).

    What it does not state is unknown, and a description by it fits (open world).
    """

    person = Constant
    key = Constant

    class Meta:
        name = "stated"


class Speaker(Predicate):
    """``speaker(user)``: the person who speaks ("me"); no "person" of a description."""

    name = Constant

    class Meta:
        name = "speaker"


class Size(Predicate):
    """``size(O,S)``: small things can be picked up (the paper's size(A, small))."""

    thing = Constant
    size = Constant

    class Meta:
        name = "size"


class Measure(Predicate):
    """``measure(O,A,N)``: a thing's measured attribute, a whole number.

    A world's optional object keys ``weight`` (grams), ``volume`` (millilitres), ``width``
    (millimetres) and ``position`` (millimetres from the left end of what it stands on):
    what the superlatives rank by ("the heaviest", "the left most").
    """

    thing = Constant
    attribute = Constant
    value = IntegerField

    class Meta:
        name = "measure"


class EndOf(Predicate):
    """``endof(E,B)``: E is an end of board B (the substrate's built-in identifier)."""

    end = Constant
    board = Constant

    class Meta:
        name = "endof"


class Belongs(Predicate):
    """``belongs(O,F)``: object O's place is the furniture F ("put each thing where it belongs")."""

    thing = Constant
    place = Constant

    class Meta:
        name = "belongs"


class Hands(Predicate):
    """``hands(N)``: how many things the robot can hold at once."""

    count = IntegerField

    class Meta:
        name = "hands"


class Holds(Predicate):
    """``holds(F,T)``: fluent F holds at time T; the world file gives time 0."""

    fluent = RawField
    time = IntegerField

    class Meta:
        name = "holds"


class Occurs(Predicate):
    """``occurs(A,T)``: the plan does action A at step T."""

    action: Raw
    time: int

    class Meta:
        name = "occurs"


class Reach(Predicate):
    """``reach(F)``: the relaxed model's fluent F could ever hold (no effect undone)."""

    fluent: Raw

    class Meta:
        name = "reach"


class Forbids(Predicate):
    """``kejia_forbids(I,A)``: the prohibition of the I-th sentence (``p0``…) rules out A."""

    sentence: ConstantStr
    action: Raw

    class Meta:
        name = "kejia_forbids"


class Candidate(Predicate):
    """``kejia_candidate(R,X)``: world thing X fits the description of referent R."""

    referent: ConstantStr
    thing: Raw

    class Meta:
        name = "kejia_candidate"


class Answer(Predicate):
    """``answer(X)``: X answers the question asked (a question's rules derive it)."""

    value: Raw

    class Meta:
        name = "answer"


@dataclass(frozen=True, order=True)
class Sort:
    """``name(thing)``: a sort or attribute from the world file (``can(c1)``, ``red(c1)``).

    Not a clorm predicate: its name is a word of the world file (every thing's id is a
    sort of its own, ``cup1(cup1)``), and clorm generates a class per predicate name with
    exec, about a millisecond each, a second for a world of 1,000 things. A world keeps
    these facts as (name, thing) pairs (World.unary) beside its FactBase.
    """

    name: str
    thing: str

    def __str__(self) -> str:
        return f"{self.name}({self.thing})"

    @property
    def symbol(self) -> clingo.Symbol:
        """The fact as a clingo symbol."""
        return clingo.Function(self.name, [clingo.Function(self.thing)])


def sort(name: str, thing: str) -> Sort:
    """``name(thing)``: a sort or attribute from the world file (``can(c1)``, ``red(c1)``)."""
    return Sort(name, thing)


def fluent(name: str, *args: str) -> clingo.Symbol:
    """A fluent term such as ``on(can1,table1)``."""
    return clingo.Function(name, [_constant(a) for a in args])


P = TypeVar("P", bound=Predicate)


def instances(cls: type[P], symbols: Iterable[clingo.Symbol]) -> list[P]:
    """The symbols that are facts of predicate `cls`, as its instances.

    The name and arity are matched first, in clingo: unifying a whole model with clorm
    costs about a millisecond per thousand atoms, most of which are of other predicates.
    """
    name, arity = cls.meta.name, cls.meta.arity
    return list(unify([cls], [s for s in symbols if s.match(name, arity)]).query(cls).all())
