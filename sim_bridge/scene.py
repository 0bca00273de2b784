"""A pybullet scene of a world file: rooms, walls, doors, furniture, boards, things, people.

Built from kb/world.py's World and sim_bridge/layout.py's Layout with the dimensions of
rules/sim/household.yaml. Static bodies (mass 0): the floor, walls, doors, furniture and
people, an appliance's door and parts (door_of/2, control_of/2 in the world's facts: a
lid across its open top, controls and displays against its front; its state machine and
what its displays show: sim_bridge/appliance.py); the robot's base is
moved kinematically; things and boards are dynamic, so
physics decides whether something falls. Fixed time step and solver iterations: the same
world gives the same run.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, cast

import clingo

from kejia.kb.predicates import Container, Hands, Holds, Person, Speaker
from kejia.kb.world import World
from kejia.sim_bridge._pybullet import bullet_client
from kejia.sim_bridge.appliance import display_facts, initial_state, show
from kejia.sim_bridge.dimensions import Dimensions, SimError, Sized, load_dimensions
from kejia.sim_bridge.layout import Layout, Vec2, initial_places, lay_out

Pose = tuple[tuple[float, float, float], tuple[float, float, float, float]]


def appliance_facts(world: World, predicate: str) -> dict[str, str]:
    """The world's own facts `predicate(Part,Appliance)` (door_of/2, control_of/2)."""
    found: dict[str, str] = {}
    for text in world.extra:
        try:
            term = clingo.parse_term(text.strip().rstrip("."))
        except RuntimeError:  # not a plain atom (a pool, an interval): no part named
            continue
        if term.type == clingo.SymbolType.Function and term.positive \
                and term.name == predicate and len(term.arguments) == 2:
            found[str(term.arguments[0])] = str(term.arguments[1])
    return found


@dataclass
class Scene:
    """The pybullet client and which body is what."""

    world: World
    dims: Dimensions
    layout: Layout
    client: Any
    floor: int = -1
    robot: int = -1
    bodies: dict[str, int] = field(default_factory=dict)  # furniture, boards, things, people, doors
    kinds: dict[str, str] = field(default_factory=dict)  # id → furniture|board|thing|person|door
    containers: set[str] = field(default_factory=set)
    half: dict[str, tuple[float, float, float]] = field(default_factory=dict)  # half extents
    hands: int = 1
    held: dict[int, str] = field(default_factory=dict)  # hand → thing
    grips: dict[str, int] = field(default_factory=dict)  # thing → constraint id
    given: dict[str, tuple[str, tuple[float, float, float]]] = field(default_factory=dict)
    # thing → the person holding it, and where
    put_down: set[str] = field(default_factory=set)  # things put on the floor on purpose
    robot_yaw: float = 0.0
    walls: list[int] = field(default_factory=list)
    buttons: dict[str, float] = field(default_factory=dict)  # button → its cap's top at rest
    door_closed_pose: dict[str, tuple[Vec2, float]] = field(default_factory=dict)
    # faults (sim_bridge/faults.py): things whose next grasp slips, and those that slipped;
    # doors that will not open
    slipping: set[str] = field(default_factory=set)
    slipped: set[str] = field(default_factory=set)
    stuck: set[str] = field(default_factory=set)
    # buttons whose next presses do not take, by how many more (inf: every press), and
    # how many presses of each did not take
    ignoring: dict[str, float] = field(default_factory=dict)
    ignored: dict[str, int] = field(default_factory=dict)
    # an appliance (a container with a door of its own, door_of/2 in the world's facts):
    # its door, a hinged lid across its open top, by its poses closed and open; its parts
    # (the door, controls, displays) fixed against it, each → the appliance
    lids: dict[str, tuple[Pose, Pose]] = field(default_factory=dict)
    parts: dict[str, str] = field(default_factory=dict)
    # the appliances' own state machine (sim_bridge/appliance.py): control → appliance,
    # door → appliance, a thing's sort, the states that hold (heating(microwave1)), and
    # what each display shows: (display, reading, state)
    controls: dict[str, str] = field(default_factory=dict)
    doors_of: dict[str, str] = field(default_factory=dict)
    sorts: dict[str, str] = field(default_factory=dict)
    states: set[str] = field(default_factory=set)
    shows: list[tuple[str, str, str]] = field(default_factory=list)

    @property
    def names(self) -> dict[int, str]:
        """Body id → name."""
        return {body: name for name, body in self.bodies.items()}

    def step(self, count: int = 1) -> None:
        """Advance the simulation by `count` fixed steps."""
        for _ in range(count):
            self.client.stepSimulation()

    def settle(self) -> int:
        """Step until every dynamic body is at rest (or the step budget ends); steps taken."""
        speed, needed = self.dims.num("physics", "rest_speed"), self.dims.int("physics",
                                                                               "rest_steps")
        calm = 0
        dynamic = [b for n, b in self.bodies.items() if self.kinds[n] in ("thing", "board")]
        for taken in range(1, self.dims.int("physics", "settle_max_steps") + 1):
            self.client.stepSimulation()
            moving = False
            for body in dynamic:
                linear, angular = self.client.getBaseVelocity(body)
                if max(map(abs, linear)) > speed or max(map(abs, angular)) > speed:
                    moving = True
                    break
            calm = 0 if moving else calm + 1
            if calm >= needed:
                return taken
        return self.dims.int("physics", "settle_max_steps")

    def position(self, name: str) -> tuple[float, float, float]:
        """The base position of a body by name (the robot is 'agent')."""
        body = self.robot if name == "agent" else self.bodies[name]
        return tuple(self.client.getBasePositionAndOrientation(body)[0])  # type: ignore[return-value]

    def close(self) -> None:
        """Disconnect the client."""
        self.client.disconnect()


