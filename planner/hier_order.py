"""The order of a macro plan's steps improved by local search (planner/hierarchical.py).

The macro level's optimisation stops long before its optimum: the order of fourteen
trips is a travelling salesman's problem, and each of its conflicts costs the grounded
program's propagation. Here the macro steps found are re-ordered instead, in Python,
where trying an order costs microseconds: each order is substituted as the planner
substitutes it — a goto to where the robot stands dropped, the closed doors on a goto's
route (hier_routes) opened on the way from the room before them — and its length is
the number of primitive steps. An order is kept only if every step's conditions hold
in it: its `pre` (inertial fluents; `_` matches anything) and the `holds(F)` of its
`where` that its bindings fix (the thing still where the macro takes it from), with
effects and deletes applied in turn. A door on a route is opened the last time the
robot was in a room it joins, if it was in one (one step, not a goto there and back).
Moves: a step moved elsewhere, two swapped, a run reversed, a trip done in another of
its orders; where none of those shortens the plan, two neighbouring steps moved
elsewhere together; until nothing shortens it. An order tried shares its first steps
with the best so far: its run resumes from the state recorded there, and stops as soon
as it cannot be shorter (the actions so far and those the steps left add in any order).
The result is checked against the flat model like every plan (hier_check); if that
fails, the macro level's own order is used.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Sequence
from dataclasses import dataclass, field

from kejia.planner.hier_compile import AGENT_PREFIX, MOVE
from kejia.planner.macros import Method

_VARIABLE = re.compile(r"\b(?:[A-Z][A-Za-z0-9_']*|_)(?![A-Za-z0-9_'(])")
ROUNDS = 10  # passes at most (each tries every move once, keeping each improvement)


@dataclass(frozen=True)
class Item:
    """A macro step to order: its method and bound variables (None: a primitive)."""

    action: str
    method: Method | None
    values: dict[str, str]
    # other methods of the same task with the same `where` and `pre` (the same trip, its
    # subtasks in another order): the same values bind them, and local search tries them
    siblings: tuple[Method, ...] = ()


@dataclass(frozen=True)
class Home:
    """What an order's length depends on, read from the grounded macro level."""

    start: str  # the robot's spot at time 0
    room_of: dict[str, str]  # spot → room
    routes: dict[tuple[str, str], tuple[tuple[str, str], ...]]  # closed doors, from room
    state: frozenset[str]  # the inertial fluents at time 0, as terms
    inertial: frozenset[str]  # the names of inertial fluents
    opener: str  # the action that opens a door ("" without routes)


def bind(term: str, values: dict[str, str]) -> str:
    """`term` with its variables replaced by their values (others left as they are)."""
    return re.sub(r"\b[A-Z][A-Za-z0-9_']*", lambda m: values.get(m.group(0), m.group(0)),
                  term)


@functools.cache
def _pattern(term: str) -> re.Pattern[str]:
    """A fluent term as a pattern: `_` and unbound variables match any constant."""
    parts = _VARIABLE.split(term)
    return re.compile("[^,()]+".join(re.escape(p) for p in parts) + r"\Z")




def _name(term: str) -> str:
    return term.partition("(")[0].strip()


@dataclass(frozen=True)
class _Bound:
    """An item's conditions, subtasks and effects with its values filled in (once)."""

    action: str
    primitive: bool
    item: int  # the item it binds (its siblings bind the same)
    # (fluent, whether it must hold, the fluents it matches when it has a variable or
    # `_`: of all that can ever hold, so a check is a set intersection, not a scan)
    checks: tuple[tuple[str, bool, frozenset[str] | None], ...]
    # (action, goto target or None, the target's room or "")
    subtasks: tuple[tuple[str, str | None, str], ...]
    deletes: tuple[tuple[str, frozenset[str] | None], ...]
    effects: tuple[str, ...]

    @functools.cached_property
    def fixed(self) -> int:
        """The fewest actions it adds in any order.

        Every subtask but the first goto (dropped where the robot stands already) and
        the gotos to where the robot is then.
        """
        if self.primitive:
            return 1
        count, at = 0, None
        for _, spot, _ in self.subtasks:
            if spot is None:
                count += 1
            elif at is None:
                at = spot
            elif spot != at:
                count, at = count + 1, spot
        return count


