"""The symbolic state read back from the scene's geometry, as the planner's ``holds`` atoms.

``at`` (the robot and people: the place whose stand point they are at, else their room;
a thing on the floor: the nearest place), ``on`` / ``in`` (what a thing rests on, from
its contacts: a board's end is the stretch of the plank under it), ``holding`` (a thing
at a hand's carry point), ``with`` (at a person's hand), ``open`` (a ray through the
passage meets no door; an appliance's door: a ray down through its top misses it),
``fallen`` (on the floor, and not put there). An appliance's parts (its door, controls
and displays, fixed against it) are ``on`` it while they touch it; what a display shows
(``displays(D,S)``) is read from its colour.
"""

from __future__ import annotations

import math

from kejia.sim_bridge.appliance import readings
from kejia.sim_bridge.scene import Scene, person_spot


def observe(scene: Scene) -> frozenset[str]:
    """The observed state: ``holds(on(red_can,end1))`` … (the plan's states' form)."""
    atoms: set[str] = set()
    place = place_of(scene, scene.position("agent")[:2])
    atoms.add(f"holds(at(agent,{place}))")
    held = set(scene.held.values())
    for name, kind in scene.kinds.items():
        if kind == "person":
            atoms.add(f"holds(at({name},{person_place(scene, name)}))")
        elif kind == "door" and door_open(scene, name):
            atoms.add(f"holds(open({name}))")
        elif kind == "thing":
            atoms |= _thing(scene, name, name in held)
        elif kind == "button":
            atoms |= _button(scene, name)
        elif kind in ("lid", "part"):
            atoms |= _part(scene, name)
    return frozenset(atoms)


def _part(scene: Scene, name: str) -> set[str]:
    """A part fixed to an appliance (its door, a display, a control): ``on`` it by touch.

    Its door is ``open`` while the ray down through the appliance's middle misses it; a
    display ``displays`` what the colour of its body is read as (appliance.readings).
    """
    appliance = scene.parts[name]
    margin = scene.dims.num("observe", "contact_margin")
    found = {f"holds(on({name},{appliance}))"} if scene.client.getClosestPoints(
        scene.bodies[name], scene.bodies[appliance], margin) else set()
    if scene.kinds[name] == "lid" and lid_open(scene, name):
        found.add(f"holds(open({name}))")
    if any(display == name for display, _, _ in scene.shows):
        found |= {f"holds(displays({name},{reading}))" for reading in readings(scene, name)}
    return found


def lid_open(scene: Scene, door: str) -> bool:
    """Whether an appliance's top is clear of its door: a ray down through its middle."""
    p = scene.client
    (lx, ly, _), (hx, hy, hz) = p.getAABB(scene.bodies[scene.parts[door]])
    x, y = (lx + hx) / 2, (ly + hy) / 2
    hit = p.rayTest((x, y, hz + 0.5), (x, y, hz - 0.01))[0]
    return bool(hit[0] != scene.bodies[door])


def button_pressed(scene: Scene, button: str) -> bool:
    """Whether the button's cap is down: its top at least half its travel below rest."""
    top = scene.client.getAABB(scene.bodies[button])[1][2]
    return scene.buttons[button] - top >= scene.dims.num("button", "travel") / 2


def _button(scene: Scene, name: str) -> set[str]:
    """A button is fixed: ``on`` what is under its cap (it touches it), and ``pushed``."""
    p, dims = scene.client, scene.dims
    margin = dims.num("observe", "contact_margin") + dims.num("button", "travel")
    body = scene.bodies[name]
    low = scene.buttons[name] - 2 * scene.half[name][2]  # the cap's bottom at rest
    found = {f"holds(pushed({name}))"} if button_pressed(scene, name) else set()
    if name in scene.parts:  # a control against an appliance's front: on it by touch
        return found | _part(scene, name)
    under = [n for n, b in scene.bodies.items() if b != body and scene.kinds[n] != "door"
             and p.getAABB(b)[1][2] <= low + margin and p.getClosestPoints(body, b, margin)]
    if under:
        support = max(under, key=lambda s: p.getAABB(scene.bodies[s])[1][2])
        return found | {_resting(scene, name, support, scene.position(name))}
    if low <= scene.dims.num("observe", "floor_height"):
        return found | {f"holds(at({name},{floor_place(scene, scene.position(name)[:2])}))"}
    return found


def place_of(scene: Scene, xy: tuple[float, float]) -> str:
    """The place whose stand point `xy` is at (furniture first), else the room it is in."""
    tolerance = scene.dims.num("observe", "at_tolerance")
    layout = scene.layout
    near = [(math.dist(xy, layout.stands[p]), p) for p in layout.pieces]
    near += [(math.dist(xy, layout.stands[r]), r) for r in layout.rooms]
    close = sorted((d, p) for d, p in near if d <= tolerance)
    if close:
        return close[0][1]
    return layout.room_at(*xy) or "nowhere"


