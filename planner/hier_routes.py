"""Routes through the door graph, precomputed for the macro level (planner/hierarchical.py).

A goto of a macro whose target is behind closed doors opens them on the way: for each
closed door on the route, a goto into the room it is opened from (none when the robot
is already there) and the opening. Which doors those are is not left to the search: the
routes between every two rooms are computed once, here, over the world's door graph
(shortest paths, a closed door weighing more than an open one), and given to
the macro level as facts ``kejia_route(R1,R2,N,D,F)``: the N-th closed door on the route
from room R1 to room R2 is D, opened from room F. The macro's cost then counts those
steps (hier_compile.route_rules), so the order chosen weighs the doors each trip opens.
"""

from __future__ import annotations

import heapq

import clingo

from kejia.planner.macros import Routes

ROUTE = "kejia_route"
DOOR = "kejia_door"  # kejia_door(N,D,F,RP,t): a trip from room RP opens D, from F
CLOSED_WEIGHT = 100  # a closed door costs steps (open it, maybe a goto); an open one none


Route = tuple[tuple[str, str], ...]  # the closed doors in order, each with its room


def routes_between(control: clingo.Control, routes: Routes) -> dict[tuple[str, str], Route]:
    """The closed doors (at time 0) on the route between every two rooms, in order.

    Shortest paths over the door graph (Dijkstra from each room, heapq): a home has a
    few dozen rooms at most, and networkx's import alone costs about 0.2 s of CPU, a
    fifth of a whole `kejia plan` of the 47-step home.
    """
    atoms = control.symbolic_atoms
    doors: dict[str, list[tuple[str, str, bool]]] = {}  # room → (next room, door, closed)
    for atom in atoms.by_signature(routes.connects, 3):
        door, a, b = (str(x) for x in atom.symbol.arguments)
        opened = atoms[clingo.Function("holds", [clingo.Function(routes.open, [
            atom.symbol.arguments[0]]), clingo.Number(0)])]
        doors.setdefault(a, []).append((b, door, opened is None or not opened.is_fact))
    found: dict[tuple[str, str], Route] = {}
    for start in sorted(doors):
        for end, route in _shortest(doors, start).items():
            found[start, end] = route
    return found


def _shortest(doors: dict[str, list[tuple[str, str, bool]]], start: str
              ) -> dict[str, Route]:
    """From `start`, the closed doors on the cheapest route to every room (Dijkstra)."""
    best: dict[str, int] = {start: 0}
    route: dict[str, Route] = {start: ()}
    queue = [(0, start)]
    while queue:
        cost, room = heapq.heappop(queue)
        if cost > best[room]:
            continue
        for there, door, closed in sorted(doors.get(room, ())):
            step = cost + (CLOSED_WEIGHT if closed else 1)
            if step < best.get(there, step + 1):
                best[there] = step
                route[there] = route[room] + (((door, room),) if closed else ())
                heapq.heappush(queue, (step, there))
    return route


def route_facts(found: dict[tuple[str, str], Route]) -> str:
    """``kejia_route(R1,R2,N,D,F).``: the N-th closed door from R1 to R2 is D, from F."""
    return "\n".join(f"{ROUTE}({a},{b},{n},{door},{room})." for (a, b), route in found.items()
                     for n, (door, room) in enumerate(route, 1))
