"""The world model: a home described in a YAML world file (schema 1), as ASP facts.

    schema: 1
    rooms: [living_room, dining_room, kitchen]
    doors:
      - {between: [living_room, dining_room]}
      - {id: kitchen_door, between: [dining_room, kitchen], closed: true}
    robot: {at: living_room, hands: 2}      # at a room or a piece of furniture
    user: {at: living_room}                 # the person who speaks: "me"
    people: [{id: jim, at: living_room}]     # without 'at': whereabouts unknown; at a room
                                             # (its middle) or a piece of furniture; also
                                             # gender, pose, gesture (female, sitting, waving)
    furniture:
      - {id: table1, sort: table, at: dining_room}
      - {id: board1, sort: board, at: table1,   # at a room, or beside furniture listed before
         ends: [{id: end1, sticking_out: true}, {id: end2}]}
    objects:
      - {id: can1, sort: can, color: red, size: small, on: table1}   # or in: C, at: ROOM
      # also: category: drink (a second sort), container: true (things can be put in it);
      # weight (g), volume (ml), width (mm), position (mm from the left of its place):
      # whole numbers, measure(can1,weight,350), what "the heaviest", "the left most" rank by;
      # furniture with surface: false is a place to be at, not to put things on (a door, a bed)
      # belongs: F (optional, a piece of furniture): where it is put back, belongs(can1,F)
    facts: |                                # extra ASP facts, checked: ground facts only
      heavy(can1).

The places of the grid are the rooms, the furniture and a board's ends: the robot goes to
one, and reaches what is on, in or at it (furniture ``at`` other furniture shares its place).

Every thing also has its id as a sort (``kitchen_door(kitchen_door)``, as ``jim(jim)``),
so "the kitchen door" finds the door with that id.

A bad file (unknown room, an object in two places, a duplicate id, a YAML error)
is a WorldError naming file:line.
"""

from __future__ import annotations

import bisect
import re
from collections.abc import Sequence
from collections.abc import Set as AbstractSet
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, cast

import clingo
from clingo.ast import AST, ASTType
from clorm import FactBase, Predicate

from kejia.grammar._yaml import Checker, LineDict, load_yaml_file
from kejia.grammar.errors import KejiaError
from kejia.kb import facts
from kejia.kb.predicates import (
    Belongs,
    Beside,
    Connects,
    Container,
    Door,
    EndOf,
    Hands,
    Holds,
    Located,
    Measure,
    Person,
    Portable,
    Room,
    Size,
    Sort,
    Speaker,
    Stated,
    Surface,
    fluent,
    sort,
)
from kejia.transform._ast import AspSyntaxError, parse_statements, walk

_ID = re.compile(r"[a-z][a-z0-9_]*\Z")
WORLDS = Path(__file__).resolve().parent / "worlds"  # built-in worlds, package data of kejia.kb

MEASURES = ("weight", "volume", "width", "position")  # optional, whole numbers: measure/3

_KEYS = {
    "world": ("schema", "rooms", "doors", "robot", "user", "people", "furniture", "objects",
              "facts"),
    "door": ("id", "between", "closed"),
    "robot": ("at", "hands"),
    "user": ("at",),
    "person": ("id", "sort", "at", "gender", "pose", "gesture"),
    "furniture": ("id", "sort", "at", "container", "ends", "surface"),
    "end": ("id", "sticking_out"),
    "object": ("id", "sort", "category", "color", "size", "on", "in", "at", "container",
               "belongs", *MEASURES),
}
_REQUIRED = {"world": ("rooms", "robot", "user"), "door": ("between",), "robot": ("at",),
             "user": ("at",), "person": ("id",), "furniture": ("id", "at"), "end": ("id",),
             "object": ("id",)}