def person_place(scene: Scene, person: str) -> str:
    """Where a person stands: the place whose person spot they are at, else their room."""
    xy = scene.position(person)[:2]
    tolerance = scene.dims.num("observe", "at_tolerance")
    crowd = sum(1 for kind in scene.kinds.values() if kind == "person")
    # the first in a crowd before the later ones: a later spot at one place may lie on an
    # earlier one of the next
    near = [(i, math.dist(xy, person_spot(scene, place, i)), place)
            for place in scene.layout.pieces for i in range(crowd)]
    close = sorted(n for n in near if n[1] <= tolerance)
    if close:
        return close[0][2]
    return scene.layout.room_at(*xy) or "nowhere"


def door_open(scene: Scene, door: str) -> bool:
    """Whether the passage is clear of the door: a ray across it at half height."""
    passage = scene.layout.passages[door]
    (cx, cy), (nx, ny) = passage.centre, passage.normal
    z, reach = scene.half[door][2], 0.5
    hit = scene.client.rayTest((cx - nx * reach, cy - ny * reach, z),
                               (cx + nx * reach, cy + ny * reach, z))[0]
    return bool(hit[0] != scene.bodies[door])


def hand_point(scene: Scene, hand: int) -> tuple[float, float, float]:
    """Where a hand carries its thing (in front of the base, at carry height)."""
    x, y, _ = scene.position("agent")
    forward, left = scene.dims.get("robot", "carry_offsets")[hand]
    yaw = scene.robot_yaw
    return (x + math.cos(yaw) * forward - math.sin(yaw) * left,
            y + math.sin(yaw) * forward + math.cos(yaw) * left,
            scene.dims.num("robot", "carry_height"))


def _thing(scene: Scene, name: str, held: bool) -> set[str]:
    p, dims = scene.client, scene.dims
    position = scene.position(name)
    tolerance = dims.num("robot", "held_tolerance")
    if held:
        hand = next(h for h, t in scene.held.items() if t == name)
        if math.dist(position, hand_point(scene, hand)) <= tolerance:
            return {f"holds(holding({name}))"}
    if name in scene.given:
        person, point = scene.given[name]
        if math.dist(position, point) <= tolerance:
            return {f"holds(with({name},{person}))"}
    low = p.getAABB(scene.bodies[name])[0][2]
    margin = dims.num("observe", "contact_margin")
    names = scene.names
    below = sorted({int(c[2]) for c in p.getContactPoints(bodyA=scene.bodies[name])
                    if c[5][2] <= low + margin and int(c[2]) != scene.bodies[name]
                    and c[7][2] > 0})  # pushed up by it: not what stands in it
    supports = [names[b] for b in below if b in names]
    if supports:
        support = max(supports, key=lambda s: p.getAABB(scene.bodies[s])[1][2])
        return {_resting(scene, name, support, position)}
    if low <= dims.num("observe", "floor_height") or scene.floor in below:
        found = {f"holds(at({name},{floor_place(scene, position[:2])}))"}
        if name not in scene.put_down:
            found.add(f"holds(fallen({name}))")
        return found
    return set()  # in the air, touching nothing: no place to say


def _resting(scene: Scene, name: str, support: str, position: tuple[float, float, float]
             ) -> str:
    kind = scene.kinds[support]
    if kind == "board":
        return f"holds(on({name},{board_end(scene, support, position[:2])}))"
    if support in scene.containers:
        return f"holds(in({name},{support}))"
    return f"holds(on({name},{support}))"


def board_end(scene: Scene, board: str, xy: tuple[float, float]) -> str:
    """The end of the board whose stretch of the plank is under `xy` (its pose as it is now)."""
    p = scene.client
    centre, orientation = p.getBasePositionAndOrientation(scene.bodies[board])
    yaw = p.getEulerFromQuaternion(orientation)[2]
    axis = (math.cos(yaw), math.sin(yaw))
    length = 2 * scene.half[board][0]
    along = (xy[0] - centre[0]) * axis[0] + (xy[1] - centre[1]) * axis[1] + length / 2
    ends = scene.layout.boards[board].ends
    inside = [e for e, (lo, hi) in ends.items() if lo <= along <= hi]
    return inside[0] if inside else board  # between the ends: on the board itself


def floor_place(scene: Scene, xy: tuple[float, float]) -> str:
    """The place a thing on the floor is at: the nearest stand point near it, else the room."""
    layout, near = scene.layout, scene.dims.num("observe", "floor_near")
    places = [(math.dist(xy, layout.stands[p]), p) for p in [*layout.pieces, *layout.rooms]]
    close = sorted((d, p) for d, p in places if d <= near)
    return close[0][1] if close else (layout.room_at(*xy) or "nowhere")
