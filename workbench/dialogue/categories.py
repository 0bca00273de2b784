"""Categories of objects in a task: "the drinks" / "a drink" is any member (RoboCup GPSR).

A world's objects may name their `category` (``category: drink``), which is a sort too.
A phrase whose noun is such a category, that says where to find it and that a task finds,
counts or ranks ("Look for the snacks in the living room", "three drinks on the counter",
"the heaviest food on the cupboard") means any member found there, so it is not asked
back which one. When fewer members than the phrase needs are there in
the world, the world's places are taken as defaults the user knows better: every member
is taken to be at the named place, said so, and the robot goes and looks there.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import cast

import clingo

from kejia.grammar.drs import DRS, Atom, Task
from kejia.kb.predicates import Holds
from kejia.kb.world import World
from kejia.transform.ruleset import RuleSet
from kejia.workbench.dialogue.referents import Reference, said_places
from kejia.workbench.dialogue.templates import replies

References = Callable[..., list[Reference]]


def world_categories(world: World) -> set[str]:
    """The categories the world's objects name (``drink``, ``cleaning_stuff``)."""
    return {str(spec["category"]) for spec in world.data.get("objects", []) or []
            if isinstance(spec, dict) and spec.get("category")}


def category_of(rules: RuleSet, drs: DRS, referent: str, world: World) -> str | None:
    """The world category the referent's noun names, if it names one."""
    categories = world_categories(world)
    for atom in drs.box.conditions:
        if isinstance(atom, Atom) and atom.kind == "noun" and atom.args == (referent,):
            sort = rules.lexicon.nouns[atom.word].sort
            if sort in categories:
                return sort
    return None


def any_member(rules: RuleSet, drs: DRS, world: World, reference: Reference) -> bool:
    """Whether a phrase means any member of a category at a said place (no question).

    GPSR's categories pick: what a task finds ("Look for the snacks in the kitchen"),
    what is counted ("three drinks") or ranked ("the heaviest food on the cupboard").
    "Take the fruits from the table and carry it to Jennifer" still asks which one.
    """
    name = reference.referent.name
    if not said_places(drs, name) or category_of(rules, drs, name, world) is None:
        return False
    return reference.needed > 1 or _ranked(rules, drs, name) or _found(rules, drs, name)


def _ranked(rules: RuleSet, drs: DRS, referent: str) -> bool:
    """Whether a superlative describes the referent ("the lightest food")."""
    return any(isinstance(a, Atom) and a.kind == "adjective" and a.args == (referent,)
               and rules.lexicon.adjectives[a.word].ranks for a in drs.box.conditions)


def _found(rules: RuleSet, drs: DRS, referent: str) -> bool:
    """Whether the referent is what a task finds: a theme whose goal is seeing it."""
    for task in (c for c in drs.box.conditions if isinstance(c, Task)):
        sense = rules.lexicon.verbs[task.verb].senses[task.sense]
        if referent in dict(task.roles).get("theme", ()) and any(
                goal.startswith("seen(Theme") for goal in sense.goals):
            return True
    return False


def members(world: World, category: str) -> list[str]:
    """The objects of a category, by id."""
    return sorted(t for p, t in world.unary if p == category and world.things.get(t) == "object")


def take_categories_as_said(rules: RuleSet, references: References, world: World, drs: DRS,
                            assumed: list[str]) -> World:
    """Members of a category the command places where the world has too few of them.

    "Look for the snacks in the dining room", none there by the world's defaults: every
    snack is taken to be in the dining room (reported), so the robot goes and looks there.
    """
    plain = {r.referent.name: r for r in references(drs, world, False)}
    done: set[str] = set()  # "three snacks": one category, placed once
    for reference in references(drs, world):
        name = reference.referent.name
        category = category_of(rules, drs, name, world)
        places = said_places(drs, name)
        if category is None or category in done or not places \
                or len(reference.candidates) >= reference.needed \
                or not any_member(rules, drs, world, reference):
            continue
        spot = plain.get(places[0][1])
        things = members(world, category)
        if spot is None or len(spot.candidates) != 1 or len(things) < reference.needed:
            continue
        target = spot.candidates[0]
        for thing in things:
            world = world.relocated(thing, target)
        done.add(category)
        relation = "in" if target in world.rooms else world.placement(things[0], target)[0]
        assumed.append(replies("en")("assumed_found", things=", ".join(things),
                                     category=category.replace("_", " "), relation=relation,
                                     place=target.replace("_", " ")))
    return world


def things_at(world: World, place: str) -> list[str]:
    """The things on or in `place` at time 0, by the world."""
    found = []
    for fact in world.facts:
        if isinstance(fact, Holds) and fact.time == 0:
            symbol = cast(clingo.Symbol, fact.fluent)
            if symbol.name in ("on", "in") and str(symbol.arguments[1]) == place:
                found.append(str(symbol.arguments[0]))
    return found


def take_unknown_things_as_there(rules: RuleSet, references: References, world: World,
                                 drs: DRS, assumed: list[str]) -> World:
    """Unknown things at an empty placement a superlative asks about, to look at there.

    "Tell me what's the heaviest object on the desk", where the world knows nothing on the
    desk: the robot goes and looks, and what it will tell is a marked placeholder
    (``something_1``), as a person of unknown name is ``someone_1``; said so.
    """
    plain = {r.referent.name: r for r in references(drs, world, False)}
    for reference in references(drs, world):
        name = reference.referent.name
        places = said_places(drs, name)
        if reference.candidates or not places or not _ranked(rules, drs, name):
            continue
        spot = plain.get(places[0][1])
        if spot is None or len(spot.candidates) != 1 or things_at(world, spot.candidates[0]):
            continue
        target = spot.candidates[0]
        for _ in range(reference.needed):
            count = sum(t.startswith("something_") for t in world.things) + 1
            world = world.with_object(f"something_{count}", (), target)
        assumed.append(replies("en")("assumed_unknown", place=target.replace("_", " ")))
        break  # "the three biggest objects": one group, placed once
    return world
