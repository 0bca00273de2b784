"""A world's own names as words: its rooms, doors, furniture, people, objects and sorts.

"Do not open the study door." in a world with a room ``study`` and a door ``study_door``,
without a lexicon entry for either. The kinds (place, person, thing) follow what the
world file says each id is.
"""

from __future__ import annotations

from typing import Any

from kejia.kb.world import World
from kejia.transform.ruleset import RuleSet, with_world_words

# What a world file's id is → the kind of word it becomes.
_KINDS = {"room": "place", "door": "place", "furniture": "place", "end": "place",
          "person": "person", "object": "thing"}
# The lists of a world file whose entries may give a sort (and objects a category).
_SORTED = {"furniture": ("sort",), "objects": ("sort", "category"), "people": ("sort",)}


def world_words(world: World) -> dict[str, str]:
    """Each id and sort the world file names, with its kind: place, person or thing."""
    words = {ident: _KINDS.get(kind, "thing") for ident, kind in world.things.items()
             if ident != "user"}
    for section, keys in _SORTED.items():
        entries: Any = world.data.get(section) or []
        for entry in entries if isinstance(entries, list) else []:
            kind = words.get(str(entry.get("id", ""))) if isinstance(entry, dict) else None
            for key in keys:
                value = entry.get(key) if kind is not None else None
                if isinstance(value, str):
                    words.setdefault(value, kind or "thing")
    return words


def rules_for(rules: RuleSet, world: World) -> RuleSet:
    """The rule set with `world`'s names as words (the same rule set when it adds none)."""
    return with_world_words(rules, world_words(world), world.source)
