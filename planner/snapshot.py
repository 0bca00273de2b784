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

from kejia.kb.predicates import Holds
from kejia.kb.world import World
from kejia.planner import substrate
from kejia.planner.compose import compose
from kejia.transform.engine import Translation


def model(world: World, translations: Sequence[Translation]) -> set[clingo.Symbol] | None:
    """Every atom true at time 0, or None when the knowledge has no answer set."""
    parts = compose(list(translations))
    control = clingo.Control(["--warn=none"])
    substrate.add(control, "household.lp")
    control.add("base", [], world.asp())
    control.add("base", [], "\n".join(parts.base))
    control.add("state", ["t"], "\n".join(parts.state))
    control.ground([("base", []), ("state", [clingo.Number(0)])])
    atoms: list[set[clingo.Symbol]] = []
    control.solve(on_model=lambda m: atoms.append(set(m.symbols(atoms=True))))
    return atoms[0] if atoms else None


@dataclass
class Contradiction:
    """Why new knowledge cannot be added: the sentences and world facts it conflicts with."""

    sentences: list[Translation] = field(default_factory=list)
    facts: list[tuple[str, str]] = field(default_factory=list)  # (fact, file:line)


def contradiction(world: World, taught: Sequence[Translation], new: Sequence[Translation]
                  ) -> Contradiction | None:
    """None when `new` fits the world and the taught sentences, else what it conflicts with."""
    if model(world, [*taught, *new]) is not None:
        return None
    needed = list(taught)
    for sentence in list(needed):
        if model(world, [t for t in needed if t is not sentence] + list(new)) is None:
            needed.remove(sentence)
    return Contradiction(needed, _world_facts(world, [*needed, *new]))


def _world_facts(world: World, knowledge: list[Translation]) -> list[tuple[str, str]]:
    """The world's facts at time 0 without which the knowledge would be consistent."""
    facts = [f for f in world.facts if isinstance(f, Holds) and f.time == 0]
    found = []
    for fact in facts:
        without = world.without(fact)
        if model(without, knowledge) is not None:
            symbol = cast(clingo.Symbol, fact.fluent)
            thing = str(symbol.arguments[0]) if symbol.arguments else ""
            found.append((f"{fact}", f"{world.source}:{world.lines.get(thing, 1)}"))
    return found


def answers(world: World, taught: Sequence[Translation], question: Translation) -> list[str]:
    """The answers ``answer(X)`` of a question's rules, from the knowledge at time 0."""
    atoms = model(world, [*taught, question])
    if atoms is None:
        return []
    return sorted(str(a.arguments[0]) for a in atoms if a.name == "answer"
                  and len(a.arguments) == 1)
