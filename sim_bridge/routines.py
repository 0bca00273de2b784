"""The substrate's primitive actions as routines in the scene; each says what it observed.

A routine acts (moves the base, grips with a fixed constraint, places, swings a door) and
then steps the simulation until everything is at rest; success is read from the geometry
afterwards (sim_bridge/observe.py), never taken from what was intended.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import clingo

from kejia.sim_bridge.appliance import door_opened, press, readings
from kejia.sim_bridge.observe import (
    button_pressed,
    door_open,
    hand_point,
    lid_open,
    observe,
    place_of,
)
from kejia.sim_bridge.scene import Scene, facing, swing, swing_lid

Point = tuple[float, float, float]


@dataclass(frozen=True)
class Outcome:
    """What a routine did: whether what it should achieve is observed, and why not."""

    ok: bool
    detail: str = ""


def run_action(scene: Scene, action: str) -> Outcome:
    """Run one plan action (``put_on(red_can,table1)``) in the scene."""
    term = clingo.parse_term(action)
    args = [str(a) for a in term.arguments]
    routine = _ROUTINES.get(term.name)
    if routine is None:
        return Outcome(False, f"{term.name} is not simulated yet")
    return routine(scene, *args)


def goto(scene: Scene, place: str) -> Outcome:
    """Move the base along the door graph, through doors observed open, to `place`'s stand."""
    layout = scene.layout
    if place not in layout.stands:
        return Outcome(False, f"{place} is no place of the scene")
    start = scene.position("agent")[:2]
    here = layout.room_at(*start)
    there = layout.room_at(*layout.stands[place])
    route = _route(scene, here, there)
    if route is None:
        return Outcome(False, f"no way from {here} to {there} through open doors")
    points: list[tuple[float, float]] = []
    if place_of(scene, start) not in layout.rooms:
        points.append(layout.rooms[here].centre if here else start)  # away from the furniture
    for door, forward in route:
        passage = layout.passages[door]
        room = passage.rooms[0] if forward else passage.rooms[1]
        if points and room != here:  # through the middle of a room passed on the way
            points.append(layout.rooms[room].centre)
        sign = 1 if forward else -1
        gap = scene.dims.num("robot", "radius") * 3
        points += [(passage.centre[0] - sign * passage.normal[0] * gap,
                    passage.centre[1] - sign * passage.normal[1] * gap),
                   (passage.centre[0] + sign * passage.normal[0] * gap,
                    passage.centre[1] + sign * passage.normal[1] * gap)]
    if route and place not in layout.rooms:
        points.append(layout.rooms[there].centre if there else layout.stands[place])
    points.append(layout.stands[place])
    for point in points:
        blocked = _drive(scene, point)
        if blocked:
            return Outcome(False, f"blocked by {blocked}")
    scene.robot_yaw = facing(scene, place)
    _carry(scene)
    scene.settle()
    seen = place_of(scene, scene.position("agent")[:2])
    return Outcome(seen == place or place in layout.boards and seen == layout.boards[place].host,
                   f"at {seen}")


def _route(scene: Scene, here: str | None, there: str | None) -> list[tuple[str, bool]] | None:
    """The doors to pass (and in which direction), breadth first over doors observed open."""
    if here is None or there is None:
        return None
    came: dict[str, tuple[str, str, bool] | None] = {here: None}
    queue = deque([here])
    while queue:
        room = queue.popleft()
        for door, passage in scene.layout.passages.items():
            if room not in passage.rooms or not door_open(scene, door):
                continue
            forward = passage.rooms[0] == room
            other = passage.rooms[1] if forward else passage.rooms[0]
            if other not in came:
                came[other] = (room, door, forward)
                queue.append(other)
    if there not in came:
        return None
    path: list[tuple[str, bool]] = []
    room = there
    while (step := came[room]) is not None:
        room, door, forward = step
        path.append((door, forward))
    return path[::-1]


