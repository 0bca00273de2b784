"""Superlatives as ASP: "the heaviest fruit on the bookcase", "the three biggest objects".

An adjective with ``ranks: M`` in the lexicon (``heaviest: {ranks: weight, most: true}``)
picks, among the things its phrase describes, those that fewer than N others of the same
description outrank by the measure M (the world's facts ``measure(O,M,V)``); N is 1, or
the size of the group ("the three heaviest": 3). The comparison class is the phrase's own
description (its nouns, other adjectives and where it is said to be, at time 0), so "the
heaviest fruit on the bookcase" is compared with the fruit on the bookcase only. The rank
is a negated auxiliary predicate: ``outranked_heaviest_fruit_on_bookcase(X)`` holds when N
distinct things of the description have a greater weight than X.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from kejia.grammar.drs import Atom
from kejia.grammar.lexicon import Lexicon
from kejia.transform import terms
from kejia.transform.terms import BodyItem, Cmp, Fn, Lit, Node, Term, Var

if TYPE_CHECKING:
    from kejia.transform.interpret import Interpretation

_DESCRIBING = ("noun", "name", "adjective", "relation")
# The world model's names (kejia.kb.predicates Measure and Portable), which the
# transformation layer does not import: measure(O,weight,N), object(O).
_MEASURE, _THING = "measure", "object"


def ranked(interpretation: Interpretation, atom: Atom, atoms: list[Atom]) -> list[BodyItem]:
    """The literals of a superlative `atom`, given all the sentence's atoms."""
    lexicon = interpretation.lexicon
    adjective = lexicon.adjectives[atom.word]
    referent = atom.args[0]
    own = interpretation.term(referent)
    group = next((len(a.args) for a in atoms if a.kind == "ordered" and referent in a.args), 1)
    value = terms.var(f"M__{referent[1:]}")
    measure = terms.literal(_MEASURE, [own, terms.const(adjective.ranks or ""), value])
    description = _description(atoms, referent, lexicon)
    literals = [lit for a in description for lit in interpretation.literals(
        a, terms.number(0), "locative" if a.kind == "relation" else None)]
    body: list[BodyItem] = [measure]
    rivals: list[Var] = []
    for index in range(1, group + 1):
        rival = terms.var(f"O__{referent[1:]}_{index}")
        better = terms.var(f"V__{referent[1:]}_{index}")
        body += [_renamed(lit, own, rival) for lit in literals]
        body += [terms.literal(_MEASURE, [rival, terms.const(adjective.ranks or ""), better]),
                 terms.compare(better, ">" if adjective.most else "<", value)]
        if rivals:
            body.append(terms.compare(rivals[-1], "<", rival))
        rivals.append(rival)
    name = _name(adjective.predicate, description, referent, lexicon, group)
    head = terms.literal(name, [own])
    if name not in {r.head.atom.name for r in interpretation.aux_rules if r.head}:
        interpretation.aux_rules.append(terms.rule(head, body))
    # a thing without the measure is never outranked: the world cannot rule it out
    return [terms.literal(_THING, [own]), terms.literal(name, [own], negated=True)]


def _description(atoms: list[Atom], referent: str, lexicon: Lexicon) -> list[Atom]:
    """The atoms that describe `referent` (but its superlatives), and its places' own atoms."""
    own = [a for a in atoms if a.kind in _DESCRIBING and not a.claim and a.args[0] == referent
           and not (a.kind == "adjective" and lexicon.adjectives[a.word].ranks)]
    landmarks = {a.args[1] for a in own if a.kind == "relation"}
    return own + [a for a in atoms if a.kind in _DESCRIBING and not a.claim
                  and len(a.args) == 1 and a.args[0] in landmarks]


def _renamed(literal: BodyItem, own: Term, rival: Var) -> BodyItem:
    """A literal about the ranked thing, said of a rival instead."""
    if isinstance(literal, Lit):
        return _renamed_node(literal, own, rival)
    if isinstance(literal, Cmp):
        return _renamed_node(literal, own, rival)
    return literal


def _renamed_node(node: Node, own: Term, rival: Var) -> Node:
    if isinstance(own, Var):
        return terms.substitute(node, {own.name: rival})
    if isinstance(own, Fn):  # a thing the user picked ("the red one"): its constant
        return terms.rename_constants(node, {own.name: rival})
    return node


def _name(predicate: str, description: list[Atom], referent: str, lexicon: Lexicon,
          group: int) -> str:
    """``outranked_heaviest_fruit_on_bookcase``: read off the superlative and description."""
    parts = [predicate] if group == 1 else [f"{predicate}_{group}"]
    for atom in description:
        if atom.args[0] != referent and atom.kind != "noun":
            continue
        if atom.kind == "noun":
            parts.append(lexicon.nouns[atom.word].sort or "thing")
        elif atom.kind == "adjective":
            parts.append(lexicon.adjectives[atom.word].predicate)
        elif atom.kind == "relation":
            parts.append(atom.word.replace(" ", "_"))
    return "outranked_" + "_".join(dict.fromkeys(parts))
