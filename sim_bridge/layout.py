"""Where everything of a world stands, in metres: rooms, walls, doors, furniture, spots.

Pure geometry, no pybullet: rooms are squares on a grid, placed so that every door joins
two neighbouring cells (a small backtracking search over the door graph); a door is a
passage in the shared wall. Furniture stands along the walls in the slots of the
dimensions file, facing the room's middle; in front of each piece is its *stand point*,
where the robot stands to reach it (the planner's place). A board (furniture with ends)
lies on the furniture it is ``at``, one end past its edge when that end sticks out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import cast

import clingo

from kejia.kb.predicates import Beside, Connects, Container, EndOf, Holds, Located, Surface
from kejia.kb.world import World
from kejia.sim_bridge.dimensions import Dimensions, SimError

Vec2 = tuple[float, float]

_SIDES: dict[str, tuple[Vec2, Vec2, Vec2]] = {  # side → (start corner, tangent, inward normal)
    "south": ((-1.0, -1.0), (1.0, 0.0), (0.0, 1.0)),
    "east": ((1.0, -1.0), (0.0, 1.0), (-1.0, 0.0)),
    "north": ((1.0, 1.0), (-1.0, 0.0), (0.0, -1.0)),
    "west": ((-1.0, 1.0), (0.0, -1.0), (1.0, 0.0)),
}
_STEPS: dict[str, tuple[int, int]] = {"east": (1, 0), "north": (0, 1), "west": (-1, 0),
                                      "south": (0, -1)}


@dataclass(frozen=True)
class RoomBox:
    """A room: its grid cell and middle."""

    name: str
    cell: tuple[int, int]
    centre: Vec2
    half: float

    def contains(self, x: float, y: float) -> bool:
        """Whether the point is inside this room's square."""
        return abs(x - self.centre[0]) <= self.half and abs(y - self.centre[1]) <= self.half


@dataclass(frozen=True)
class Passage:
    """A door's opening in the wall between two rooms; `normal` crosses it."""

    door: str
    rooms: tuple[str, str]
    centre: Vec2
    normal: Vec2  # from rooms[0] towards rooms[1]


@dataclass(frozen=True)
class Wall:
    """One straight piece of wall (a box): its middle, length along `tangent`."""

    centre: Vec2
    length: float
    tangent: Vec2


@dataclass(frozen=True)
class Piece:
    """A piece of furniture: a box against a wall (or a board lying on its host)."""

    name: str
    sort: str
    room: str
    centre: Vec2
    tangent: Vec2  # its width's direction (along the wall)
    normal: Vec2  # from its back towards the room
    size: tuple[float, float, float]
    stand: Vec2  # where the robot stands to reach it
    surface: bool
    container: bool
    beacon: bool = False

    @property
    def yaw(self) -> float:
        """Its rotation about the vertical."""
        return math.atan2(self.tangent[1], self.tangent[0])


@dataclass(frozen=True)
class Board:
    """A plank on its host: from `start` along `axis`; each end is a stretch of it."""

    name: str
    host: str
    start: Vec2  # the inner end (on the host)
    axis: Vec2
    top_of_host: float
    ends: dict[str, tuple[float, float]]  # end → (from, to) metres along the axis
    sticking_out: tuple[str, ...]

    def point(self, along: float) -> Vec2:
        """The point `along` metres from the plank's inner end."""
        return (self.start[0] + self.axis[0] * along, self.start[1] + self.axis[1] * along)


@dataclass
class Layout:
    """Everything's place: rooms, walls, passages, furniture, boards, stand points."""

    rooms: dict[str, RoomBox]
    walls: list[Wall]
    passages: dict[str, Passage]
    pieces: dict[str, Piece]
    boards: dict[str, Board]
    stands: dict[str, Vec2] = field(default_factory=dict)  # place → the robot's stand point

    def room_at(self, x: float, y: float) -> str | None:
        """The room the point is in (None: outside every room)."""
        return next((r.name for r in self.rooms.values() if r.contains(x, y)), None)


