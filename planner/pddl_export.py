"""A world and a task as a PDDL domain and problem (STRIPS with typing), for any planner.

The domain is the substrate's ``household.pddl`` with one lifted goto filled in:
household.lp's goto reaches every place of a room behind open doors in one step, a
closure STRIPS cannot derive, so the problem lists each simple path of the door graph
between two rooms as a static ``(route ?r1 ?r2 ?d1 … ?dK)`` fact, its doors in order and
the slots past its end filled with the always-open padding doors ``no-door-1`` …, and
the goto needs the route's rooms and every door of it open. The domain names no room nor
door of the world, so it is the same text for every home whose routes have at most
`ROUTE_DOORS` doors (and no things lying on things, below): macros learned over the
exports of small homes apply to a larger one. Plans are as long as before (one goto a
trip, as household.lp's). The problem is the world's facts at time 0 and the task's
goal. Taught rules (causal rules, prohibitions) have no STRIPS form here: they are named
in a comment and in `Export.notes`, never dropped silently.

A thing lying on another thing (a magazine on the book) is written only when the world
has one: household.lp forbids picking up a thing with something on it, and nothing can
be put on a thing that is no surface, so such a stack only comes apart. The domain gets
`on-thing`, `covered` (something lies on it) and `under-spot` (where the thing below
stands, which cannot change while it is covered), one action to lift the top thing off,
and `(not (covered ?o))` in every pick-up.
"""

from __future__ import annotations

import re
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import clingo
import networkx as nx
from clingo import ast

from kejia.grammar.errors import KejiaError
from kejia.planner.compose import Parts
from kejia.planner.substrate import default_folder

MAX_ROUTES = 8  # simple paths kept per pair of rooms (a tree has one)
ROUTE_DOORS = 8  # door slots of the goto: a home with longer routes gets more
PAD = "no-door-{}"  # the padding door of a slot past a route's end (always open)
SLOT = "slot-{}"  # the domain's constants: the places of a route's doors, in order
_SUPPORTED_GOALS = {"on", "in", "at", "holding", "with", "open"}


@dataclass
class Export:
    """The PDDL texts of one world and task, and what the export could not say."""

    domain: str
    problem: str
    notes: list[str] = field(default_factory=list)

    def write(self, folder: Path) -> tuple[Path, Path]:
        """Write domain.pddl and problem.pddl into `folder`; their paths."""
        folder.mkdir(parents=True, exist_ok=True)
        domain, problem = folder / "domain.pddl", folder / "problem.pddl"
        domain.write_text(self.domain, encoding="utf-8")
        problem.write_text(self.problem, encoding="utf-8")
        return domain, problem


def _atoms(program: str) -> dict[str, list[tuple[str, ...]]]:
    """The ground facts of a program, by predicate, as tuples of strings."""
    control = clingo.Control(["--warn=none"])
    control.add("base", [], program)
    control.ground([("base", [])])
    found: dict[str, list[tuple[str, ...]]] = defaultdict(list)
    for atom in control.symbolic_atoms:
        found[atom.symbol.name].append(tuple(str(a) for a in atom.symbol.arguments))
    return found


def _name(text: str) -> str:
    """A PDDL name for an ASP constant."""
    return text.replace("_", "-")


def _goal_literals(parts: Parts, facts: str) -> list[tuple[bool, str, tuple[str, ...]]]:
    """The goal's fluents, grounded through the world: (positive, fluent, arguments).

    The goal rule reads ``holds(F,t)`` of things picked out by their sorts; the sorts are
    solved over the world, and a goal that several groundings meet (some cup) is refused.
    """
    rules: list[ast.AST] = []
    for text in parts.check:
        ast.parse_string(text, rules.append)
    goal = [r for r in rules if r.ast_type == ast.ASTType.Rule
            and str(r.head).startswith("goal(")]
    if len(goal) != 1:
        raise KejiaError("the task has no single goal rule to export")
    fluents, static = [], []
    for literal in goal[0].body:
        text = str(literal)
        atom = literal.atom if hasattr(literal, "atom") else None
        symbol = getattr(atom, "symbol", None)
        if symbol is not None and str(symbol).startswith("holds("):
            fluents.append((literal.sign == ast.Sign.NoSign, str(symbol.arguments[0])))
        else:
            static.append(text)
    names = sorted({v for _, f in fluents for v in _variables(f)})
    head = f"binding({','.join(names)})" if names else "binding"
    atoms = _atoms(facts + "\n" + "\n".join(parts.base) + "\n"
                   + f"{head} :- {', '.join(static) or '#true'}.")
    bindings = atoms.get("binding", [])
    if len(bindings) != 1:
        raise KejiaError("the task's goal can be met by several things (" +
                         f"{len(bindings)} ways): name each thing for the export")
    values = dict(zip(names, bindings[0], strict=True))
    grounded = []
    for positive, fluent in fluents:
        symbol = clingo.parse_term(_substitute(fluent, values))
        grounded.append((positive, symbol.name, tuple(str(a) for a in symbol.arguments)))
    return grounded