def _drive(scene: Scene, target: tuple[float, float]) -> str | None:
    """Move the base straight to `target` in small steps; what blocks it, or None."""
    p, step = scene.client, scene.dims.num("robot", "move_step")
    x, y, z = scene.position("agent")
    distance = math.dist((x, y), target)
    count = max(1, math.ceil(distance / step))
    if distance > 1e-9:
        scene.robot_yaw = math.atan2(target[1] - y, target[0] - x)
    blockers = {b: n for n, b in scene.bodies.items() if scene.kinds[n] == "door"}
    walls = set(scene.walls)
    for i in range(1, count + 1):
        nx, ny = x + (target[0] - x) * i / count, y + (target[1] - y) * i / count
        p.resetBasePositionAndOrientation(scene.robot, (nx, ny, z),
                                          p.getQuaternionFromEuler((0, 0, scene.robot_yaw)))
        for body in [*blockers, *walls]:
            if p.getClosestPoints(scene.robot, body, 0.0):
                back = (x + (target[0] - x) * (i - 1) / count,
                        y + (target[1] - y) * (i - 1) / count, z)
                p.resetBasePositionAndOrientation(scene.robot, back, (0, 0, 0, 1))
                return blockers.get(body, "a wall")
        _carry(scene)
        scene.step()
    return None


def _carry(scene: Scene) -> None:
    """Held things go along with their hands (constraint pivot and body moved together)."""
    p = scene.client
    for hand, thing in scene.held.items():
        point = hand_point(scene, hand)
        p.resetBasePositionAndOrientation(scene.bodies[thing], point, (0, 0, 0, 1))
        p.resetBaseVelocity(scene.bodies[thing], (0, 0, 0), (0, 0, 0))
        p.changeConstraint(scene.grips[thing], point, maxForce=scene.dims.num("robot",
                                                                             "grasp_force"))


def _face(scene: Scene, xy: tuple[float, float]) -> None:
    """Turn the base towards `xy` (held things turn with it), before reaching there."""
    x, y, z = scene.position("agent")
    if math.dist((x, y), xy) < 1e-9:
        return
    scene.robot_yaw = math.atan2(xy[1] - y, xy[0] - x)
    scene.client.resetBasePositionAndOrientation(
        scene.robot, (x, y, z), scene.client.getQuaternionFromEuler((0, 0, scene.robot_yaw)))
    _carry(scene)
    scene.step()


def _reachable(scene: Scene, point: Point) -> bool:
    d = scene.dims
    x, y, _ = scene.position("agent")
    return math.dist((x, y), point[:2]) <= d.num("robot", "reach") \
        and d.num("robot", "reach_low") <= point[2] <= d.num("robot", "reach_high")


def _move_grip(scene: Scene, thing: str, target: Point, steps: int = 24) -> None:
    """Move a gripped thing's constraint to `target` smoothly, stepping the simulation."""
    p = scene.client
    start = scene.position(thing)
    for i in range(1, steps + 1):
        point = tuple(a + (b - a) * i / steps for a, b in zip(start, target, strict=True))
        p.changeConstraint(scene.grips[thing], point, maxForce=scene.dims.num("robot",
                                                                             "grasp_force"))
        scene.step(2)


