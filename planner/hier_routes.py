"""Routes through the door graph, precomputed for the macro level (planner/hierarchical.py).

A goto of a macro whose target is behind closed doors opens them on the way: for each
closed door on the route, a goto into the room it is opened from (none when the robot
is already there) and the opening. Which doors those are is not left to the search: the
routes between every two rooms are computed once, here, over the world's door graph
(networkx shortest paths, a closed door weighing more than an open one), and given to
the macro level as facts ``kejia_route(R1,R2,N,D,F)``: the N-th closed door on the route
from room R1 to room R2 is D, opened from room F. The macro's cost then counts those
steps (hier_compile.route_rules), so the order chosen weighs the doors each trip opens.
"""

from __future__ import annotations

import clingo

from kejia.planner.macros import Routes

ROUTE = "kejia_route"
DOOR = "kejia_door"  # kejia_door(N,D,F,RP,t): a trip from room RP opens D, from F
CLOSED_WEIGHT = 100  # a closed door costs steps (open it, maybe a goto); an open one none


Route = tuple[tuple[str, str], ...]  # the closed doors in order, each with its room


def routes_between(control: clingo.Control, routes: Routes) -> dict[tuple[str, str], Route]:
    """The closed doors (at time 0) on the route between every two rooms, in order."""
    import networkx  # lazily: only the hierarchical planner pays for the import

    atoms = control.symbolic_atoms
    graph = networkx.Graph()
    for atom in atoms.by_signature(routes.connects, 3):
        door, a, b = atom.symbol.arguments
        opened = atoms[clingo.Function("holds", [clingo.Function(routes.open, [door]),
                                                 clingo.Number(0)])]
        closed = opened is None or not opened.is_fact
        graph.add_edge(str(a), str(b), door=str(door), weight=CLOSED_WEIGHT if closed else 1,
                       closed=closed)
    found: dict[tuple[str, str], Route] = {}
    for start, paths in networkx.all_pairs_dijkstra_path(graph):
        for end, path in paths.items():
            edges = [(graph.edges[a, b], a) for a, b in zip(path, path[1:], strict=False)]
            found[start, end] = tuple((e["door"], a) for e, a in edges if e["closed"])
    return found


def route_facts(found: dict[tuple[str, str], Route]) -> str:
    """``kejia_route(R1,R2,N,D,F).``: the N-th closed door from R1 to R2 is D, from F."""
    return "\n".join(f"{ROUTE}({a},{b},{n},{door},{room})." for (a, b), route in found.items()
                     for n, (door, room) in enumerate(route, 1))