def build_scene(world: World, dims: Dimensions | None = None) -> Scene:
    """The scene of `world`, settled (things at rest where the world file puts them)."""
    dims = dims or load_dimensions()
    layout = lay_out(world, dims)
    client = bullet_client()
    client.setGravity(0, 0, dims.num("physics", "gravity"))
    client.setPhysicsEngineParameter(fixedTimeStep=dims.num("physics", "time_step"),
                                     numSolverIterations=dims.int("physics",
                                                                  "solver_iterations"),
                                     deterministicOverlappingPairs=1)
    scene = Scene(world, dims, layout, client)
    scene.hands = next((cast(int, f.count) for f in world.facts if isinstance(f, Hands)), 1)
    scene.containers = {str(f.name) for f in world.facts if isinstance(f, Container)}
    scene.controls = appliance_facts(world, "control_of")
    scene.doors_of = appliance_facts(world, "door_of")
    scene.sorts = {str(s["id"]): str(s.get("sort")) for s in world.data.get("objects") or []}
    scene.shows = display_facts(world)
    scene.states = initial_state(world)
    _Builder(scene).build()
    show(scene)  # each display lit as the appliance's state at time 0 says
    scene.settle()
    return scene


class _Builder:
    def __init__(self, scene: Scene) -> None:
        self.scene, self.p, self.dims = scene, scene.client, scene.dims
        self.rows: dict[str, float] = {}  # furniture → where along it the next thing stands

    def box(self, half: tuple[float, float, float], centre: tuple[float, float, float],
            yaw: float, color: Any, mass: float = 0.0, friction: float | None = None) -> int:
        shape = self.p.createCollisionShape(self.p.GEOM_BOX, halfExtents=half)
        visual = self.p.createVisualShape(self.p.GEOM_BOX, halfExtents=half, rgbaColor=color)
        body = self.p.createMultiBody(mass, shape, visual, centre,
                                      self.p.getQuaternionFromEuler((0, 0, yaw)))
        if friction is not None:
            self.p.changeDynamics(body, -1, lateralFriction=friction)
        return int(body)

    def open_box(self, half: tuple[float, float, float], centre: tuple[float, float, float],
                 yaw: float, color: Any, wall: float, mass: float = 0.0,
                 friction: float | None = None) -> int:
        """A box with no top: a floor and four walls (a container)."""
        hx, hy, hz = half
        parts = [((hx, hy, wall / 2), (0, 0, -hz + wall / 2)),
                 ((wall / 2, hy, hz), (-hx + wall / 2, 0, 0)),
                 ((wall / 2, hy, hz), (hx - wall / 2, 0, 0)),
                 ((hx, wall / 2, hz), (0, -hy + wall / 2, 0)),
                 ((hx, wall / 2, hz), (0, hy - wall / 2, 0))]
        g = self.p.GEOM_BOX
        shape = self.p.createCollisionShapeArray([g] * 5, halfExtents=[h for h, _ in parts],
                                                 collisionFramePositions=[o for _, o in parts])
        visual = self.p.createVisualShapeArray([g] * 5, halfExtents=[h for h, _ in parts],
                                               visualFramePositions=[o for _, o in parts],
                                               rgbaColors=[color] * 5)
        body = self.p.createMultiBody(mass, shape, visual, centre,
                                      self.p.getQuaternionFromEuler((0, 0, yaw)))
        if friction is not None:
            self.p.changeDynamics(body, -1, lateralFriction=friction)
        return int(body)

    def add(self, name: str, kind: str, body: int, half: tuple[float, float, float]) -> None:
        self.scene.bodies[name], self.scene.kinds[name], self.scene.half[name] = body, kind, half

    def build(self) -> None:
        d, layout = self.dims, self.scene.layout
        plane = self.p.createCollisionShape(self.p.GEOM_PLANE)
        self.scene.floor = int(self.p.createMultiBody(0, plane, -1, (0, 0, 0)))
        self.p.changeDynamics(self.scene.floor, -1, lateralFriction=d.num("things", "friction"))
        height, thick = d.num("room", "wall_height"), d.num("room", "wall_thickness")
        for wall in layout.walls:
            self.scene.walls.append(self.box((wall.length / 2 + thick / 2, thick / 2, height / 2),
                     (wall.centre[0], wall.centre[1], height / 2),
                     math.atan2(wall.tangent[1], wall.tangent[0]), d.color("wall")))
        self.doors()
        for piece in layout.pieces.values():
            half = (piece.size[0] / 2, piece.size[1] / 2, piece.size[2] / 2)
            centre = (piece.centre[0], piece.centre[1], half[2])
            color = d.get("furniture", "color")
            friction = d.num("furniture", "friction")
            body = self.open_box(half, centre, piece.yaw, color, d.num("furniture",
                                 "container_wall"), friction=friction) if piece.container \
                else self.box(half, centre, piece.yaw, color, friction=friction)
            self.add(piece.name, "furniture", body, half)
        for board in layout.boards.values():
            length = d.num("board", "length")
            half = (length / 2, d.num("board", "width") / 2, d.num("board", "thickness") / 2)
            middle = board.point(length / 2)
            body = self.box(half, (middle[0], middle[1], board.top_of_host + half[2]),
                            math.atan2(board.axis[1], board.axis[0]), d.get("board", "color"),
                            d.num("board", "mass"), d.num("board", "friction"))
            self.add(board.name, "board", body, half)
        self.agents()
        self.things()

    def doors(self) -> None:
        d = self.dims
        width, thick, height = d.num("door", "width"), d.num("door", "thickness"), \
            d.num("door", "height")
        open_doors = {str(cast(clingo.Symbol, f.fluent).arguments[0])
                      for f in self.scene.world.facts if isinstance(f, Holds) and f.time == 0
                      and cast(clingo.Symbol, f.fluent).name == "open"}
        for name, passage in self.scene.layout.passages.items():
            # closed: across the passage; open: swung about its hinge into the first room
            yaw = math.atan2(passage.normal[1], passage.normal[0]) + math.pi / 2
            self.scene.door_closed_pose[name] = (passage.centre, yaw)
            body = self.box((width / 2, thick / 2, height / 2),
                            (passage.centre[0], passage.centre[1], height / 2), yaw,
                            d.color("door"))
            self.add(name, "door", body, (width / 2, thick / 2, height / 2))
            if name in open_doors:
                swing(self.scene, name, True)

    def agents(self) -> None:
        d, layout, world = self.dims, self.scene.layout, self.scene.world
        places = initial_places(world)
        robot_at = places.get("agent", ("at", world.rooms[0]))[1]
        radius, height = d.num("robot", "radius"), d.num("robot", "height")
        shape = self.p.createCollisionShape(self.p.GEOM_CYLINDER, radius=radius, height=height)
        visual = self.p.createVisualShape(self.p.GEOM_CYLINDER, radius=radius, length=height,
                                          rgbaColor=d.color("robot"))
        x, y = layout.stands[robot_at]
        self.scene.robot = int(self.p.createMultiBody(0, shape, visual, (x, y, height / 2)))
        self.scene.robot_yaw = facing(self.scene, robot_at)
        people = [str(f.name) for f in world.facts if isinstance(f, Person | Speaker)]
        pr, ph = d.num("person", "radius"), d.num("person", "height")
        crowd: dict[str, int] = {}
        for person in sorted(set(people)):
            if person not in places:
                continue  # whereabouts unknown: not in the scene
            place = places[person][1]
            x, y = person_spot(self.scene, place, crowd.get(place, 0))
            crowd[place] = crowd.get(place, 0) + 1
            pshape = self.p.createCollisionShape(self.p.GEOM_CYLINDER, radius=pr, height=ph)
            pvisual = self.p.createVisualShape(self.p.GEOM_CYLINDER, radius=pr, length=ph,
                                               rgbaColor=d.color("person"))
            body = int(self.p.createMultiBody(0, pshape, pvisual, (x, y, ph / 2)))
            self.add(person, "person", body, (pr, pr, ph / 2))

    def things(self) -> None:
        d, world = self.dims, self.scene.world
        places = initial_places(world)
        specs = {str(s["id"]): s for s in world.data.get("objects") or []}
        tops: dict[str, float] = {}  # what stands on a thing waits for it
        order = sorted(specs, key=lambda n: _depth(n, places))
        filled: dict[str, int] = {}
        button_sorts = set(d.get("button", "sorts"))
        doors = appliance_facts(world, "door_of")
        controls = appliance_facts(world, "control_of")
        appliances = set(doors.values())
        panel: dict[str, list[str]] = {}  # appliance → its controls and displays, in order
        # things on a piece of furniture stand in one row along it, centred, each as wide
        # as it is (a row of mixed sizes does not overlap)
        spacing = d.num("things", "spacing")
        widths: dict[str, float] = {}
        for name in order:
            if places[name][1] in self.scene.layout.pieces:
                widths[places[name][1]] = widths.get(places[name][1], -spacing) \
                    + 2 * self.half_of(name, specs[name])[0] + spacing
        self.rows = {target: -width / 2 for target, width in widths.items()}
        for name in order:
            spec = specs[name]
            how, target = places[name]
            if target in appliances and name in doors:
                self.lid(name, target)
                continue
            if target in appliances and how == "on":
                panel.setdefault(target, []).append(name)
                continue
            if str(spec.get("sort")) in button_sorts:
                self.button(name, places[name], filled, tops)
                continue
            sized = self.sized_of(name, spec)
            half = self.half_of(name, spec)
            how, target = places[name]
            x, y, base = self.spot_for(how, target, filled, half, tops)
            centre = (x, y, base + half[2] + 0.001)
            color, friction = d.color(spec.get("color")), d.num("things", "friction")
            body = self.open_box(half, centre, 0.0, color, d.num("things", "container_wall"),
                                 sized.mass, friction) if name in self.scene.containers \
                else self.box(half, centre, 0.0, color, sized.mass, friction)
            self.add(name, "thing", body, half)
            tops[name] = base + 2 * half[2]
            if how == "at" and target in self.scene.layout.rooms:
                self.scene.put_down.add(name)  # on the floor by the world's word: not fallen
        for appliance, names in panel.items():
            self.panel(appliance, names, controls)

    def front(self, appliance: str) -> tuple[float, float]:
        """The side of an appliance the robot stands at: towards its furniture's stand."""
        places = initial_places(self.scene.world)
        seen = appliance
        while seen in places and seen not in self.scene.layout.pieces:
            seen = places[seen][1]
        x, y, _ = self.scene.position(appliance)
        sx, sy = self.scene.layout.stands.get(seen, (x, y - 1.0))
        dx, dy = sx - x, sy - y
        return (math.copysign(1.0, dx), 0.0) if abs(dx) > abs(dy) \
            else (0.0, math.copysign(1.0, dy) if dy else -1.0)

    def lid(self, door: str, appliance: str) -> None:
        """An appliance's door: a slab across its open top, hinged at the back edge.

        Closed, it lies on the top (what is put in lands on it); open, it stands upright
        behind the back wall. Fixed (mass 0): only open and close move it.
        """
        d, p = self.dims, self.p
        thick = d.num("appliance", "door_thickness")
        (lx, ly, _), (hx, hy, hz) = p.getAABB(self.scene.bodies[appliance])
        cx, cy = (lx + hx) / 2, (ly + hy) / 2
        fx, fy = self.front(appliance)
        half = ((hx - lx) / 2, (hy - ly) / 2, thick / 2)
        closed: Pose = ((cx, cy, hz + thick / 2), (0.0, 0.0, 0.0, 1.0))
        # upright: turned about the hinge's axis, behind the back wall, its foot at the top
        depth = half[1] if fy else half[0]
        back = depth + thick / 2 + d.num("appliance", "door_gap")
        turn = (math.pi / 2, 0.0, 0.0) if fy else (0.0, math.pi / 2, 0.0)
        opened: Pose = ((cx - fx * back, cy - fy * back, hz + depth),
                        tuple(p.getQuaternionFromEuler(turn)))  # type: ignore[assignment]
        body = self.box(half, closed[0], 0.0, d.color("door"))
        self.add(door, "lid", body, half)
        self.scene.lids[door] = (closed, opened)
        self.scene.parts[door] = appliance
        if door in {str(cast(clingo.Symbol, f.fluent).arguments[0])
                    for f in self.scene.world.facts if isinstance(f, Holds) and f.time == 0
                    and cast(clingo.Symbol, f.fluent).name == "open"}:
            swing_lid(self.scene, door, True)

    def panel(self, appliance: str, names: list[str], controls: dict[str, str]) -> None:
        """Controls (buttons) and displays in a row against the appliance's front, fixed."""
        d, p = self.dims, self.p
        (lx, ly, lz), (hx, hy, hz) = p.getAABB(self.scene.bodies[appliance])
        cx, cy = (lx + hx) / 2, (ly + hy) / 2
        fx, fy = self.front(appliance)
        tx, ty = -fy, fx  # along the front
        spacing = d.num("things", "spacing")
        sizes = [d.get("button", "size") if name in controls else d.get("appliance",
                 "display_size") for name in names]
        width = sum(s[0] for s in sizes) + spacing * (len(sizes) - 1)
        along = -width / 2
        face = (hx - lx) / 2 if fx else (hy - ly) / 2
        z = lz + (hz - lz) * d.num("appliance", "panel_height")
        for name, (w, depth, height) in zip(names, sizes, strict=True):
            along += w / 2
            out = face + depth / 2 + d.num("appliance", "door_gap")
            half = (w / 2, depth / 2, height / 2) if fy else (depth / 2, w / 2, height / 2)
            x, y = cx + fx * out + tx * along, cy + fy * out + ty * along
            if name in controls:
                body = self.box(half, (x, y, z + d.num("button", "travel")), 0.0,
                                d.get("button", "color"))
                self.add(name, "button", body, half)
                self.scene.buttons[name] = z + d.num("button", "travel") + half[2]
            else:
                body = self.box(half, (x, y, z), 0.0, d.get("appliance", "display_color"))
                self.add(name, "part", body, half)
            self.scene.parts[name] = appliance
            along += w / 2 + spacing

    def sized_of(self, name: str, spec: dict[str, Any]) -> Sized:
        """A thing's box and mass by its size (a small container: an open box)."""
        size = str(spec.get("size", "small"))
        if name in self.scene.containers and size == "small":
            size = "container"  # an open box things fit in
        return self.dims.sized("things", size, "small")

    def half_of(self, name: str, spec: dict[str, Any]) -> tuple[float, float, float]:
        """The half extents of a thing or a button's cap."""
        if str(spec.get("sort")) in set(self.dims.get("button", "sorts")):
            width, depth, height = self.dims.get("button", "size")
            return width / 2, depth / 2, height / 2
        size = self.sized_of(name, spec).size
        return size[0] / 2, size[1] / 2, size[2] / 2

    def button(self, name: str, place: tuple[str, str], filled: dict[str, int],
               tops: dict[str, float]) -> None:
        """A button: a fixed cap its travel above its support, pressed down by push."""
        d = self.dims
        width, depth, height = d.get("button", "size")
        half = (width / 2, depth / 2, height / 2)
        x, y, base = self.spot_for(place[0], place[1], filled, half, tops)
        base += d.num("button", "travel")  # the gap a press closes (routines.push)
        body = self.box(half, (x, y, base + half[2]), 0.0, d.get("button", "color"))
        self.add(name, "button", body, half)
        self.scene.buttons[name] = base + height
        tops[name] = base + height

    def spot_for(self, how: str, target: str, filled: dict[str, int],
                 half: tuple[float, float, float], tops: dict[str, float]
                 ) -> tuple[float, float, float]:
        """Where a thing starts: on a surface in a row, on a board's end, in a container."""
        layout, d = self.scene.layout, self.dims
        count = filled.get(target, 0)
        filled[target] = count + 1
        for board in layout.boards.values():
            if target in board.ends:
                lo, hi = board.ends[target]
                x, y = board.point((lo + hi) / 2)
                return x, y, board.top_of_host + d.num("board", "thickness")
        if target in layout.pieces:
            piece = layout.pieces[target]
            along = self.rows[target] + half[0]
            self.rows[target] += 2 * half[0] + d.num("things", "spacing")
            along = max(-piece.size[0] / 2 + half[0], min(piece.size[0] / 2 - half[0], along))
            x = piece.centre[0] + piece.tangent[0] * along
            y = piece.centre[1] + piece.tangent[1] * along
            floor = d.num("furniture", "container_wall") if piece.container else piece.size[2]
            return x, y, floor
        if target in tops:  # on or in another thing
            cx, cy, _ = self.scene.position(target)
            inside = how == "in"
            base = (tops[target] - 2 * self.scene.half[target][2]
                    + d.num("things", "container_wall")) if inside else tops[target]
            return cx, cy, base
        if target in layout.rooms:
            room = layout.rooms[target].centre
            return room[0] + 0.5 + 0.2 * count, room[1] - 0.5, 0.0
        raise SimError(f"{self.scene.world.source}: no place {target!r} for a thing in the scene")


