"""Spatial relations between things that the world may not decide ("the object above X").

A world of places records where things are (on, in, at a place) and, where it gives
positions along a piece of furniture, what is left or right of what (the substrate's
derived fluents ``left_of``/``right_of``). A phrase placed by a relation that no fluent of
the substrate decides (above, under, behind, on top of) gets a message naming it.
"""

from __future__ import annotations

from kejia.grammar.drs import DRS, Atom
from kejia.planner.substrate import Substrate, default_substrate
from kejia.transform.ruleset import RuleSet
from kejia.workbench.dialogue.referents import said_places


def undecided(rules: RuleSet, drs: DRS, referent: str, substrate: Substrate | None
              ) -> str | None:
    """Why a referent placed by an undecidable relation cannot be found, or None."""
    known = {f.name for f in (substrate or default_substrate()).fluents} | {"samelocation"}
    for word, place in said_places(drs, referent):
        fluent = rules.lexicon.prepositions[word].locative
        if fluent not in known:
            landmark = " ".join(a.word for a in drs.box.conditions if isinstance(a, Atom)
                                and a.kind in ("noun", "name") and a.args == (place,))
            return (f"I cannot tell what is {word} the {landmark or 'thing named'}: the world "
                    f"records where things are (on, in, at a place, and left or right of "
                    f"each other where it gives positions), not what is {word} what")
    return None
