"""Spatial relations between things that the world may not decide ("the object above X").

A world of places records where things are (on, in, at a place) and, where it gives
positions along a piece of furniture, what is left or right of what (the substrate's
derived fluents ``left_of``/``right_of``). A phrase placed by a relation that no fluent of
the substrate decides (above, under, behind, on top of) gets a message naming it, from
the reply template ``undecided_relation`` in the sentence's language: a Chinese sentence
is answered with the words it said (盘子, 后面).
"""

from __future__ import annotations

from kejia.grammar.drs import DRS, Atom
from kejia.grammar.language import language_of
from kejia.planner.substrate import Substrate, default_substrate
from kejia.transform.ruleset import RuleSet
from kejia.workbench.dialogue.referents import said_places
from kejia.workbench.dialogue.templates import replies


def undecided(rules: RuleSet, drs: DRS, referent: str, substrate: Substrate | None
              ) -> str | None:
    """Why a referent placed by an undecidable relation cannot be found, or None."""
    known = {f.name for f in (substrate or default_substrate()).fluents} | {"samelocation"}
    for word, place in said_places(drs, referent):
        fluent = rules.lexicon.prepositions[word].locative
        if fluent not in known:
            if language_of(drs.text) == "zh":
                said = drs.referents.get(place)
                return replies("zh")("undecided_relation",
                                     relation=_said_relation(rules, drs.text, word),
                                     landmark=said.phrase if said else "")
            landmark = " ".join(a.word for a in drs.box.conditions if isinstance(a, Atom)
                                and a.kind in ("noun", "name") and a.args == (place,))
            return replies("en")("undecided_relation", relation=word,
                                 landmark=landmark or "thing named")
    return None


def _said_relation(rules: RuleSet, text: str, preposition: str) -> str:
    """The Chinese word of `text` that says `preposition` (后面 for behind), else itself."""
    from kejia.grammar.zh_lexicon import read_zh_lexicon

    words = [surface for surface, entry in read_zh_lexicon(rules.lexicon).words.items()
             if entry.english == preposition and surface in text]
    return max(words, key=len) if words else preposition