def pick_up(scene: Scene, thing: str) -> Outcome:
    """Grip `thing` with a fixed constraint and lift it to a free hand's carry point."""
    d = scene.dims
    if scene.kinds.get(thing) != "thing":
        return Outcome(False, f"{thing} is not a thing of the scene")
    free = [h for h in range(scene.hands) if h not in scene.held]
    if not free:
        return Outcome(False, "no free hand")
    position = scene.position(thing)
    if not _reachable(scene, position):
        return Outcome(False, f"{thing} is out of reach")
    half = scene.half[thing]
    if 2 * min(half[0], half[1]) > d.num("robot", "max_grasp"):
        return Outcome(False, f"{thing} is too big to grasp")
    p = scene.client
    if thing in scene.slipping:  # a fault (sim_bridge/faults.py): this grasp is not made
        scene.slipping.discard(thing)
        scene.slipped.add(thing)
        scene.settle()
        return _expect(scene, f"holds(holding({thing}))")
    scene.given.pop(thing, None)
    scene.put_down.discard(thing)
    scene.grips[thing] = p.createConstraint(scene.bodies[thing], -1, -1, -1, p.JOINT_FIXED,
                                            (0, 0, 0), (0, 0, 0), position)
    # straight up, above every top, so that nothing beside it is swept along
    lifted = (position[0], position[1], max(position[2] + d.num("robot", "lift"),
                                            d.num("robot", "carry_height")))
    _move_grip(scene, thing, lifted)
    hand = free[0]
    scene.held[hand] = thing
    _move_grip(scene, thing, hand_point(scene, hand))
    scene.settle()
    return _expect(scene, f"holds(holding({thing}))")


def _release(scene: Scene, thing: str, target: Point) -> None:
    """Carry `thing` above `target`, let go and wait for everything to come to rest."""
    p = scene.client
    here = scene.position(thing)
    _move_grip(scene, thing, (target[0], target[1], max(here[2], target[2])))  # over it
    _move_grip(scene, thing, target)  # then down
    p.removeConstraint(scene.grips.pop(thing))
    hand = next(h for h, t in scene.held.items() if t == thing)
    del scene.held[hand]
    scene.settle()


def _holding(scene: Scene, thing: str) -> bool:
    return thing in scene.held.values()


def put_on(scene: Scene, thing: str, support: str) -> Outcome:
    """Place a held thing on a surface, a board's end or another thing."""
    if not _holding(scene, thing):
        return Outcome(False, f"not holding {thing}")
    spot = free_spot(scene, thing, support)
    if spot is None:
        return Outcome(False, f"no free room on {support}")
    if not _reachable(scene, spot):
        return Outcome(False, f"{support} is out of reach")
    _face(scene, spot[:2])
    _release(scene, thing, spot)
    return _expect(scene, f"holds(on({thing},{support}))")


def put_in(scene: Scene, thing: str, container: str) -> Outcome:
    """Drop a held thing into an open box (furniture or a thing)."""
    if not _holding(scene, thing):
        return Outcome(False, f"not holding {thing}")
    if container not in scene.containers:
        return Outcome(False, f"{container} is not a container")
    p = scene.client
    (lx, ly, _), (hx, hy, hz) = p.getAABB(scene.bodies[container])
    above = ((lx + hx) / 2, (ly + hy) / 2,
             hz + scene.half[thing][2] + scene.dims.num("robot", "place_clearance"))
    if not _reachable(scene, above):
        return Outcome(False, f"{container} is out of reach")
    _face(scene, above[:2])
    _release(scene, thing, above)
    return _expect(scene, f"holds(in({thing},{container}))")


def put_down(scene: Scene, thing: str) -> Outcome:
    """Put a held thing on the floor in front of the base."""
    if not _holding(scene, thing):
        return Outcome(False, f"not holding {thing}")
    x, y, _ = scene.position("agent")
    ahead = scene.dims.num("robot", "radius") + 2 * max(scene.half[thing][:2]) + 0.05
    yaw = scene.robot_yaw
    target = (x + math.cos(yaw) * ahead, y + math.sin(yaw) * ahead,
              scene.half[thing][2] + scene.dims.num("robot", "place_clearance"))
    scene.put_down.add(thing)
    _release(scene, thing, target)
    place = place_of(scene, (x, y))
    return _expect(scene, f"holds(at({thing},{place}))")