def _variables(text: str) -> set[str]:
    found: list[ast.AST] = []
    ast.parse_string(f"p({text}) :- q({text}).", found.append)
    names: set[str] = set()

    class Collect(ast.Transformer):
        def visit_Variable(self, node: ast.AST) -> ast.AST:  # noqa: N802 - clingo's name
            names.add(node.name)
            return node

    for statement in found:
        Collect()(statement)
    return names


def _substitute(text: str, values: dict[str, str]) -> str:
    """`text` with each variable (a whole word) replaced by its value."""
    return re.sub(r"(?<![A-Za-z0-9_])[A-Z_][A-Za-z0-9_]*",
                  lambda match: values.get(match.group(0), match.group(0)), text)


def _goal_pddl(literal: tuple[bool, str, tuple[str, ...]]) -> str:
    positive, name, arguments = literal
    if name not in _SUPPORTED_GOALS:
        raise KejiaError(f"a goal of {name}/{len(arguments)} has no STRIPS form in the export "
                         "(it can say on, in, at, holding, with and open)")
    if name == "at" and arguments[0] == "agent":
        text = f"(at-agent {_name(arguments[1])})"
    elif name == "holding":
        text = f"(held {_name(arguments[0])})"
    elif name == "open":
        text = f"(door-open {_name(arguments[0])})"
    else:
        text = f"({name} {' '.join(_name(a) for a in arguments)})"
    return text if positive else f"(not {text})"


class _World:
    """The facts of a world at time 0 that the PDDL domain speaks of."""

    def __init__(self, facts: str) -> None:
        atoms = _atoms(facts)
        unsupported = [p for p in ("endof", "button") if atoms.get(p)]
        if unsupported:
            raise KejiaError(f"the export does not write {', '.join(unsupported)} yet")
        self.rooms = sorted(r for (r,) in atoms["room"])
        self.doors = sorted({d for (d,) in atoms["door"]})
        self.objects = sorted(o for (o,) in atoms["object"])
        self.people = sorted({p for (p,) in atoms.get("person", []) + atoms.get("speaker", [])})
        self.hands = int(atoms["hands"][0][0]) if atoms.get("hands") else 1
        self.small = sorted(o for o, size in atoms.get("size", []) if size == "small")
        self.surfaces = sorted(s for (s,) in atoms.get("surface", []))
        self.containers = sorted(c for (c,) in atoms.get("container", []))
        carriers = sorted(set(self.objects) & (set(self.surfaces) | set(self.containers)))
        if carriers:
            raise KejiaError(f"the export does not write things on or in things yet "
                             f"({', '.join(carriers)})")
        self.room_of = {r: r for r in self.rooms} | _pairs(atoms, "located")
        self.spot = {p: p for p in self.room_of} | _pairs(atoms, "beside")
        self.connects = sorted({(d, a, b) for d, a, b in atoms.get("connects", [])})
        self.holds = [clingo.parse_term(f) for f, t in atoms.get("holds", []) if t == "0"]
        self.stacks = self._stacks()

    def _stacks(self) -> dict[str, str]:
        """Each thing lying on a thing at time 0: top -> the thing below."""
        objects = set(self.objects)
        stacks = {str(f.arguments[0]): str(f.arguments[1]) for f in self.holds
                  if f.name == "on" and str(f.arguments[1]) in objects}
        below = sorted(stacks.values())
        doubled = sorted({b for b in below if below.count(b) > 1})
        if doubled:  # `covered` says one thing lies on it; STRIPS cannot count them
            raise KejiaError(f"the export writes at most one thing lying on another, and "
                             f"{', '.join(doubled)} has more")
        return stacks

    def thing_spot(self, thing: str) -> str | None:
        """Where the robot stands to reach a thing at time 0 (through what it lies on)."""
        for fluent in self.holds:
            arguments = [str(a) for a in fluent.arguments]
            if fluent.name in {"on", "in", "at"} and arguments[0] == thing:
                place = arguments[1]
                if place in self.objects:
                    return self.thing_spot(place)
                return self.spot.get(place)
        return None

    def routes(self) -> list[tuple[str, str, list[str]]]:
        """(from room, to room, doors on the way) for each simple path of the door graph."""
        graph = nx.MultiGraph()
        graph.add_nodes_from(self.rooms)
        for door, a, b in self.connects:
            if a < b:
                graph.add_edge(a, b, key=door)
        found: list[tuple[str, str, list[str]]] = [(r, r, []) for r in self.rooms]
        for a in self.rooms:
            for b in self.rooms:
                if a == b or not nx.has_path(graph, a, b):
                    continue
                paths = nx.all_simple_edge_paths(graph, a, b)
                for count, path in enumerate(paths):
                    if count == MAX_ROUTES:
                        raise KejiaError(f"more than {MAX_ROUTES} routes from {a} to {b}: "
                                         "the export writes door graphs with few cycles")
                    found.append((a, b, [door for _, _, door in path]))
        return found