# What a required key is for, said when it is missing.
_HINTS = {
    "rooms": "the rooms of the world, e.g. rooms: [kitchen, living_room]",
    "robot": "where the robot starts, e.g. robot: {at: kitchen}",
    "user": "where the person who gives the commands is (the 'me' of \"Bring me the "
            "cup.\"), e.g. user: {at: living_room}",
    "at": "where it is, e.g. at: kitchen",
    "between": "the two rooms the door joins, e.g. between: [kitchen, hall]",
    "id": "its name in sentences and plans, e.g. id: red_cup",
}
_NAMED = {"world": "a world file", "door": "a door", "robot": "'robot'", "user": "'user'",
          "person": "a person", "furniture": "a piece of furniture", "end": "an end",
          "object": "an object"}


class WorldError(KejiaError):
    """A world file that cannot be used; the message names file:line."""


@dataclass
class World:
    """A loaded world: its facts, and what the file named, for messages and `world show`.

    `facts` holds the facts of the predicates of kb/predicates.py; the sorts and attributes
    of the file's words (``cup(cup1)``, ``red(cup1)``, ``cup1(cup1)``) are the pairs of
    `unary` (which also names every other one-argument fact, ``door(d1)``), rendered with
    the facts by asp() and asp_of(): no clorm class per word (see predicates.Sort).
    """

    source: str
    facts: FactBase
    rooms: list[str] = field(default_factory=list)
    things: dict[str, str] = field(default_factory=dict)  # id → what it is
    unary: set[tuple[str, str]] = field(default_factory=set)  # (predicate, id): red(can1)
    lines: dict[str, int] = field(default_factory=dict)  # id → line in the world file
    located: dict[str, str] = field(default_factory=dict)  # furniture, ends → room
    unplaced: set[str] = field(default_factory=set)  # people of unknown whereabouts

    def has(self, predicate: str, thing: str) -> bool:
        """Whether ``predicate(thing)`` is a fact of the world (``red(can1)``)."""
        return (predicate, thing) in self.unary
    data: dict[str, Any] = field(default_factory=dict)
    extra: tuple[str, ...] = ()  # the file's own 'facts:', checked
    _asp: str = field(default="", repr=False)
    # The facts by predicate, each block sorted with its lines: asp()'s text, kept so a
    # relocated world re-sorts only the thing moved (a request relocates several times).
    _blocks: tuple[_Block, ...] = field(default=(), repr=False)

    def placement(self, thing: str, place: str) -> tuple[str, str]:
        """How `thing` would stand at `place`: (on|in|at, target)."""
        if self.things.get(thing) == "person" or place in self.rooms:
            return "at", place
        return ("in" if self.has("container", place) else "on"), place

    def whereabouts(self, thing: str) -> tuple[str, str] | None:
        """Where `thing` is at time 0: (on|in|at, place), or None when nobody knows."""
        for fact in self.facts:
            if isinstance(fact, Holds) and fact.time == 0:
                symbol = cast(clingo.Symbol, fact.fluent)
                if symbol.name in ("at", "on", "in") and str(symbol.arguments[0]) == thing:
                    return symbol.name, str(symbol.arguments[1])
        return None

    def room_of(self, place: str) -> str | None:
        """The room a room, a piece of furniture or a board's end is in."""
        return place if place in self.rooms else self.located.get(place)

    def relocated(self, thing: str, place: str) -> World:
        """This world with `thing` at `place` at time 0: on/in furniture, or at a room.

        A person stands at the place (a room, a beacon, a piece of furniture). What a
        command says ("the sprite from the side table") overrides where the world file
        put things.
        """
        relation, target = self.placement(thing, place)
        placed = Holds(fluent=fluent(relation, thing, target), time=0)
        holds = next((b for b in self._blocks if b.kind == _HOLDS), None)
        if holds is None:  # not rendered yet: read each fact
            def placing(fact: Predicate) -> bool:
                if not isinstance(fact, Holds) or fact.time != 0:
                    return False
                symbol = cast(clingo.Symbol, fact.fluent)
                return symbol.name in ("at", "on", "in") and str(symbol.arguments[0]) == thing

            facts = FactBase([*(f for f in self.facts if not placing(f)), placed])
            return replace(self, facts=facts, unplaced=self.unplaced - {thing}, _asp="",
                           _blocks=())
        # The sorted lines say where the thing is ("holds(on(can1,table1),0)."), so only
        # the facts of that thing are touched, not every fact of the world.
        prefixes = tuple(f"holds({r}({thing}," for r in ("at", "on", "in"))
        leaving = [i for i, line in enumerate(holds.lines)
                   if line.startswith(prefixes) and line.endswith("),0).\n")]
        facts = self.facts.copy()
        for i in leaving:
            if (fact := holds.facts[i]) is not None:  # holds/2 has no sorts: always a fact
                facts.discard(fact)
        facts.add(placed)
        blocks = tuple(b.moved(leaving, placed) if b is holds else b for b in self._blocks)
        return replace(self, facts=facts, unplaced=self.unplaced - {thing}, _asp="",
                       _blocks=blocks)

    def with_someone(self, name: str, place: str) -> World:
        """This world with a new, unnamed person at `place` ("the person at the exit")."""
        facts = FactBase([*self.facts, Person(name=name)])
        world = replace(self, facts=facts, things={**self.things, name: "person"},
                        unary=self.unary | {("person", name), (name, name)}, _asp="",
                        _blocks=())
        return world.relocated(name, place)

    @staticmethod
    def new_object_facts(name: str, sorts: Sequence[str]) -> list[Predicate | Sort]:
        """The facts of a new small object: portable, its name and sorts as sorts, small.

        Its Sort facts are kept in `unary`, its others in `facts` (see `with_object`).
        """
        return [Portable(name=name), sort(name, name), Size(name, "small"),
                sort("small", name), *(sort(s, name) for s in sorts)]

    def with_object(self, name: str, sorts: tuple[str, ...], place: str) -> World:
        """This world with a new small object at `place` ("There is a red cup on the table.")."""
        made = World.new_object_facts(name, sorts)
        facts = FactBase([*self.facts, *(f for f in made if isinstance(f, Predicate))])
        unary = self.unary | {(f.name, f.thing) for f in made if isinstance(f, Sort)}
        world = replace(self, facts=facts, things={**self.things, name: "object"},
                        unary=unary, _asp="", _blocks=())
        return world.relocated(name, place)

    def placed(self, moves: Sequence[tuple[str, str, tuple[str, ...]]]) -> World:
        """This world with many (thing, place, sorts) moves made at once, in order.

        The same world as `with_object` (for a new thing with sorts) or `relocated`, one
        move after the other, but its facts are built once: a KB of a thousand taught
        moves costs a thousand facts, not a thousand copies of the world.
        """
        if not moves:
            return self
        things, unary = dict(self.things), set(self.unary)
        added: list[Predicate] = []
        final: dict[str, Holds] = {}
        view = replace(self, things=things, unary=unary)  # placement() sees the new things
        for thing, place, sorts in moves:
            if sorts and thing not in things:
                made = World.new_object_facts(thing, sorts)
                added += [f for f in made if isinstance(f, Predicate)]
                things[thing] = "object"
                unary |= {(f.name, f.thing) for f in made if isinstance(f, Sort)}
            relation, target = view.placement(thing, place)
            final.pop(thing, None)  # the last move of a thing is where it is
            final[thing] = Holds(fluent=fluent(relation, thing, target), time=0)
        kept = [f for f in self.facts if not _places(f, final)]
        return replace(self, facts=FactBase([*kept, *added, *final.values()]), things=things,
                       unary=unary, unplaced=self.unplaced - set(final), _asp="", _blocks=())

    def without_things(self, names: AbstractSet[str]) -> World:
        """This world without these things: their sorts, their facts, where they are.

        For new objects a sentence introduced (`with_object`, `placed`) and nothing else
        was placed on or in, the world as if the sentence had not been said ("Why?"
        answers without each sentence: making that world from the file again costs a
        replay of every taught move).
        """
        if not names:
            return self
        mentions = re.compile(r"\b(" + "|".join(map(re.escape, sorted(names))) + r")\b")
        if not self._blocks:
            self._blocks = _blocks(self.facts, self.unary)
        facts = self.facts.copy()
        for block in self._blocks:  # asp()'s lines, made once, say what each fact names
            for line, fact in zip(block.lines, block.facts, strict=True):
                if fact is not None and mentions.search(line):
                    facts.discard(fact)
        return replace(self, facts=facts,
                       things={k: v for k, v in self.things.items() if k not in names},
                       unary={(p, t) for p, t in self.unary if t not in names},
                       unplaced=self.unplaced - names, _asp="", _blocks=())

    def leaving_out(self, about: Sequence[str], names: AbstractSet[str]) -> World:
        """This world without the lines of asp() about one of `names`, as a world still.

        `about` is the thing each line of asp() is about (its first argument; of holds/2,
        its fluent's). No kept line may name a thing left out (planner/incremental.py's
        needed_world sees to that): then this is `without_things(names)`, made from the
        lines without a scan of each for every name. The sorts kept are still left out
        where no program names them (asp_for).
        """
        self.asp()  # its blocks, and `about` is of their lines
        blocks, at = [], 0
        for block in self._blocks:
            keep = [i for i in range(len(block.lines)) if about[at + i] not in names]
            at += len(block.lines)
            blocks.append(block if len(keep) == len(block.lines) else
                          _Block(block.kind, [block.facts[i] for i in keep],
                                 [block.lines[i] for i in keep]))
        extra = tuple(fact for fact, thing in zip(self.extra, about[at:], strict=True)
                      if thing not in names)
        facts = FactBase([f for block in blocks for f in block.facts if f is not None])
        return replace(self, facts=facts,
                       things={k: v for k, v in self.things.items() if k not in names},
                       unary={(p, t) for p, t in self.unary if t not in names},
                       unplaced=self.unplaced - names, extra=extra, _asp="",
                       _blocks=tuple(blocks))

    def without(self, fact: Predicate) -> World:
        """This world without one of its facts (to find the facts a contradiction needs)."""
        return replace(self, facts=FactBase([f for f in self.facts if f != fact]), _asp="",
                       _blocks=())

    def asp(self) -> str:
        """The facts as ASP text (sorted), e.g. for ``kejia world show``; made once.

        The text of clorm's ``asp_str(sorted=True)``: the facts by predicate (name,
        arity), each predicate's sorted, one a line.
        """
        if not self._asp:
            if not self._blocks:
                self._blocks = _blocks(self.facts, self.unary)
            self._asp = "".join(line for block in self._blocks for line in block.lines) \
                + "".join(f"{f}\n" for f in self.extra)
        return self._asp


    def asp_for(self, names: AbstractSet[str]) -> str:
        """asp()'s text without the sorts whose predicate is not among `names`.

        A program can read only the predicates it names: of a thousand things' sorts
        (``cup1(cup1)``, ``red(cup1)``), those no rule names need not be grounded. The
        facts of kb/predicates.py and the file's own facts are all kept.
        """
        if not self._blocks:
            self._blocks = _blocks(self.facts, self.unary)
        lines = [line for block in self._blocks
                 for line in (block.lines if block.kind[0] in names or None not in block.facts
                              else [t for t, f in zip(block.lines, block.facts, strict=True)
                                    if f is not None])]
        return "".join(lines) + "".join(f"{f}\n" for f in self.extra)

    def asp_of(self, signatures: AbstractSet[tuple[str, str]]) -> str:
        """The facts of these signatures as ASP text, and the file's own facts.

        A signature is ``("cup/1", "")``, or for holds/2 its fluent: ``("holds/2", "on/2")``
        (``"*"`` for every fluent). Reading a few from a large world costs a scan, not
        the text of every fact.
        """
        lines = [f"{f}.\n" for f in self.facts if signature(f) in signatures
                 or (isinstance(f, Holds) and ("holds/2", "*") in signatures)]
        shown = set(lines)  # a sort may say what a fact says (door(d1), person(jim))
        lines += sorted({line for p, t in self.unary if (f"{p}/1", "") in signatures
                         and (line := f"{p}({t}).\n") not in shown})
        return "".join(lines) + "".join(f"{f}\n" for f in self.extra)