def _universe(items: Sequence[Item], home: Home) -> frozenset[str]:
    """Every fluent that can hold in some order: time 0's and the items' effects."""
    found = set(home.state)
    for item in items:
        for method in (item.method, *item.siblings):
            if method is not None:
                found.update(bind(e, item.values) for e in method.effects)
    return frozenset(found)


def _bound(item: Item, home: Home, universe: frozenset[str], number: int = 0,
           method: Method | None = None) -> _Bound:
    method = method or item.method

    def _open(term: str) -> frozenset[str] | None:
        if not _VARIABLE.search(term):
            return None
        pattern = _pattern(term)
        return frozenset(f for f in universe if pattern.match(f))

    if method is None:
        target = re.fullmatch(rf"{MOVE}\((.*)\)", item.action)
        spot = target.group(1) if target is not None else None
        return _Bound(item.action, True, number, (),
                      ((item.action, spot, _room(home, spot)),), (), ())
    values = item.values
    checks = []
    for condition in method.pre:
        negated = condition.startswith("not ")
        fluent = bind(condition.removeprefix("not ").strip(), values)
        if _name(fluent) in home.inertial:
            checks.append((fluent, not negated, _open(fluent)))
    for literal in method.where:
        found = re.fullmatch(r"holds\((.*)\)", literal)
        if found is not None and not found.group(1).startswith(AGENT_PREFIX):
            fluent = bind(found.group(1), values)
            if _name(fluent) in home.inertial:
                checks.append((fluent, True, _open(fluent)))
    subtasks = []
    for subtask in method.subtasks:
        action = bind(subtask, values)
        target = re.fullmatch(rf"{MOVE}\((.*)\)", action)
        spot = target.group(1) if target is not None else None
        subtasks.append((action, spot, _room(home, spot)))
    return _Bound(item.action, False, number, tuple(checks), tuple(subtasks),
                  tuple((d, _open(d)) for d in (bind(d, values) for d in method.deletes)
                        if not d.startswith(AGENT_PREFIX)),
                  tuple(e for e in (bind(e, values) for e in method.effects)
                        if not e.startswith(AGENT_PREFIX)))


def _room(home: Home, spot: str | None) -> str:
    """The room of a goto's target (a room is its own), "" for no goto."""
    return "" if spot is None else home.room_of.get(spot, spot)


def simulate(items: Sequence[Item], home: Home) -> list[str] | None:
    """The primitive actions of `items` in this order, or None if a condition fails."""
    universe = _universe(items, home)
    return _run([_bound(item, home, universe) for item in items], home)


@dataclass
class _Trace:
    """A run of an order recorded, so a run of an order with the same first steps resumes.

    `states[k]`: the state before step k (where the robot is, its room, the doors opened,
    the fluents, the number of actions and of early openings, the rooms' last visits);
    `actions` and `early`: the run's actions and openings before they are merged.
    """

    states: list[tuple[str, str, frozenset[str], frozenset[str], int, int,
                       tuple[tuple[str, int], ...]]] = field(default_factory=list)
    actions: list[str] = field(default_factory=list)
    early: list[tuple[int, str]] = field(default_factory=list)