def _pairs(atoms: dict[str, list[tuple[str, ...]]], name: str) -> dict[str, str]:
    return {a[0]: a[1] for a in atoms.get(name, [])}


def _goto(slots: int) -> str:
    """The one goto of the domain: along a route of the problem, every door of it open."""
    doors = " ".join(f"?d{i} - door" for i in range(1, slots + 1))
    through = " ".join(f"(route-door ?rt {SLOT.format(i)} ?d{i})" for i in range(1, slots + 1))
    opened = " ".join(f"(door-open ?d{i})" for i in range(1, slots + 1))
    return ("(:action go\n"
            "    :parameters (?from - place ?to - place ?r1 - room ?r2 - room ?rt - route\n"
            f"                 {doors})\n"
            "    :precondition (and (at-agent ?from) (in-room ?from ?r1) (in-room ?to ?r2)\n"
            "                       (not (= ?from ?to)) (route-from ?rt ?r1) (route-to ?rt ?r2)\n"
            f"                       {through}\n"
            f"                       {opened})\n"
            "    :effect (and (not (at-agent ?from)) (at-agent ?to)))")


_ROUTE_PREDICATES = """(:predicates
    (route-from ?rt - route ?r - room)  ; a simple path of the door graph from ?r
    (route-to ?rt - route ?r - room)    ; and to ?r
    (route-door ?rt - route ?n - slot ?d - door)  ; its ?n-th door, or a padding door"""


def _slots(routes: list[tuple[str, str, list[str]]]) -> int:
    return max([ROUTE_DOORS, *(len(doors) for _, _, doors in routes)])


def _route_names(routes: list[tuple[str, str, list[str]]]) -> list[str]:
    """A name for each route: ``route-room1-room3``, a second one between them ``…-2``."""
    names: list[str] = []
    seen: dict[tuple[str, str], int] = defaultdict(int)
    for origin, target, _ in routes:
        seen[(origin, target)] += 1
        count = seen[(origin, target)]
        names.append(f"route-{_name(origin)}-{_name(target)}" + (f"-{count}" if count > 1
                                                                 else ""))
    return names


def _route_facts(routes: list[tuple[str, str, list[str]]], slots: int) -> list[str]:
    lines = []
    for name, (origin, target, doors) in zip(_route_names(routes), routes, strict=True):
        lines += [f"(route-from {name} {_name(origin)})", f"(route-to {name} {_name(target)})"]
        padded = [_name(d) for d in doors] + [PAD.format(i)
                                              for i in range(len(doors) + 1, slots + 1)]
        lines += [f"(route-door {name} {SLOT.format(i)} {door})"
                  for i, door in enumerate(padded, 1)]
    return lines


def _init(world: _World, routes: list[tuple[str, str, list[str]]], slots: int) -> list[str]:
    """The problem's :init: static facts and the fluents at time 0."""
    lines = [f"(in-room {_name(p)} {_name(r)})" for p, r in world.room_of.items()]
    lines += _route_facts(routes, slots)
    lines += [f"(door-open {PAD.format(i)})" for i in range(1, slots + 1)]
    lines += [f"(spot {_name(p)} {_name(s)})" for p, s in world.spot.items()]
    lines += [f"(connects {_name(d)} {_name(a)})" for d, a, _ in world.connects]
    lines += [f"(surface {_name(s)})" for s in world.surfaces]
    lines += [f"(container {_name(c)})" for c in world.containers]
    lines += [f"(small {_name(o)})" for o in world.small]
    held = 0
    for fluent in world.holds:
        arguments = [str(a) for a in fluent.arguments]
        if fluent.name == "at" and arguments[0] == "agent":
            lines.append(f"(at-agent {_name(world.spot[arguments[1]])})")
        elif fluent.name == "at" and arguments[0] in world.people:
            lines.append(f"(person-at {_name(arguments[0])} {_name(world.spot[arguments[1]])})")
        elif fluent.name == "holding":
            held += 1
            thing = _name(arguments[0])
            lines += [f"(held {thing})", f"(in-hand {thing} hand{held})"]
        elif fluent.name == "open":
            lines.append(f"(door-open {_name(arguments[0])})")
        elif fluent.name == "on" and arguments[0] in world.stacks:
            below = arguments[1]
            lines += [f"(on-thing {_name(arguments[0])} {_name(below)})",
                      f"(covered {_name(below)})",
                      f"(under-spot {_name(below)} {_name(world.thing_spot(below) or '')})"]
        elif fluent.name in {"on", "in", "at", "with"}:
            lines.append(f"({fluent.name} {' '.join(_name(a) for a in arguments)})")
    lines += [f"(free hand{h})" for h in range(held + 1, world.hands + 1)]
    return lines