def signature(fact: Predicate | Sort) -> tuple[str, str]:
    """A fact's predicate, or for holds/2 its fluent: ``("holds/2", "on/2")``."""
    if isinstance(fact, Sort):
        return (f"{fact.name}/1", "")
    meta = type(fact).meta
    name = f"{meta.name}/{meta.arity}"
    if isinstance(fact, Holds):
        symbol = cast(clingo.Symbol, fact.fluent)
        if symbol.type == clingo.SymbolType.Function:
            return (name, f"{symbol.name}/{len(symbol.arguments)}")
    return (name, "")


def _places(fact: Predicate, things: dict[str, Holds]) -> bool:
    """Whether `fact` says where one of `things` is at time 0."""
    if not isinstance(fact, Holds) or fact.time != 0:
        return False
    symbol = cast(clingo.Symbol, fact.fluent)
    return symbol.name in ("at", "on", "in") and bool(symbol.arguments) \
        and str(symbol.arguments[0]) in things
_HOLDS = ("holds", 2)


@dataclass(frozen=True)
class _Block:
    """The facts of one predicate (name, arity), sorted, and their lines of ASP text.

    A one-argument predicate's block has the sorts of that name too (``door/1``: the doors
    and the sort door), each fact once; `facts` then holds no fact where a sort is.
    """

    kind: tuple[str, int]
    facts: list[Predicate | None]
    lines: list[str]

    def moved(self, leaving: list[int], placed: Predicate) -> _Block:
        """The block without the facts at `leaving`, with `placed` where it sorts.

        Only for a block of facts alone (holds/2's): no sort sorts among them.
        """
        gone = set(leaving)
        facts = [f for i, f in enumerate(self.facts) if i not in gone and f is not None]
        lines = [line for i, line in enumerate(self.lines)
                 if i not in gone and self.facts[i] is not None]
        if placed not in facts:
            at = bisect.bisect_left(facts, placed)
            facts.insert(at, placed)
            lines.insert(at, f"{placed}.\n")
        return _Block(self.kind, list[Predicate | None](facts), lines)