def _run(items: Sequence[_Bound], home: Home, limit: int | None = None,
         trace: _Trace | None = None, same: int = 0, record: _Trace | None = None
         ) -> list[str] | None:
    """The primitive actions of `items` in this order, or None if a condition fails.

    With `limit`, None too when they come to `limit` actions or more: an order no shorter
    than the best so far is given up as soon as that is certain. With `trace` (a run of
    an order whose first `same` steps are these), the run resumes after those steps;
    `record` is filled with this run's trace.
    """
    most = limit if limit is not None else -1
    room_of, routes, opener = home.room_of, home.routes, home.opener
    if trace is not None and same:
        here, room, was_opened, was, done, openings, seen = trace.states[same]
        opened, state, visits = set(was_opened), set(was), dict(seen)
        actions, early = trace.actions[:done], trace.early[:openings]
    else:
        same, here, opened, state = 0, home.start, set[str](), set(home.state)
        room = room_of.get(here, here)  # the room of `here`
        actions = []
        # A door is best opened when the robot is in a room it joins anyway: where it was
        # last in each room (the number of actions done then), and the openings put there.
        visits = {room: 0}
        early = []
    # what the steps not yet run add in any order (all but gotos), to give up early
    rest = sum(item.fixed for item in items[same:]) if most >= 0 else 0
    for number in range(same, len(items)):
        item = items[number]
        if 0 <= most <= len(actions) + len(early) + rest:
            return None
        if record is not None:
            record.states.append((here, room, frozenset(opened), frozenset(state),
                                  len(actions), len(early), tuple(visits.items())))
        rest -= item.fixed
        if item.primitive:
            _, target, target_room = item.subtasks[0]
            actions.append(item.action)
            if target is not None:
                here, room = target, target_room
                visits[room] = len(actions)
            elif opener and _name(item.action) == opener:
                opened.add(item.action[len(opener) + 1:-1])
            continue
        for fluent, wanted, matching in item.checks:
            holds = fluent in state if matching is None else not matching.isdisjoint(state)
            if holds != wanted:
                return None
        for action, spot, spot_room in item.subtasks:
            if spot is None:
                actions.append(action)
                continue
            for door, side in routes.get((room, spot_room), ()):
                if door in opened:
                    continue
                opened.add(door)
                if room != side:
                    if side in visits:  # opened when the robot was there before
                        early.append((visits[side], f"{opener}({door})"))
                        continue
                    actions.append(f"{MOVE}({side})")
                    here = room = side
                    visits[room] = len(actions)
                actions.append(f"{opener}({door})")
            if spot == here:
                continue
            here, room = spot, spot_room
            actions.append(action)
            visits[room] = len(actions)
        for delete, matching in item.deletes:
            if matching is None:
                state.discard(delete)
            else:
                state -= matching
        state.update(item.effects)
    if 0 <= most <= len(actions) + len(early):
        return None
    if record is not None:
        record.actions, record.early = list(actions), list(early)
    for at, opening in sorted(early, key=lambda e: e[0], reverse=True):
        actions.insert(at, opening)
    return actions


def improve(items: list[Item], home: Home) -> list[str] | None:
    """The shortest substitution found by moving, swapping and reversing steps.

    Each order tried shares its first steps with the best so far (up to the first step
    a move changes): its run resumes from the best order's recorded state there.
    """
    universe = _universe(items, home)
    order = [_bound(item, home, universe, n) for n, item in enumerate(items)]
    others = [[_bound(item, home, universe, n, m) for m in item.siblings if m != item.method]
              for n, item in enumerate(items)]
    trace = _Trace()
    first = _run(order, home, record=trace)
    if first is None:
        return None
    best: list[str] = first

    def better(candidate: list[_Bound], same: int) -> list[str] | None:
        """The candidate's actions if shorter than the best (its trace then recorded)."""
        nonlocal trace
        if _run(candidate, home, len(best), trace, same) is None:
            return None
        trace = _Trace()
        return _run(candidate, home, record=trace)

    def one_pass(pairs: bool) -> bool:
        """Whether a move shortened the plan, each tried once and each improvement kept.

        `pairs`: only moves of two steps together.
        """
        nonlocal best, order
        improved = False
        for i in range(len(order)):
            for other in () if pairs else others[order[i].item]:  # the trip, reordered
                candidate = [*order[:i], other, *order[i + 1:]]
                found = better(candidate, i)
                if found is not None:
                    others[other.item] = [*(o for o in others[other.item] if o is not other),
                                          order[i]]
                    best, order, improved = found, candidate, True
                    break
            for j in range(len(order)):
                if i == j:
                    continue
                for candidate in _moves(order, i, j, pairs):
                    found = better(candidate, min(i, j))
                    if found is not None:
                        best, order, improved = found, candidate, True
                        break
        return improved

    # two steps are moved together only where no single move shortens the plan (a
    # thing and the one lying on it, fetched one after the other, both elsewhere)
    for _ in range(ROUNDS):
        if not one_pass(pairs=False) and not one_pass(pairs=True):
            break
    return best


def _moves(order: list[_Bound], i: int, j: int, pairs: bool = False) -> list[list[_Bound]]:
    """Step i moved before position j; i and j swapped; the run i..j reversed.

    With `pairs`: steps i and i + 1 moved together to position j instead.
    """
    if pairs:
        if i + 1 >= len(order) or j == i + 1:
            return []
        pair, rest = order[i:i + 2], order[:i] + order[i + 2:]
        at = j if j < i else j - 1
        return [rest[:at] + pair + rest[at:]]
    moved = order[:i] + order[i + 1:]
    moved.insert(j, order[i])
    found = [moved]
    if i < j:
        swapped = list(order)
        swapped[i], swapped[j] = swapped[j], swapped[i]
        found += [swapped, order[:i] + order[i:j + 1][::-1] + order[j + 1:]]
    return found
