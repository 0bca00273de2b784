"""Answers to questions, in words, from the knowledge at time 0.

The question's ASP (``answer(X) :- holds(samelocation(Y,X),0), book(Y).``) reads places
the paper's way, as "in the same place", so it answers with everything in the book's
room. The user asked where the book is: the answer names the places the book stands
on, in or at, and falls back to the room when the knowledge says no more. The words are
templates of the dialogue's language (``answer_*`` and ``place_*`` in rules/replies/).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import clingo

from kejia.grammar.drs import DRS, Atom
from kejia.kb.predicates import EndOf, instances
from kejia.kb.world import World
from kejia.workbench.dialogue.templates import Templates, replies
from kejia.workbench.dialogue.verbalise import noun

_PLACING = ("on", "in", "at", "with")


def placings(atoms: Iterable[clingo.Symbol]) -> set[tuple[str, str, str]]:
    """(relation, thing, place) for each ``holds(on(T,P),0)`` and the like."""
    found = set()
    for atom in atoms:
        if atom.name == "holds" and len(atom.arguments) == 2 \
                and str(atom.arguments[1]) == "0":
            fluent = atom.arguments[0]
            if fluent.type == clingo.SymbolType.Function and fluent.name in _PLACING \
                    and len(fluent.arguments) == 2:
                found.add((fluent.name, str(fluent.arguments[0]), str(fluent.arguments[1])))
    return found


@dataclass(frozen=True)
class Answer:
    """The answer in words, the things it names, and whether it knew (not "no")."""

    text: str
    things: list[str]
    known: bool = True


def answer(drs: DRS, answers: list[str], atoms: set[clingo.Symbol] | None,
           world: World, described: dict[str, set[str]], lang: str = "en") -> Answer:
    """What the robot answers; `described` maps the question's referents to world things."""
    return answer_of(drs, answers, placings(atoms or ()), ends(atoms or ()), world, described,
                     lang)


def answer_of(drs: DRS, answers: list[str], placed: set[tuple[str, str, str]],
              parts: set[tuple[str, str]], world: World, described: dict[str, set[str]],
              lang: str = "en") -> Answer:
    """`answer` from the atoms already read (`placings`, `ends`), in `lang`.

    "Why?" reads one model, then says the answers of many that differ from it in a few atoms.
    """
    text, things = _in_words(drs, answers, placed, parts, world, described, replies(lang))
    return Answer(text, things, bool(things))


def _in_words(drs: DRS, answers: list[str], placed: set[tuple[str, str, str]],
              parts: set[tuple[str, str]], world: World, described: dict[str, set[str]],
              say: Templates) -> tuple[str, list[str]]:
    if drs.kind == "yesno":
        exactly = _placed_exactly(drs, placed, parts, described)
        yes = "yes" in answers if exactly is None else exactly
        return (say("answer_yes"), ["yes"]) if yes else (say("answer_no"), [])
    asked = drs.questioned or ""
    others = [n for n in described if n != asked]
    if drs.kind == "where":
        # The thing asked about is where the question's place is ("Where is the door of the
        # microwave?": at(x2,x3) — the door, not the microwave it is of).
        subject = next((c.args[0] for c in drs.box.conditions if isinstance(c, Atom)
                        and len(c.args) == 2 and c.args[1] == asked and c.args[0] in others),
                       others[0] if others else "")
        phrase = _phrase(drs, subject)
        exact = sorted({(r, p) for r, t, p in placed if t in described.get(subject, ())
                        and p in answers})
        if exact:
            return (say("answer_where", thing=phrase, places=say("and").join(
                _at(world, r, p, say) for r, p in exact)), [p for _, p in exact])
        rooms = [a for a in answers if a in world.rooms]
        if rooms:
            return say("answer_where", thing=phrase, places=say("or").join(
                _at(world, "at", r, say) for r in rooms)), rooms
        return say("answer_where_unknown", thing=phrase[:1].lower() + phrase[1:]), []
    landmarks = {p for n in others for p in described.get(n, ())}
    landmarks |= {part for part, whole in parts if whole in landmarks}  # a board's ends
    relation = next((c.word for c in drs.box.conditions if isinstance(c, Atom)
                     and c.kind == "relation" and c.args and c.args[0] == asked), "at")
    there = sorted({t for r, t, p in placed if p in landmarks and t in answers
                    and t not in ("agent", "user")
                    and (r == relation or "at" in (r, relation) and p in world.rooms
                         or relation == "at")})
    # Things only taught to be there ("There is a cup on the table.": cup_1) are not in the
    # world file, so only samelocation places them.
    said = sorted(a for a in answers if a not in world.things and a not in world.rooms
                  and a not in ("agent", "user") and landmarks)
    place = _phrase(drs, others[0]).lower() if others else say("there")
    where = place_said(say, relation, place)
    if not there and not said:
        return say("answer_nothing", where=where), []
    names = _nouns(world, [*there, *said], say)
    listed = [*(names[t] for t in there),
              *(say("answer_told", name=names[t]) for t in said)]
    return (say("answer_there", where=where[:1].upper() + where[1:],
                things=_listing(listed, say)), there + said)