def lay_out(world: World, dims: Dimensions) -> Layout:
    """The layout of `world` with the dimensions `dims` (SimError when it cannot fit)."""
    size = dims.num("room", "size")
    cells = _place_rooms(world)
    rooms = {name: RoomBox(name, cell, (cell[0] * size, cell[1] * size), size / 2)
             for name, cell in cells.items()}
    passages = _passages(world, rooms)
    walls = _walls(rooms, passages, dims)
    pieces, boards = _furniture(world, rooms, dims)
    stands: dict[str, Vec2] = {name: room.centre for name, room in rooms.items()}
    for name, piece in pieces.items():
        stands[name] = piece.stand
    for name, board in boards.items():  # a board and its ends: reached from its host's place
        stands[name] = stands[board.host]
        for end in board.ends:
            stands[end] = stands[board.host]
    return Layout(rooms, walls, passages, pieces, boards, stands)


def _doors(world: World) -> list[tuple[str, str, str]]:
    """(door, room, room) once per door."""
    seen: dict[str, tuple[str, str, str]] = {}
    for fact in world.facts:
        if isinstance(fact, Connects) and str(fact.door) not in seen:
            seen[str(fact.door)] = (str(fact.door), str(fact.source), str(fact.target))
    return sorted(seen.values())


def _place_rooms(world: World) -> dict[str, tuple[int, int]]:
    """A grid cell per room, every door joining neighbouring cells (backtracking)."""
    neighbours: dict[str, list[str]] = {room: [] for room in world.rooms}
    for _, a, b in _doors(world):
        neighbours[a].append(b)
        neighbours[b].append(a)
    order: list[str] = []  # breadth first from each unplaced room, in the file's order
    for root in world.rooms:
        queue = [root] if root not in order else []
        while queue:
            room = queue.pop(0)
            if room not in order:
                order.append(room)
                queue += [n for n in neighbours[room] if n not in order]
    cells: dict[str, tuple[int, int]] = {}
    budget = [20000]  # tries: a door graph no grid can hold fails quickly, not forever

    def place(index: int) -> bool:
        if index == len(order):
            return True
        budget[0] -= 1
        if budget[0] < 0:
            return False
        room = order[index]
        placed = [cells[n] for n in neighbours[room] if n in cells]
        if placed:
            x, y = placed[0]
            options = [(x + dx, y + dy) for dx, dy in _STEPS.values()]
        else:  # a new component: beyond everything placed, with a gap of one cell
            x = max((c[0] for c in cells.values()), default=-2) + 2
            options = [(x, 0)]
        used = set(cells.values())
        for cell in options:
            if cell in used or any(abs(cell[0] - p[0]) + abs(cell[1] - p[1]) != 1
                                   for p in placed):
                continue
            cells[room] = cell
            if place(index + 1):
                return True
            del cells[room]
        return False

    if not place(0):
        raise SimError(f"{world.source}: the rooms cannot be laid out on a grid with every "
                       "door between neighbouring rooms (each room has at most four "
                       "neighbours, and rooms joined in a triangle cannot all touch)")
    return cells


def _passages(world: World, rooms: dict[str, RoomBox]) -> dict[str, Passage]:
    passages: dict[str, Passage] = {}
    walls_used: dict[frozenset[str], str] = {}
    for door, a, b in _doors(world):
        pair = frozenset((a, b))
        if pair in walls_used:
            raise SimError(f"{world.source}: doors {walls_used[pair]!r} and {door!r} both join "
                           f"{a} and {b}; the scene has one passage per wall")
        walls_used[pair] = door
        ca, cb = rooms[a].centre, rooms[b].centre
        length = math.dist(ca, cb)
        passages[door] = Passage(door, (a, b), ((ca[0] + cb[0]) / 2, (ca[1] + cb[1]) / 2),
                                 ((cb[0] - ca[0]) / length, (cb[1] - ca[1]) / length))
    return passages


