"""Which taught sentences an answer depends on, from one program instead of one question each.

As for a plan (why_task.py), every taught sentence's rules (and the facts of the things it
introduced) are guarded by an external ``kejia_on(i)``, and the world, the knowledge and
the question are grounded once. The state at time 0 is deterministic (one answer set),
so leaving out a sentence whose rules concluded nothing in it (``kejia_used``) changes
nothing; each sentence that did conclude something is switched off in turn and the
solver asked again (no grounding): the atoms an answer is read from say whether the
answer changed.

A sentence that moved a thing, or made one the question's descriptions may mean (its
absence changes what "the red cup" is), is asked again without it, as before.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field

import clingo

from kejia.kb.store import Entry
from kejia.kb.world import World
from kejia.planner.compose import compose
from kejia.planner.solving import Limits, Solver
from kejia.planner.substrate import Substrate, default_substrate
from kejia.transform.engine import Translation
from kejia.workbench.dialogue import reach
from kejia.workbench.dialogue.answers import _PLACING
from kejia.workbench.dialogue.snapshot import Knowledge
from kejia.workbench.dialogue.why_task import ON, USED, _guarded, _used

# what an answer is read from (answers.py): the answers, where things are, a board's ends
SHOWN = ("answer/1", "endof/2", f"{USED}/2")  # and holds/2 of the placing fluents
READ = [("answer/1", ""), ("endof/2", ""), *(("holds/2", f"{r}/2") for r in _PLACING)]


@dataclass
class Found:
    """The atoms of the answer with every sentence, and without each one that changes them."""

    first: set[clingo.Symbol] | None = None
    without: dict[int, set[clingo.Symbol] | None] = field(default_factory=dict)
    again: list[int] = field(default_factory=list)  # to ask again without it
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
    guarded: list[tuple[int, Translation, set[str]]] = []
    for entry, knowledge in items:
        fresh = {p.thing for p in knowledge.placements
                 if p.sorts and p.thing not in base.things and placed_by[p.thing] == 1}
        if len(fresh) < len(knowledge.placements) or fresh & named:
            found.again.append(entry.id)
        else:
            guarded.append((entry.id, knowledge.translation, fresh))
    solver = _grounded(world, question, guarded, substrate, limits)
    for ident, _, _ in guarded:
        _switch(solver, ident, True)
    first = solver.first_model(shown=True)
    found.first = _answer_atoms(first)
    used = sorted({s.arguments[0].number for s in first or () if s.name == USED}
                  & _read(items, question, substrate))
    found.checked = len(guarded) - len(used)  # those that concluded nothing: unchanged
    for ident in used:
        if limits.expired():
            found.complete = False
            return found
        _switch(solver, ident, False)
        other = _answer_atoms(solver.first_model(shown=True))
        _switch(solver, ident, True)
        found.checked += 1
        if other != found.first:
            found.without[ident] = other
    return found


def _read(items: Sequence[tuple[Entry, Knowledge]], question: Translation,
          substrate: Substrate | None) -> set[int]:
    """The sentences whose rules the answer's atoms may depend on (reach.py).

    Every one that places things (its facts are the world's), and those upstream of what
    an answer is read from.
    """
    ids = [e.id for e, _ in items]
    placing = {e.id for e, k in items if k.placements}
    try:
        return placing | {ids[n] for n in reach.depended_on(
            [k.translation for _, k in items], question, READ, substrate)}
    except reach.Unknown:
        return set(ids)


def _answer_atoms(atoms: set[clingo.Symbol] | None) -> set[clingo.Symbol] | None:
    return None if atoms is None else {a for a in atoms if a.name != USED}


def _switch(solver: Solver, ident: int, on: bool) -> None:
    solver.control.assign_external(clingo.Function(ON, [clingo.Number(ident)]), on)


def _grounded(world: World, question: Translation,
              guarded: list[tuple[int, Translation, set[str]]], substrate: Substrate | None,
              limits: Limits) -> Solver:
    """The world, the question and every guarded sentence, grounded at time 0."""
    parts = compose([question], substrate)
    base, state = list(parts.base), list(parts.state)
    base.append(f"#external {ON}(I) : kejia_taught(I).")
    owner: dict[str, int] = {}
    for ident, translation, fresh in guarded:
        base.append(f"kejia_taught({ident}).")
        owner.update({thing: ident for thing in fresh})
        mine = compose([translation], substrate)
        base += [_guarded(line, ident) for line in mine.base]
        base += [u for line in mine.base for u in _used(line, ident, "base")]
        state += [_guarded(line, ident) for line in mine.state]
        state += [u for line in mine.state for u in _used(line, ident, "t")]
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
    solver.add("base", [], "#show.\n" + "".join(f"#show {signature}." for signature in SHOWN))
    solver.add("state", ["t"], "".join(  # where things are: not every fluent of time 0
        f"#show holds({r}(X,Y),t) : holds({r}(X,Y),t)." for r in _PLACING))
    solver.ground([("base", []), ("state", [clingo.Number(0)])])
    return solver