def ends(atoms: Iterable[clingo.Symbol]) -> set[tuple[str, str]]:
    """(part, whole) for each ``endof(E,B)``: a thing on an end is on the board."""
    return {(str(e.end), str(e.board)) for e in instances(EndOf, atoms)}


def _placed_exactly(drs: DRS, placed: set[tuple[str, str, str]], parts: set[tuple[str, str]],
                    described: dict[str, set[str]]) -> bool | None:
    """"Is the red can on the table?" about one thing and one place: is it there exactly?

    None when the question is about something else (an attribute, an indefinite).
    """
    relations = [c for c in drs.box.conditions if isinstance(c, Atom)
                 and c.kind == "relation" and len(c.args) == 2]
    if not relations or not all(len(described.get(n, ())) == 1 for c in relations
                                for n in c.args):
        return None
    for relation in relations:
        thing, place = (next(iter(described[n])) for n in relation.args)
        spots = {place} | {part for part, whole in parts if whole == place}
        if not any(t == thing and p in spots and _same(r, relation.word) for r, t, p in placed):
            return False
    return True


def _same(placed: str, said: str) -> bool:
    """Whether a placement fits the preposition said: at(jim,kitchen) is "in the kitchen"."""
    return placed == said or said == "at" or (placed, said) == ("at", "in")


def _phrase(drs: DRS, name: str) -> str:
    referent = drs.referents.get(name)
    phrase = referent.phrase if referent is not None else "it"
    return phrase[:1].upper() + phrase[1:]


_GENERIC = {"object", "person", "surface", "container", "door", "end", "small", "medium",
            "large", "furniture", "room"}


def spot_words(world: World, place: str, say: Templates) -> str:
    """A place in words, without a preposition: "桌子", "木板伸出的一端" (an end by its board)."""
    board = next((str(f.board) for f in world.facts if isinstance(f, EndOf)
                  and str(f.end) == place), None)
    if board is None:
        return noun(world, say, place)
    kind = "answer_end_out" if world.has("sticking_out", place) else "answer_end"
    return say(kind, end=place, board=board, whole=noun(world, say, board))


def _at(world: World, relation: str, place: str, say: Templates) -> str:
    """"in the living room", "on the table (table1)": a place in words, with its id."""
    if place in world.rooms:
        return say("place_in", place=say("answer_the", name=_name(place, say)))
    board = next((str(f.board) for f in world.facts if isinstance(f, EndOf)
                  and str(f.end) == place), None)
    if board is not None:  # "on end1, the sticking-out end of board1"
        kind = "answer_end_out" if world.has("sticking_out", place) else "answer_end"
        return place_said(say, relation, say(kind, end=place, board=board,
                                          whole=noun(world, say, board)))
    sorts = sorted(p for p, t in world.unary if t == place and p not in _GENERIC | {place})
    if not sorts:
        return place_said(say, relation, place)
    return place_said(say, relation, say("answer_sorted", id=place, name=say(
        "answer_the", name=_name(sorts[0], say))))


def place_said(say: Templates, relation: str, place: str) -> str:
    """"on the table": a place after its preposition (``place_on``, … in the templates)."""
    key = f"place_{relation}"
    if key in say.replies:
        return say(key, place=place)
    return say("place_other", relation=relation, place=place)


def _name(thing: str, say: Templates) -> str:
    """An id in words: the language's word for it, else its letters ("red can")."""
    return say.words.get(thing) or thing.replace("_", " ")


def _nouns(world: World, things: list[str], say: Templates) -> dict[str, str]:
    """Each thing by its noun ("blue can", "蓝色的罐子"); things said alike by their letters."""
    said = {t: noun(world, say, t) for t in things}
    alike = {n for n in said.values() if list(said.values()).count(n) > 1}
    return {t: _name(t, say) if n in alike else n for t, n in said.items()}


def _listing(names: list[str], say: Templates) -> str:
    if len(names) == 1:
        return names[0]
    return say("list_separator").join(names[:-1]) + say("and") + names[-1]