def _walls(rooms: dict[str, RoomBox], passages: dict[str, Passage], dims: Dimensions
           ) -> list[Wall]:
    """Each cell side once; a side with a passage is two pieces beside the opening."""
    size, opening = dims.num("room", "size"), dims.num("door", "width")
    by_pair = {frozenset(p.rooms): p for p in passages.values()}
    at_cell = {room.cell: room for room in rooms.values()}
    walls: list[Wall] = []
    for room in rooms.values():
        for side, (corner, tangent, normal) in _SIDES.items():
            step = _STEPS[side]
            other = at_cell.get((room.cell[0] + step[0], room.cell[1] + step[1]))
            if other is not None and other.name < room.name:
                continue  # built from the other room
            middle = (room.centre[0] + corner[0] * room.half + tangent[0] * room.half,
                      room.centre[1] + corner[1] * room.half + tangent[1] * room.half)
            passage = by_pair.get(frozenset((room.name, other.name))) if other else None
            if passage is None:
                walls.append(Wall(middle, size, tangent))
                continue
            piece = (size - opening) / 2
            for sign in (-1, 1):
                shift = sign * (opening / 2 + piece / 2)
                walls.append(Wall((middle[0] + tangent[0] * shift, middle[1] + tangent[1] * shift),
                                  piece, tangent))
            del normal
    return walls


def _furniture(world: World, rooms: dict[str, RoomBox], dims: Dimensions
               ) -> tuple[dict[str, Piece], dict[str, Board]]:
    data = {str(spec["id"]): spec for spec in world.data.get("furniture") or []}
    located = {str(f.thing): str(f.room) for f in world.facts if isinstance(f, Located)}
    beside = {str(f.thing): str(f.other) for f in world.facts if isinstance(f, Beside)}
    ends: dict[str, list[str]] = {}
    for fact in world.facts:
        if isinstance(fact, EndOf):
            ends.setdefault(str(fact.board), []).append(str(fact.end))
    containers = {str(f.name) for f in world.facts if isinstance(f, Container)}
    surfaces = {str(f.name) for f in world.facts if isinstance(f, Surface)}
    slots = [(side, fraction) for fraction in dims.get("room", "slots") for side in _SIDES]
    used: dict[str, int] = {}
    pieces: dict[str, Piece] = {}
    boards: dict[str, Board] = {}
    for name, spec in data.items():  # the file's order: a host is listed before its board
        room = located[name]
        if name in ends:
            boards[name] = _board(world, name, beside.get(name), ends[name], pieces, dims)
            continue
        sort = str(spec.get("sort", name))
        beacon = sort in dims.get("furniture", "beacons") or (
            name not in surfaces and name not in containers and sort not in dims.values[
                "furniture"])
        box = dims.sized("furniture", "beacon" if beacon else sort).size
        index = used.get(room, 0)
        if index >= len(slots):
            raise SimError(f"{world.source}:{world.lines.get(name, 0)}: room {room!r} has more "
                           f"furniture than its {len(slots)} slots (rules/sim: room.slots)")
        used[room] = index + 1
        pieces[name] = _against_wall(name, sort, rooms[room], slots[index], box, dims,
                                     surface=name in surfaces, container=name in containers,
                                     beacon=beacon)
        if name in beside and beside[name] in pieces:  # reached from its host's place
            host = pieces[beside[name]]
            pieces[name] = _moved_stand(pieces[name], host.stand)
    _check_overlaps(world, pieces)
    return pieces, boards


def _moved_stand(piece: Piece, stand: Vec2) -> Piece:
    return Piece(piece.name, piece.sort, piece.room, piece.centre, piece.tangent, piece.normal,
                 piece.size, stand, piece.surface, piece.container, piece.beacon)