def hand_over(scene: Scene, thing: str, person: str) -> Outcome:
    """Give a held thing to a person standing within reach: it stays at their hand."""
    if not _holding(scene, thing):
        return Outcome(False, f"not holding {thing}")
    if scene.kinds.get(person) != "person":
        return Outcome(False, f"{person} is not in the scene")
    px, py, _ = scene.position(person)
    x, y, _ = scene.position("agent")
    distance = math.dist((x, y), (px, py))
    forward, left, up = scene.dims.get("person", "hand")
    towards = ((x - px) / distance, (y - py) / distance) if distance > 1e-9 else (1.0, 0.0)
    left += scene.dims.num("person", "hand_spacing") * sum(
        1 for who, _ in scene.given.values() if who == person)  # beside what they hold
    point = (px + towards[0] * forward - towards[1] * left,
             py + towards[1] * forward + towards[0] * left, up)
    _face(scene, (px, py))
    if not _reachable(scene, point):
        return Outcome(False, f"{person} is out of reach")
    _move_grip(scene, thing, point)
    hand = next(h for h, t in scene.held.items() if t == thing)
    del scene.held[hand]
    scene.given[thing] = (person, point)  # the constraint now holds it at the person's hand
    scene.settle()
    return _expect(scene, f"holds(with({thing},{person}))")


def _door_routine(opened: bool):  # type: ignore[no-untyped-def]
    def routine(scene: Scene, door: str) -> Outcome:
        if scene.kinds.get(door) == "lid":
            return _lid(scene, door, opened)
        if scene.kinds.get(door) != "door":
            return Outcome(False, f"{door} is not a door of the scene")
        room = scene.layout.room_at(*scene.position("agent")[:2])
        if room not in scene.layout.passages[door].rooms:
            return Outcome(False, f"{door} is not a door of the {room}")
        if not (opened and door in scene.stuck):  # a stuck door (a fault) does not move
            swing(scene, door, opened)
        scene.settle()
        seen = door_open(scene, door)
        return Outcome(seen == opened, f"{door} is {'open' if seen else 'closed'}")
    return routine


def _lid(scene: Scene, door: str, opened: bool) -> Outcome:
    """Swing an appliance's door about its hinge, within reach of it."""
    if not _reachable(scene, scene.position(door)):
        return Outcome(False, f"{door} is out of reach")
    _face(scene, scene.position(scene.parts[door])[:2])
    if not (opened and door in scene.stuck):  # a stuck door (a fault) does not move
        swing_lid(scene, door, opened)
    scene.settle()
    seen = lid_open(scene, door)
    if seen:
        door_opened(scene, door)  # the appliance's own interlock: opening stops it
    return Outcome(seen == opened, f"{door} is {'open' if seen else 'closed'}")


def push(scene: Scene, button: str) -> Outcome:
    """Press a button: the hand pushes its cap down by its travel, where it stays.

    Judged by looking: the cap observed down (observe.button_pressed). A press that does
    not take (a fault, sim_bridge/faults.py) springs back up. An appliance's control
    (control_of/2) is pressed each time, down or not, and its appliance takes the press
    (sim_bridge/appliance.py); one that does not take leaves the appliance as it was,
    which only its display shows: the routine says what the display shows after it.
    """
    if scene.kinds.get(button) != "button":
        return Outcome(False, f"{button} is not a button of the scene")
    p = scene.client
    body = scene.bodies[button]
    x, y, z = scene.position(button)
    top = p.getAABB(body)[1][2]
    if not _reachable(scene, (x, y, top)):
        return Outcome(False, f"{button} is out of reach")
    _face(scene, (x, y))
    control = button in scene.controls
    if control or not button_pressed(scene, button):
        travel = scene.dims.num("button", "travel")
        if not button_pressed(scene, button):
            p.resetBasePositionAndOrientation(body, (x, y, z - travel), (0, 0, 0, 1))
        scene.step()
        if scene.ignoring.get(button, 0) > 0:  # the press does not take
            scene.ignoring[button] -= 1
            scene.ignored[button] = scene.ignored.get(button, 0) + 1
            if not control:  # a plain button's cap springs back
                p.resetBasePositionAndOrientation(body, (x, y, z), (0, 0, 0, 1))
        elif control:
            press(scene, button)
    scene.settle()
    seen = button_pressed(scene, button)
    detail = f"{button} {'pressed' if seen else 'did not stay down'}"
    if control:
        detail += "".join(f"; {d} {_shows(scene, d)}" for d in _displays(scene, button))
    return Outcome(seen, detail)


