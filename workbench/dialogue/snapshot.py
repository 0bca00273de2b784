"""The knowledge at time 0: is it consistent, what follows from it, and what contradicts.

The world's facts, the substrate's state rules at time 0 and the taught rules are
grounded and solved once. No answer set means the knowledge contradicts itself: the
sentences responsible are a minimal core, found by deletion (each one kept is one
without which the contradiction would go away), and the world facts involved are
found the same way. Questions are answered from the same model.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import cast

import clingo

from kejia.kb.predicates import Answer, Holds, instances
from kejia.kb.store import Placement
from kejia.kb.world import World
from kejia.planner.compose import compose
from kejia.planner.solving import initial_model
from kejia.planner.substrate import Substrate
from kejia.transform.engine import Translation


def model(world: World, translations: Sequence[Translation],
          substrate: Substrate | None = None) -> set[clingo.Symbol] | None:
    """Every atom true at time 0, or None when the knowledge has no answer set."""
    parts = compose(list(translations), substrate)
    return initial_model(world, parts.base, parts.state, substrate)


def satisfiable(world: World, translations: Sequence[Translation],
                substrate: Substrate | None = None) -> bool:
    """Whether the knowledge has an answer set at time 0 (its atoms are not read back)."""
    parts = compose(list(translations), substrate)
    return initial_model(world, parts.base, parts.state, substrate,
                         show=[NOTHING]) is not None


NOTHING = "kejia_nothing/0"  # shown instead of the model: a large one costs to read


@dataclass(frozen=True, eq=False)
class Knowledge:
    """A sentence of knowledge as the check sees it: its rules, and where it moves things."""

    translation: Translation
    placements: tuple[Placement, ...] = ()  # where it puts things at time 0


def world_of(base: World, items: Sequence[Knowledge]) -> World:
    """The base world with the items' placements applied, in order."""
    return base.placed([(p.thing, p.place, p.sorts) for i in items for p in i.placements])


def consistent(base: World, items: Sequence[Knowledge], substrate: Substrate | None = None
               ) -> bool:
    """Whether the world and the items have an answer set at time 0."""
    return satisfiable(world_of(base, items), [i.translation for i in items], substrate)


@dataclass
class Contradiction:
    """Why knowledge cannot stand: the sentences and world facts that conflict."""

    sentences: list[Knowledge] = field(default_factory=list)
    facts: list[tuple[str, str]] = field(default_factory=list)  # (fact, file:line)


def contradiction(base: World, taught: Sequence[Knowledge], new: Sequence[Knowledge] = (),
                  now: World | None = None, substrate: Substrate | None = None
                  ) -> Contradiction | None:
    """None when `new` fits the world and the taught sentences, else what conflicts.

    The taught sentences named are a deletion-minimal core (a sentence that moved a thing
    takes its move along when it is left out); the world facts named are those of the
    world file without which the core would be consistent. `now`, the world of `taught`
    when the caller has it, spares making it again from `base`.
    """
    world = world_of(now, new) if now is not None else world_of(base, [*taught, *new])
    if satisfiable(world, [i.translation for i in [*taught, *new]], substrate):
        return None
    needed = _deleted(base, list(taught), list(new), substrate)
    return Contradiction(needed, _world_facts(base, [*needed, *new], substrate))


def _deleted(base: World, needed: list[Knowledge], new: list[Knowledge],
             substrate: Substrate | None = None) -> list[Knowledge]:
    """`needed` without every sentence the contradiction holds without, by halves.

    Deletion one sentence at a time grounds the KB once per sentence taught (a thousand
    times in a KB of a thousand); leaving out a whole run first, and splitting it only
    when the contradiction goes with it, grounds it a few times per culprit.
    """
    runs = [needed]
    while runs:
        run = runs.pop(0)
        left_out = {id(r) for r in run}
        rest = [t for t in needed if id(t) not in left_out]
        if not consistent(base, rest + new, substrate):
            needed = rest  # none of the run is needed
        elif len(run) > 1:
            runs[:0] = [run[:len(run) // 2], run[len(run) // 2:]]
    return needed


def _world_facts(base: World, items: list[Knowledge], substrate: Substrate | None = None
                 ) -> list[tuple[str, str]]:
    """The world file's facts at time 0 without which the items would be consistent."""
    world = world_of(base, items)
    rules = [i.translation for i in items]
    found = []
    for fact in world.facts:
        if not isinstance(fact, Holds) or fact.time != 0 or fact not in base.facts:
            continue  # only what the world file says, not what a sentence moved
        if model(world.without(fact), rules, substrate) is not None:
            symbol = cast(clingo.Symbol, fact.fluent)
            thing = str(symbol.arguments[0]) if symbol.arguments else ""
            found.append((f"{fact}", f"{base.source}:{base.lines.get(thing, 1)}"))
    return found


def answers(world: World, taught: Sequence[Translation], question: Translation) -> list[str]:
    """The answers ``answer(X)`` of a question's rules, from the knowledge at time 0."""
    atoms = model(world, [*taught, question])
    if atoms is None:
        return []
    return sorted(str(a.value) for a in instances(Answer, atoms))
