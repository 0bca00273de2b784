"""Which taught sentences an answer depends on, from one program and one search.

As for a plan (why_task.py), every taught sentence's rules (and the facts of the things it
introduced) are guarded, here by ``kejia_on(i)``, which holds unless ``kejia_off(i)`` is
chosen; the world, the knowledge and the question are grounded once. With nothing off,
the state at time 0 is deterministic (one answer set): the answer's atoms. Then exactly
one sentence is off, and clingo enumerates every answer set: one for each sentence
without which the knowledge still has one, showing only the answer atoms it lost or
gained. A sentence with no answer set leaves the knowledge without one (a constraint
fails without it).

The program with one sentence off is the program without that sentence's rules, so
what each answer set says is exactly what the question asked again without it would
read, however the sentence's rules reach the answer (through negation and inertia too),
from one search instead of a solve for each sentence that may matter. Should the
program not be deterministic (two answer sets where one was expected), every sentence
is asked again. A sentence that moved a thing, or made one the question's descriptions
may mean (its absence changes what "the red cup" is), or one things were put on or in,
is asked again without it, as before.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import clingo

from kejia.kb.predicates import Answer, instances
from kejia.kb.store import Entry
from kejia.kb.world import World
from kejia.planner.compose import compose
from kejia.planner.solving import Limits, OutOfTime, Solver
from kejia.planner.substrate import Substrate, default_substrate
from kejia.transform.engine import Translation
from kejia.workbench.dialogue.answers import _PLACING, ends, placings
from kejia.workbench.dialogue.snapshot import Knowledge
from kejia.workbench.dialogue.why_task import OFF, ON, _guarded

# what an answer is read from (answers.py): the answers, a board's ends, where things are
_READ = ["answer(X)", "endof(X,Y)", *(f"holds({r}(X,Y),0)" for r in _PLACING)]
_CHOICE = f"""
#external kejia_explore.
#external kejia_quiet.
1 {{ {OFF}(I) : kejia_taught(I) }} 1 :- kejia_explore.
{ON}(I) :- kejia_taught(I), not {OFF}(I).
#show {OFF}/1.
""" + "".join(f"#show {atom} : {atom}, not kejia_quiet.\n" for atom in _READ)


@dataclass(frozen=True)
class Change:
    """How the answer atoms without a sentence differ from those with every sentence."""

    lost: frozenset[clingo.Symbol]
    gained: frozenset[clingo.Symbol]


@dataclass(frozen=True)
class Read:
    """What an answer is read from (answers.py), taken out of the atoms once."""

    answers: frozenset[str] = frozenset()
    placed: frozenset[tuple[str, str, str]] = frozenset()
    parts: frozenset[tuple[str, str]] = frozenset()

    @classmethod
    def of(cls, atoms: Iterable[clingo.Symbol]) -> Read:
        """The answers, where things are and a board's ends, from a model's atoms."""
        atoms = list(atoms)
        return cls(frozenset(str(a.value) for a in instances(Answer, atoms)),
                   frozenset(placings(atoms)), frozenset(ends(atoms)))

    def changed(self, change: Change) -> Read:
        """What the answer is read from without a sentence (each atom reads as one item)."""
        lost, gained = Read.of(change.lost), Read.of(change.gained)
        return Read((self.answers - lost.answers) | gained.answers,
                    (self.placed - lost.placed) | gained.placed,
                    (self.parts - lost.parts) | gained.parts)


@dataclass
class Found:
    """The atoms of the answer with every sentence, and how each sentence's absence changes them.

    ``without[i]`` is None when the knowledge has no answer set without sentence i; a
    guarded sentence not in it changes nothing.
    """

    first: set[clingo.Symbol] | None = None
    without: dict[int, Change | None] = field(default_factory=dict)
    again: list[int] = field(default_factory=list)  # to ask again without it
    introduced: dict[int, frozenset[str]] = field(default_factory=dict)  # its new things
    checked: int = 0  # sentences decided here (the rest of the guarded ones: unchanged)
    complete: bool = True


def dependence(items: Sequence[tuple[Entry, Knowledge]], base: World, world: World,
               question: Translation, named: set[str], substrate: Substrate | None,
               limits: Limits) -> Found:
    """The sentences whose absence changes the atoms the answer is read from (see the module).

    `base` is the world file's world, `world` the world now; `named` the things the
    question's descriptions may mean.
    """
    found = Found()
    placed_by: dict[str, int] = {}
    for _, knowledge in items:
        for p in knowledge.placements:
            placed_by[p.thing] = placed_by.get(p.thing, 0) + 1
    places = {p.place for _, knowledge in items for p in knowledge.placements}
    guarded: list[tuple[int, Translation, set[str]]] = []
    for entry, knowledge in items:
        fresh = {p.thing for p in knowledge.placements
                 if p.sorts and p.thing not in base.things and placed_by[p.thing] == 1}
        # moved a thing, made one the question may mean, or one things were put on or in
        if len(fresh) < len(knowledge.placements) or fresh & (named | places):
            found.again.append(entry.id)
        else:
            guarded.append((entry.id, knowledge.translation, fresh))
            found.introduced[entry.id] = frozenset(fresh)
    solver = _grounded(world, question, guarded, substrate, limits)
    try:
        found.first = _first(solver)
        if guarded:
            _explore(solver, found, [ident for ident, _, _ in guarded])
    except OutOfTime:
        found.complete = False
    except _NotDeterministic:  # the search cannot tell: each sentence asked again
        found.again = [entry.id for entry, _ in items]
        found.without.clear()
        found.checked = 0
    return found


class _NotDeterministic(Exception):
    """Two answer sets where the time-0 program was to have at most one."""


def _first(solver: Solver) -> set[clingo.Symbol] | None:
    """The shown atoms of the one answer set with every sentence (None: there is none)."""
    models: list[set[clingo.Symbol]] = []
    solver.set_option("solve", "models", "2")
    result = solver.solve(lambda model: models.append(set(model.symbols(shown=True))))
    if result is None or result.interrupted:
        raise OutOfTime("no answer within the time limit")
    if len(models) > 1:
        raise _NotDeterministic
    return models[0] if models else None


def _explore(solver: Solver, found: Found, guarded: list[int]) -> None:
    """Fill `found.without` and `found.checked` from one enumeration (see the module).

    Each answer set has one sentence off and shows only the answer atoms it lost or
    gained: reading back a whole answer per sentence would cost more than the search.
    """
    first = found.first or set()
    lines = [f"kejia_first({s})." for s in first]
    for atom in _READ:
        lines += [f"#show kejia_lost({atom}) : kejia_first({atom}), not {atom}.",
                  f"#show kejia_gained({atom}) : {atom}, not kejia_first({atom})."]
    solver.add("kejia_first", [], "\n".join(lines))
    solver.ground([("kejia_first", [])])
    solver.set_option("solve", "models", "0")
    _external(solver, "kejia_quiet", True)
    _external(solver, "kejia_explore", True)
    kept: set[int] = set()
    twice: list[int] = []

    def keep(model: clingo.Model) -> bool:
        atoms = model.symbols(shown=True)
        off = next(a.arguments[0].number for a in atoms if a.name == OFF)
        if off in kept:  # (not raised here: from clingo's thread it arrives as an error)
            twice.append(off)
            return False
        kept.add(off)
        lost = frozenset(a.arguments[0] for a in atoms if a.name == "kejia_lost")
        gained = frozenset(a.arguments[0] for a in atoms if a.name == "kejia_gained")
        if lost or gained:
            found.without[off] = Change(lost, gained)
        return True

    result = solver.solve(keep)
    if twice:
        raise _NotDeterministic
    found.checked = len(kept)
    if result is None or result.interrupted:
        found.complete = False
        return
    if found.first is not None:  # (with none, a sentence that leaves none changes nothing)
        for ident in set(guarded) - kept:
            found.without[ident] = None  # no answer set without it
    found.checked = len(guarded)


def _external(solver: Solver, name: str, value: bool, *arguments: int) -> None:
    symbol = clingo.Function(name, [clingo.Number(a) for a in arguments])
    solver.control.assign_external(symbol, value)


def _grounded(world: World, question: Translation,
              guarded: list[tuple[int, Translation, set[str]]], substrate: Substrate | None,
              limits: Limits) -> Solver:
    """The world, the question and every guarded sentence, grounded at time 0."""
    parts = compose([question], substrate)
    base, state = list(parts.base), list(parts.state)
    base.append(_CHOICE)
    owner: dict[str, int] = {}
    for ident, translation, fresh in guarded:
        base.append(f"kejia_taught({ident}).")
        owner.update({thing: ident for thing in fresh})
        mine = compose([translation], substrate)
        base += [_guarded(line, ident) for line in mine.base]
        state += [_guarded(line, ident) for line in mine.state]
    kept = []
    pattern = re.compile(r"\b(" + "|".join(map(re.escape, owner)) + r")\b") if owner else None
    for line in world.asp().splitlines():
        match = pattern.search(line) if pattern is not None else None
        if match is None:
            kept.append(line)
        else:  # a thing a sentence introduced: its facts under that sentence's guard
            base.append(_guarded(line, owner[match.group(1)]))
    solver = Solver(limits)
    solver.add_substrate(substrate or default_substrate())
    solver.add("base", [], "\n".join(kept))
    solver.add("base", [], "\n".join(base))
    solver.add("state", ["t"], "\n".join(state))
    solver.ground([("base", []), ("state", [clingo.Number(0)])])
    return solver