def _blocks(facts: FactBase, unary: AbstractSet[tuple[str, str]]) -> tuple[_Block, ...]:
    """The facts and sorts by predicate (name, arity), in the order of clorm's sorted text.

    The facts of a predicate sorted as clorm sorts them; a block with sorts by its lines
    (for one constant argument, the same order).
    """
    kinds: dict[tuple[str, int], list[Predicate]] = {}
    for fact in facts:
        kinds.setdefault((fact.meta.name, fact.meta.arity), []).append(fact)
    words: dict[str, list[str]] = {}
    for name, thing in unary:
        words.setdefault(name, []).append(thing)
    keys = sorted(kinds.keys() | {(name, 1) for name in words})
    ordered = {key: sorted(kinds.get(key, [])) for key in keys}
    texts = iter(_texts([f for key in keys for f in ordered[key]]))
    blocks = []
    for key in keys:
        block: list[Predicate | None] = list(ordered[key])
        lines = [f"{next(texts)}.\n" for _ in block]
        if not block:  # sorts alone (most: each thing's id): no fact to merge with
            lines = sorted(f"{key[0]}({t}).\n" for t in words[key[0]])
            block = [None] * len(lines)
        elif key[1] == 1 and key[0] in words:
            known = set(lines)
            sorts = {f"{key[0]}({t}).\n" for t in words[key[0]]} - known
            pairs = sorted([*zip(lines, block, strict=True), *((line, None) for line in sorts)],
                           key=lambda pair: pair[0])
            lines, block = [line for line, _ in pairs], [f for _, f in pairs]
        blocks.append(_Block(key, block, lines))
    return tuple(blocks)