def _displays(scene: Scene, control: str) -> list[str]:
    """The displays of a control's appliance (those the world's shows/3 facts name)."""
    appliance = scene.controls[control]
    return sorted({d for d, _, _ in scene.shows if scene.parts.get(d) == appliance})


def _shows(scene: Scene, display: str) -> str:
    """What a display is seen to show, in words: ``shows heating``, ``shows nothing``."""
    seen = readings(scene, display)
    return "shows " + (" and ".join(seen) if seen else "nothing")


def _no_geometry(scene: Scene, *arguments: str) -> Outcome:
    """Looking, telling, answering, waiting: nothing in the scene moves."""
    del scene, arguments
    return Outcome(True, "nothing to simulate")


def free_spot(scene: Scene, thing: str, support: str,
              near: tuple[float, float] | None = None) -> Point | None:
    """Where to release `thing` on `support`: a free spot of its top nearest the robot.

    Or nearest `near` (someone else putting it there: by where the robot would stand).
    """
    p, d, layout = scene.client, scene.dims, scene.layout
    half = scene.half[thing]
    clearance = d.num("robot", "place_clearance")
    for board in layout.boards.values():
        if support in board.ends:
            lo, hi = board.ends[support]
            centre, orientation = p.getBasePositionAndOrientation(scene.bodies[board.name])
            yaw = p.getEulerFromQuaternion(orientation)[2]
            along = (lo + hi) / 2 - scene.half[board.name][0]
            top = p.getAABB(scene.bodies[board.name])[1][2]
            return (centre[0] + math.cos(yaw) * along, centre[1] + math.sin(yaw) * along,
                    top + half[2] + clearance)
    if support not in scene.bodies:
        return None
    (lx, ly, _), (hx, hy, hz) = p.getAABB(scene.bodies[support])
    if scene.kinds[support] == "thing":
        return ((lx + hx) / 2, (ly + hy) / 2, hz + half[2] + clearance)
    spacing = d.num("things", "spacing")
    others = [p.getAABB(b) for n, b in scene.bodies.items()
              if n not in (thing, support) and scene.kinds[n] in ("thing", "board", "button")]
    x, y = near if near is not None else scene.position("agent")[:2]
    step = 2 * max(half[0], half[1]) + spacing
    candidates = []
    cx = lx + half[0] + spacing
    while cx <= hx - half[0] - spacing:
        cy = ly + half[1] + spacing
        while cy <= hy - half[1] - spacing:
            box = ((cx - half[0] - spacing / 2, cy - half[1] - spacing / 2),
                   (cx + half[0] + spacing / 2, cy + half[1] + spacing / 2))
            if not any(box[0][0] < o[1][0] and o[0][0] < box[1][0] and box[0][1] < o[1][1]
                       and o[0][1] < box[1][1] and o[1][2] > hz - 0.05 for o in others):
                candidates.append((math.dist((x, y), (cx, cy)), round(cx, 4), round(cy, 4)))
            cy += step
        cx += step
    if not candidates:
        return None
    _, fx, fy = min(candidates)
    return fx, fy, hz + half[2] + clearance


def _expect(scene: Scene, atom: str) -> Outcome:
    seen = observe(scene)
    return Outcome(atom in seen, "observed" if atom in seen else f"not observed: {atom}")


_ROUTINES = {
    "goto": goto, "pick_up": pick_up, "put_on": put_on, "put_in": put_in,
    "put_down": put_down, "hand_over": hand_over, "open": _door_routine(True),
    "close": _door_routine(False), "push": push, "look": _no_geometry,
    "tell": _no_geometry, "answer": _no_geometry, "wait": _no_geometry,
}