def _against_wall(name: str, sort: str, room: RoomBox, slot: tuple[str, float],
                  box: tuple[float, float, float], dims: Dimensions, *, surface: bool,
                  container: bool, beacon: bool) -> Piece:
    side, fraction = slot
    corner, tangent, normal = _SIDES[side]
    along = -room.half + fraction * 2 * room.half
    wall = (room.centre[0] + corner[0] * room.half + tangent[0] * (along + room.half),
            room.centre[1] + corner[1] * room.half + tangent[1] * (along + room.half))
    depth = box[1]
    reach_in = depth / 2
    if beacon:  # the robot stands on a marker: it lies clear of the wall by the base's radius
        reach_in = max(reach_in, dims.num("robot", "radius"))
    inward = dims.num("room", "wall_thickness") / 2 + dims.num("room", "slot_depth_gap") \
        + reach_in
    centre = (wall[0] + normal[0] * inward, wall[1] + normal[1] * inward)
    front = depth / 2 + dims.num("robot", "stand_gap") + dims.num("robot", "radius")
    if beacon:  # a marker on the floor: the robot stands on it
        front = 0.0
    stand = (centre[0] + normal[0] * front, centre[1] + normal[1] * front)
    return Piece(name, sort, room.name, centre, tangent, normal, box, stand, surface,
                 container, beacon)


def _board(world: World, name: str, host_name: str | None, ends: list[str],
           pieces: dict[str, Piece], dims: Dimensions) -> Board:
    if host_name is None or host_name not in pieces:
        raise SimError(f"{world.source}:{world.lines.get(name, 0)}: board {name!r} must lie "
                       "on a piece of furniture listed before it (at: table1)")
    if len(ends) != 2:
        raise SimError(f"{world.source}:{world.lines.get(name, 0)}: board {name!r} has "
                       f"{len(ends)} ends; the scene's plank has two")
    host = pieces[host_name]
    sticking = tuple(e for e in sorted(ends) if world.has("sticking_out", e))
    if len(sticking) > 1:
        raise SimError(f"{world.source}:{world.lines.get(name, 0)}: both ends of {name!r} "
                       "stick out; a plank on a table can stick out at one end")
    length, end_length = dims.num("board", "length"), dims.num("board", "end_length")
    half_width = host.size[0] / 2
    outer = half_width + dims.num("board", "overhang") if sticking else length / 2
    inner = outer - length
    if sticking and inner > half_width:
        raise SimError(f"{dims.source}: board.overhang must be less than board.length")
    # across the host, near its front edge (the robot's side), so both ends are in reach
    across = host.size[1] / 2 - dims.num("board", "width") / 2 - dims.num("board", "inset")
    start = (host.centre[0] + host.tangent[0] * inner + host.normal[0] * across,
             host.centre[1] + host.tangent[1] * inner + host.normal[1] * across)
    other = next(e for e in sorted(ends) if e not in sticking)
    outer_end = sticking[0] if sticking else next(e for e in sorted(ends) if e != other)
    stretch = {other: (0.0, end_length), outer_end: (length - end_length, length)}
    return Board(name, host_name, start, host.tangent, host.size[2], stretch, sticking)


def _check_overlaps(world: World, pieces: dict[str, Piece]) -> None:
    """Two pieces of furniture in each other's way: a layout the dimensions cannot fit."""
    boxes = {}
    for name, p in pieces.items():
        hx = abs(p.tangent[0]) * p.size[0] / 2 + abs(p.normal[0]) * p.size[1] / 2
        hy = abs(p.tangent[1]) * p.size[0] / 2 + abs(p.normal[1]) * p.size[1] / 2
        boxes[name] = (p.centre[0] - hx, p.centre[1] - hy, p.centre[0] + hx, p.centre[1] + hy)
    names = sorted(boxes)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            ba, bb = boxes[a], boxes[b]
            if ba[0] < bb[2] and bb[0] < ba[2] and ba[1] < bb[3] and bb[1] < ba[3]:
                raise SimError(f"{world.source}: {a!r} and {b!r} overlap in the layout; "
                               "make the room larger or the furniture smaller in rules/sim")


def initial_places(world: World) -> dict[str, tuple[str, str]]:
    """Where each thing, person and the robot is at time 0: id → (at|on|in, place)."""
    found: dict[str, tuple[str, str]] = {}
    for fact in world.facts:
        if isinstance(fact, Holds) and fact.time == 0:
            symbol = cast(clingo.Symbol, fact.fluent)
            if symbol.name in ("at", "on", "in") and len(symbol.arguments) == 2:
                found[str(symbol.arguments[0])] = (symbol.name, str(symbol.arguments[1]))
    return found