# Between the facts of one symbol: a string, which no world fact holds (their terms are
# identifiers and numbers).
_SEPARATOR = clingo.String("kejia|next")


def _texts(facts: list[Predicate]) -> list[str]:
    """Each fact's ASP text, as ``str(fact)``, from one call into clingo.

    A fact's text costs a call into clingo (several microseconds, most of a world's
    text); the facts as the arguments of one symbol cost one.
    """
    if not facts:
        return []
    between = [term for fact in facts for term in (fact.raw, _SEPARATOR)]
    text = str(clingo.Function("kejia_facts", between))
    cut = f",{_SEPARATOR}"
    return text[len("kejia_facts("):-len(cut) - 1].split(cut + ",")


def world_path(path: Path) -> Path:
    """A world file, or the world.yaml of an example folder."""
    return path / "world.yaml" if path.is_dir() else path


def load_world(path: Path) -> World:
    """Read and check a world file (or an example folder holding world.yaml)."""
    file = world_path(path)
    if not file.is_file():
        raise WorldError(f"{file}: no such world file (give a world.yaml or a folder with one)")
    try:
        document = load_yaml_file(file)
    except KejiaError as error:
        raise WorldError(str(error)) from None
    return _Reader(str(file), document).read()


class _Reader(Checker):
    def __init__(self, source: str, document: Any) -> None:
        super().__init__(source, WorldError)
        self.document = document
        self.facts: list[Predicate | Sort] = []
        self.things: dict[str, str] = {}
        self.lines: dict[str, int] = {}
        self.located: dict[str, str] = {}
        self.unplaced: set[str] = set()
        self.rooms: list[str] = []
        self.standing: list[tuple[str, Any, int]] = []  # people and where they stand

    def part(self, value: Any, line: int, kind: str) -> LineDict:
        return self.mapping(value, line, _NAMED[kind], _KEYS[kind], _REQUIRED[kind],
                            example="{at: living_room}" if kind in ("robot", "user")
                            else "{id: …, at: …}", hints=_HINTS)

    def listed(self, key: str) -> list[tuple[Any, int]]:
        return self.items(self.document.get(key), self.document.line_of(key), f"'{key}'")

    def option(self, spec: LineDict, key: str, default: bool) -> bool:
        return self.flag(spec.get(key, default), spec.line_of(key), f"{key!r}")

    def ident(self, value: Any, line: int, what: str) -> str:
        if not isinstance(value, str) or not _ID.match(value):
            raise self.wrong(value, line, what, "a snake_case identifier", "end_table")
        return value

    def new(self, value: Any, line: int, kind: str) -> str:
        name = self.ident(value, line, f"a {kind} id")
        if name in self.things:
            raise self.fail(line, f"duplicate id {name!r} (already a {self.things[name]})")
        self.things[name] = kind
        self.lines[name] = line
        return name

    def room(self, value: Any, line: int) -> str:
        name = self.ident(value, line, "a room")
        if name not in self.rooms:
            raise self.fail(line, f"unknown room {name!r}; rooms: {', '.join(self.rooms)}")
        return name

    def spot(self, value: Any, line: int) -> str:
        """A place to be at: a room, or a piece of furniture listed before."""
        name = self.ident(value, line, "a room or a piece of furniture")
        if name not in self.rooms and name not in self.located:
            raise self.fail(line, f"unknown room or furniture {name!r}; rooms: "
                            f"{', '.join(self.rooms)}")
        return name

    def read(self) -> World:
        document = self.part(self.document, 1, "world")
        if document.get("schema") != 1:
            raise self.fail(document.line_of("schema"), "this version reads 'schema: 1'")
        for value, line in self.listed("rooms"):
            self.rooms.append(self.new(value, line, "room"))
            self.facts += [Room(name=value), sort(value, value)]
        if not self.rooms:
            raise self.fail(document.line_of("rooms"), "a world needs at least one room")
        self.read_doors()
        self.read_agents(document)
        self.read_furniture()
        self.facts += [Holds(fluent=fluent("at", name, self.spot(at, line)), time=0)
                       for name, at, line in self.standing]
        self.read_objects()
        extra = self.read_facts(document)
        facts = [f for f in self.facts if isinstance(f, Predicate)]
        unary = {(f.name, f.thing) for f in self.facts if isinstance(f, Sort)}
        unary |= {pair for f in facts if (pair := _unary_pair(f)) is not None}
        return World(self.source, FactBase(facts), rooms=self.rooms, things=self.things,
                     unary=unary, lines=self.lines, located=self.located,
                     unplaced=self.unplaced, data=dict(document), extra=extra)

    def read_facts(self, document: LineDict) -> tuple[str, ...]:
        """``facts:``: extra ASP facts, checked like any text that reaches clingo.

        Only ground facts pass (no rules, variables, directives, strings or '@' calls).
        """
        text = self.text(document.get("facts") or "", document.line_of("facts"), "'facts'",
                         example="\"heavy(box1).\"")
        first = document.line_of("facts") + (1 if "\n" in text else 0)
        if (problem := facts.text_problem(text)) is not None:
            raise self.fail(first + problem[0] - 1, f"'facts': {problem[1]}")
        if any(sign in text for sign in ("#", "@", '"')):
            offset = next(i for i, row in enumerate(text.splitlines())
                          if any(sign in row for sign in ("#", "@", '"')))
            raise self.fail(first + offset, "'facts' may hold only facts: no directives ('#'), "
                            "'@' calls or strings")
        try:
            statements = parse_statements(text, self.source)
        except AspSyntaxError as error:
            raise self.fail(first + error.line - 1, f"ASP syntax error: {error.detail}") from None
        kept = []
        for statement in statements:
            line = first + statement.location.begin.line - 1
            if statement.ast_type == ASTType.Comment:
                continue
            if statement.ast_type != ASTType.Rule or list(statement.body) \
                    or statement.head.ast_type != ASTType.Literal \
                    or statement.head.atom.ast_type != ASTType.SymbolicAtom \
                    or variables_of(statement):
                raise self.fail(line, f"'facts' may hold only ground facts, not '{statement}'")
            if (wrong := facts.statement_problem(statement)) is not None:
                raise self.fail(line, f"'facts': {wrong}")
            kept.append(str(statement))
        return tuple(kept)

    def read_doors(self) -> None:
        for value, line in self.listed("doors"):
            spec = self.part(value, line, "door")
            between = spec.get("between")
            if not isinstance(between, list) or len(between) != 2:
                raise self.fail(line, "'between' names two rooms: [living_room, kitchen]")
            a, b = (self.room(r, line) for r in between)
            name = self.new(spec.get("id", f"door_{a}_{b}"), line, "door")
            self.facts += [Door(name=name), sort("door", name), sort(name, name),
                           Connects(name, a, b), Connects(name, b, a)]
            if not self.option(spec, "closed", False):
                self.facts.append(Holds(fluent=fluent("open", name), time=0))

    def read_agents(self, document: LineDict) -> None:
        robot = self.part(document.get("robot"), document.line_of("robot"), "robot")
        self.standing.append(("agent", robot.get("at"), robot.line))
        hands = self.choice(robot.get("hands", 1), robot.line_of("hands"), "'hands'", (1, 2))
        self.facts.append(Hands(count=hands))
        user = self.part(document.get("user"), document.line_of("user"), "user")
        self.things["user"] = "person"
        self.facts.append(Speaker(name="user"))
        self.standing.append(("user", user.get("at"), user.line))
        for value, line in self.listed("people"):
            spec = self.part(value, line, "person")
            name = self.new(spec.get("id"), line, "person")
            self.facts += [Person(name=name), sort(name, name), sort("person", name)]
            if "at" in spec:  # without 'at', nobody knows where the person is
                self.standing.append((name, spec["at"], line))  # furniture is read later
            else:
                self.unplaced.add(name)
            if spec.get("sort"):
                self.facts.append(sort(self.ident(spec["sort"], line, "a sort"), name))
            for key in ("gender", "pose", "gesture"):  # female(mary), sitting(mary), waving(mary)
                if spec.get(key):
                    self.facts += [sort(self.ident(spec[key], line, f"a {key}"), name),
                                   Stated(name, key)]  # the rest is unknown: open world

    def read_furniture(self) -> None:
        for value, line in self.listed("furniture"):
            spec = self.part(value, line, "furniture")
            name = self.new(spec.get("id"), line, "furniture")
            at = self.spot(spec.get("at"), line)
            room = self.located.get(at, at)
            if at != room:  # at other furniture: reached from its place
                self.facts.append(Beside(name, at))
            kind = self.ident(spec.get("sort", name), line, "a sort")
            self.facts += [sort(kind, name), sort(name, name), Located(name, room)]
            self.located[name] = room
            ends = self.items(spec.get("ends"), spec.line_of("ends"), "'ends'",
                              example="[{id: end1}, {id: end2}]")
            if self.option(spec, "container", False):
                self.facts.append(Container(name=name))
            elif not ends and self.option(spec, "surface", True):  # a board's places: its ends
                self.facts.append(Surface(name=name))
            for end, end_line in ends:
                end_spec = self.part(end, end_line, "end")
                end_name = self.new(end_spec.get("id"), end_line, "end")
                self.facts += [sort("end", end_name), EndOf(end_name, name),
                               Located(end_name, room), Surface(name=end_name)]
                self.located[end_name] = room
                if self.option(end_spec, "sticking_out", False):
                    self.facts.append(sort("sticking_out", end_name))

    def read_objects(self) -> None:
        placed: list[tuple[str, str, str, int]] = []
        for value, line in self.listed("objects"):
            spec = self.part(value, line, "object")
            name = self.new(spec.get("id"), line, "object")
            kind = self.ident(spec.get("sort", name), line, "a sort")
            size = self.ident(spec.get("size", "small"), line, "a size")
            self.facts += [Portable(name=name), sort(kind, name), sort(name, name),
                           Size(name, size), sort(size, name)]
            if spec.get("color"):
                self.facts.append(sort(self.ident(spec["color"], line, "a colour"), name))
            if spec.get("category"):  # "the drinks": a category is a sort too
                self.facts.append(sort(self.ident(spec["category"], line, "a category"), name))
            if self.option(spec, "container", False):
                self.facts.append(Container(name=name))
            self.facts += [Measure(name, key, self.integer(spec[key], spec.line_of(key),
                                                          f"{key!r}", 0, 10**7))
                           for key in MEASURES if key in spec]  # measure(cup,weight,250)
            places = [key for key in ("on", "in", "at") if key in spec]
            if len(places) != 1:
                raise self.fail(line, f"object {name!r} must be in exactly one place (on: …, "
                                f"in: … or at: ROOM), not {len(places)}")
            how = places[0]
            if "belongs" in spec:  # "Put each thing where it belongs."
                home = self.ident(spec["belongs"], spec.line_of("belongs"), "a furniture id")
                self.facts.append(Belongs(name, home))
                placed.append((name, "belongs", home, spec.line_of("belongs")))
            if how == "at":
                self.facts.append(Holds(fluent=fluent("at", name, self.room(spec[how], line)),
                                        time=0))
                continue
            target = self.ident(spec[how], line, "a place")
            self.facts.append(Holds(fluent=fluent(how, name, target), time=0))
            placed.append((name, how, target, line))
        kinds = {"on": ("furniture", "end", "object"), "in": ("furniture", "object"),
                 "belongs": ("furniture",)}
        for name, how, target, line in placed:  # places may be listed after the object
            if self.things.get(target) not in kinds[how]:
                said = "belongs on or in" if how == "belongs" else f"is {how}"
                raise self.fail(line, f"{name!r} {said} {target!r}, which is no "
                                f"{' or '.join(kinds[how])} of this world")


# The world's one-argument predicates of an identifier: what World.has() answers too.
_NAMING = (Room, Door, Surface, Container, Portable, Person, Speaker)


def _unary_pair(fact: Predicate) -> tuple[str, str] | None:
    """(name, id) of a one-argument fact of an identifier (``door(d1)``), else None."""
    return (fact.meta.name, str(fact.name)) if isinstance(fact, _NAMING) else None


def variables_of(node: AST) -> list[str]:
    """The variables in a statement (a fact has none)."""
    found: list[str] = []
    walk(node, lambda item: found.append(item.name) if item.ast_type == ASTType.Variable
         else None)
    return found