# Stacks (a thing lying on a thing), added to the domain only for a world that has them.
_STACK_PREDICATES = """(:predicates
    (on-thing ?o - thing ?x - thing)  ; ?o lies on the thing ?x
    (covered ?x - thing)              ; something lies on ?x: it cannot be picked up
    (under-spot ?x - thing ?s - place)  ; the spot of ?x while it is covered"""
_LIFT_OFF = """(:action pick_up_off
    :parameters (?o - thing ?x - thing ?s - place ?h - hand)
    :precondition (and (small ?o) (on-thing ?o ?x) (not (covered ?o)) (under-spot ?x ?s)
                       (at-agent ?s) (free ?h))
    :effect (and (not (on-thing ?o ?x)) (not (covered ?x)) (not (free ?h)) (held ?o)
                 (in-hand ?o ?h)))

  """
_PICK_UP = ":precondition (and (small ?o) "


def _with_stacks(domain: str) -> str:
    """The domain with things lying on things: the predicates, the lift and the pick-ups."""
    picks = domain.count(_PICK_UP)
    if "(:predicates" not in domain or picks != 3 or "(:action pick_up_on" not in domain:
        raise KejiaError("household.pddl's predicates or pick-up actions are not as the "
                         "export expects (three pick-ups starting '(and (small ?o)'): "
                         "update planner/pddl_export.py's stacks with it")
    domain = domain.replace("(:predicates", _STACK_PREDICATES, 1)
    domain = domain.replace(_PICK_UP, _PICK_UP + "(not (covered ?o)) ")
    return domain.replace("(:action pick_up_on", _LIFT_OFF + "(:action pick_up_on", 1)


def taught_rules(parts: Parts) -> list[str]:
    """The taught rules of a composed program: what STRIPS cannot say here."""
    return [*parts.state, *parts.step]


def export(facts: str, parts: Parts, name: str = "task",
           domain_file: Path | None = None) -> Export:
    """The PDDL domain and problem of a world's facts (ASP) and a composed task."""
    world = _World(facts)
    goal = [_goal_pddl(g) for g in _goal_literals(parts, facts)]
    template = (domain_file or default_folder() / "household.pddl").read_text(encoding="utf-8")
    routes = world.routes()
    slots = _slots(routes)
    # rooms and doors are the problem's objects (the domain names none), the goto is lifted
    constants = " ".join(SLOT.format(i) for i in range(1, slots + 1)) + " - slot"
    domain = template.replace(";; CONSTANTS", constants).replace(";; ROUTES", _goto(slots))
    domain = domain.replace("(:types place door hand thing person", "(:types place door hand "
                            "thing person route slot", 1)
    if constants not in domain or "(:action go\n" not in domain or " route slot" not in domain:
        raise KejiaError("household.pddl's markers or types are not as the export expects "
                         "(';; ROUTES', ';; CONSTANTS', '(:types place door hand thing "
                         "person'): update planner/pddl_export.py")
    domain = domain.replace("(:predicates", _ROUTE_PREDICATES, 1)
    if world.stacks:
        domain = _with_stacks(domain)
    notes = [f"taught rule not in the PDDL (STRIPS cannot express it): {r}"
             for r in taught_rules(parts)]
    header = "".join(f"; {n}\n" for n in notes)
    places = sorted(set(world.room_of) - set(world.rooms))
    objects = ("    " + " ".join(_name(p) for p in places) + " - place\n" if places else "")
    objects += "    " + " ".join(_name(r) for r in world.rooms) + " - room\n"
    objects += "    " + " ".join(_route_names(routes)) + " - route\n"
    doors = [*world.doors, *(PAD.format(i) for i in range(1, slots + 1))]
    objects += "    " + " ".join(_name(d) for d in doors) + " - door\n"
    objects += "    " + " ".join(f"hand{h}" for h in range(1, world.hands + 1)) + " - hand\n"
    if world.objects:
        objects += "    " + " ".join(_name(o) for o in world.objects) + " - thing\n"
    if world.people:
        objects += "    " + " ".join(_name(p) for p in world.people) + " - person\n"
    init = "".join(f"    {line}\n" for line in _init(world, routes, slots))
    title = re.sub(r"[^A-Za-z0-9-]", "-", _name(name))  # a file's stem may hold dots
    problem = (f"{header}(define (problem {title})\n  (:domain household)\n"
               f"  (:objects\n{objects}  )\n  (:init\n{init}  )\n"
               f"  (:goal (and {' '.join(goal)})))\n")
    return Export(header + domain, problem, notes)