def _depth(name: str, places: dict[str, tuple[str, str]]) -> int:
    depth, seen = 0, name
    while seen in places and places[seen][1] in places and depth < 50:
        seen, depth = places[seen][1], depth + 1
    return depth


def facing(scene: Scene, place: str) -> float:
    """The yaw of the robot standing at `place`: towards the furniture, else as it is."""
    piece = scene.layout.pieces.get(place)
    if piece is None and place in scene.layout.boards:
        piece = scene.layout.pieces[scene.layout.boards[place].host]
    if piece is None:
        return scene.robot_yaw
    return math.atan2(-piece.normal[1], -piece.normal[0])


def person_spot(scene: Scene, place: str, index: int = 0) -> Vec2:
    """Where the `index`-th person at `place` stands.

    Beside its stand point (on the side clear of other furniture), or near a room's
    middle; people at one place stand `person.spacing` apart.
    """
    d, layout = scene.dims, scene.layout
    spacing = d.num("person", "spacing") * index
    if place in layout.rooms:
        ox, oy = d.get("person", "in_room_offset")
        cx, cy = layout.rooms[place].centre
        return cx + ox, cy + oy + spacing
    x, y = layout.stands[place]
    piece = layout.pieces.get(place)
    tangent = piece.tangent if piece is not None else (1.0, 0.0)
    beside = d.num("person", "beside") + spacing
    sides = [(x + tangent[0] * beside * sign, y + tangent[1] * beside * sign)
             for sign in (1, -1)]

    def clearance(spot: Vec2) -> float:  # from the nearest other piece's footprint
        others = [math.dist(spot, o.centre) - max(o.size[:2]) / 2
                  for o in layout.pieces.values() if o.name != place]
        return min(others, default=math.inf)
    # beside the stand point, on the side clear of other furniture (a corner's neighbour)
    return max(sides, key=clearance) if clearance(sides[0]) < d.num("person", "radius") \
        else sides[0]


def swing(scene: Scene, door: str, opened: bool) -> None:
    """Put a door's slab across its passage (closed), or open.

    Open, it lies flat against the wall beside the opening, on the first room's side,
    where no way through the room crosses it.
    """
    (cx, cy), yaw = scene.door_closed_pose[door]
    half, thick, height = scene.half[door]
    body = scene.bodies[door]
    if opened:
        normal = scene.layout.passages[door].normal
        inward = scene.dims.num("room", "wall_thickness") / 2 + thick
        cx += math.cos(yaw) * 2 * half - normal[0] * inward
        cy += math.sin(yaw) * 2 * half - normal[1] * inward
    scene.client.resetBasePositionAndOrientation(
        body, (cx, cy, height), scene.client.getQuaternionFromEuler((0, 0, yaw)))


def swing_lid(scene: Scene, door: str, opened: bool) -> None:
    """Put an appliance's door across its top (closed), or upright behind it (open)."""
    position, orientation = scene.lids[door][1 if opened else 0]
    scene.client.resetBasePositionAndOrientation(scene.bodies[door], position, orientation)
