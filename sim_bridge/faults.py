"""Faults injected into an execution (``kejia sim --fault F``), parsed and applied.

- ``slip:pick_up(THING)``: the first grasp of THING slips (its constraint is not made);
- ``move:THING:PLACE@STEP``: someone else puts THING on or in PLACE (furniture, a board's
  end, a container, a room's floor) before the STEP-th executed step;
- ``stuck:DOOR``: the door (a room's, or an appliance's: door_of/2) will not open;
- ``ignore:BUTTON``: the first press of BUTTON does not take (its cap springs back; an
  appliance's control goes down, but its appliance does not take the press: only its
  display shows it); ``ignore:BUTTON:N``, the first N presses; ``ignore:BUTTON:all``, every
  press;
- ``request:"TASK"@STEP``: a new request arrives before the STEP-th executed step (the
  monitor stops there, and what is left of the task is planned together with it).

The routines themselves judge the outcome (a slipped grasp is observed as not holding);
a fault only changes the world, never the observation.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

from kejia.kb.world import World
from kejia.sim_bridge.dimensions import Dimensions, SimError, load_dimensions
from kejia.sim_bridge.scene import Scene, appliance_facts

FORMS = ("slip:pick_up(THING)", "move:THING:PLACE@STEP (STEP from 1)", "stuck:DOOR",
         "ignore:BUTTON[:N|:all]", 'request:"TASK"@STEP')
_SLIP = re.compile(r"slip:pick_up\((\w+)\)\Z")
_MOVE = re.compile(r"move:(\w+):(\w+)@(\d+)\Z")
_STUCK = re.compile(r"stuck:(\w+)\Z")
_IGNORE = re.compile(r"ignore:(\w+?)(?::(\d+|all))?\Z")
_REQUEST = re.compile(r"request:(.*)@(\d+)\Z", re.DOTALL)


class FaultError(SimError):
    """A --fault that cannot be used: what is wrong, and the accepted forms."""


@dataclass(frozen=True)
class Fault:
    """One fault: its kind (slip, move, stuck, ignore, request), what it touches, and when.

    A request's `thing` is the task said.
    """

    text: str
    kind: str
    thing: str
    place: str = ""
    before: int = 0  # move, request: before this executed step (1-based)
    count: int = 1  # ignore: how many presses do not take (0: every press)


@dataclass
class Faults:
    """The faults of a run, and which have happened (each happens once)."""

    faults: tuple[Fault, ...] = ()
    happened: list[tuple[int, str]] = field(default_factory=list)  # (step, fault)
    noted: dict[str, int] = field(default_factory=dict)  # button → its ignored presses noted

    def arm(self, scene: Scene) -> None:
        """Slips and stuck doors wait in the scene for the routine that meets them."""
        for fault in self.faults:
            if fault.kind == "slip":
                scene.slipping.add(fault.thing)
            elif fault.kind == "stuck":
                scene.stuck.add(fault.thing)
            elif fault.kind == "ignore":
                scene.ignoring[fault.thing] = scene.ignoring.get(fault.thing, 0) + (
                    math.inf if fault.count == 0 else fault.count)

    def before_step(self, scene: Scene, step: int) -> list[str]:
        """Apply the moves and the requests due before `step`; the faults applied."""
        done = []
        happened = {t for _, t in self.happened}
        for fault in self.faults:  # once: after a replan the step's number comes again
            if fault.kind in ("move", "request") and fault.before == step \
                    and fault.text not in happened:
                if fault.kind == "move":
                    move_thing(scene, fault.thing, fault.place)
                done.append(fault.text)
        self.happened += [(step, f) for f in done]
        return done

    def requests(self) -> list[str]:
        """The tasks of the requests that have arrived, in the order they came."""
        happened = [t for _, t in self.happened]
        return [f.thing for t in happened for f in self.faults
                if f.kind == "request" and f.text == t]

    def is_request(self, text: str) -> bool:
        """Whether the fault `text` is a new request."""
        return any(f.kind == "request" and f.text == text for f in self.faults)

    def note(self, scene: Scene, step: int, action: str) -> list[str]:
        """The slips, stuck doors and ignored presses a step's routine met (in the scene)."""
        before = {t for _, t in self.happened}
        met = []
        for f in self.faults:
            if f.kind == "ignore" and scene.ignored.get(f.thing, 0) > self.noted.get(f.thing, 0):
                self.noted[f.thing] = scene.ignored[f.thing]  # each press that did not take
                met.append(f.text)
            elif (f.kind == "slip" and f.thing in scene.slipped and f.text not in before) \
                    or (f.kind == "stuck" and action == f"open({f.thing})"):
                met.append(f.text)
        self.happened += [(step, t) for t in met]
        return met

    def pending(self) -> list[str]:
        """Faults that never happened (a step past the end, an action never taken)."""
        seen = {t for _, t in self.happened}
        return [f.text for f in self.faults if f.text not in seen]


def parse_faults(texts: list[str], world: World, dims: Dimensions | None = None) -> Faults:
    """The faults of `texts`, checked against the world's names."""
    return Faults(tuple(parse_fault(t, world, dims) for t in texts))


def buttons(world: World, dims: Dimensions | None = None) -> list[str]:
    """The world's objects the scene builds as buttons (rules/sim ``button.sorts``)."""
    sorts = set((dims or load_dimensions()).get("button", "sorts"))
    return [str(s["id"]) for s in world.data.get("objects") or [] if str(s.get("sort")) in sorts]


def parse_fault(text: str, world: World, dims: Dimensions | None = None) -> Fault:
    """One ``--fault``; a FaultError naming what is wrong and the accepted forms."""
    forms = "accepted forms: " + ", ".join(FORMS)
    if match := _SLIP.match(text):
        thing = match[1]
        if world.things.get(thing) != "object":
            raise FaultError(f"--fault {text!r}: {thing!r} is no object of {world.source}; "
                             f"{forms}")
        return Fault(text, "slip", thing)
    if match := _MOVE.match(text):
        thing, place, step = match[1], match[2], int(match[3])
        if world.things.get(thing) != "object":
            raise FaultError(f"--fault {text!r}: {thing!r} is no object of {world.source}; "
                             f"{forms}")
        if thing in buttons(world, dims):
            raise FaultError(f"--fault {text!r}: {thing!r} is a button, fixed where it is; "
                             f"{forms}")
        if place == thing or (place not in world.rooms and world.things.get(place) not in
                              ("furniture", "end", "object")):
            raise FaultError(f"--fault {text!r}: {place!r} is no room, furniture, end or "
                             f"other object of {world.source}; {forms}")
        if step < 1:
            raise FaultError(f"--fault {text!r}: steps count from 1; {forms}")
        return Fault(text, "move", thing, place, step)
    if match := _STUCK.match(text):
        door = match[1]
        if world.things.get(door) != "door" and door not in appliance_facts(world, "door_of"):
            raise FaultError(f"--fault {text!r}: {door!r} is no door of {world.source}; "
                             f"{forms}")
        return Fault(text, "stuck", door)
    if match := _IGNORE.match(text):
        button = match[1]
        known = [*buttons(world, dims), *sorted(appliance_facts(world, "control_of"))]
        if button not in known:
            listed = ", ".join(known) if known else "none"
            raise FaultError(f"--fault {text!r}: {button!r} is no button of {world.source} "
                             f"(its buttons: {listed}); {forms}")
        count = 0 if match[2] == "all" else int(match[2] or 1)
        if match[2] is not None and match[2] != "all" and count < 1:
            raise FaultError(f"--fault {text!r}: presses count from 1 (or say all); {forms}")
        return Fault(text, "ignore", button, count=count)
    if match := _REQUEST.match(text):
        task, step = match[1].strip(), int(match[2])
        if len(task) >= 2 and task[0] == task[-1] and task[0] in "\"'":
            task = task[1:-1].strip()
        if not task:
            raise FaultError(f"--fault {text!r}: say the request, e.g. "
                             f"request:\"Bring me the book.\"@4; {forms}")
        if step < 1:
            raise FaultError(f"--fault {text!r}: steps count from 1; {forms}")
        return Fault(text, "request", task, before=step)
    raise FaultError(f"--fault {text!r} is not a fault; {forms}, e.g. slip:pick_up(can1), "
                     "move:can2:table1@3, stuck:kitchen_door, ignore:start_button:2, "
                     "request:\"Bring me the book.\"@4")


def move_thing(scene: Scene, thing: str, place: str) -> None:
    """Someone else puts `thing` at `place` (out of the robot's hand if it held it)."""
    from kejia.sim_bridge.routines import free_spot

    p, d = scene.client, scene.dims
    hand = next((h for h, t in scene.held.items() if t == thing), None)
    if hand is not None:
        del scene.held[hand]
    if thing in scene.grips:
        p.removeConstraint(scene.grips.pop(thing))
    scene.given.pop(thing, None)
    scene.put_down.discard(thing)
    half = scene.half[thing]
    if place in scene.layout.rooms:  # on the floor near the room's middle, on purpose
        cx, cy = scene.layout.rooms[place].centre
        spot = (cx + 0.5, cy + 0.5, half[2] + d.num("robot", "place_clearance"))
        scene.put_down.add(thing)
    elif place in scene.containers:
        (lx, ly, _), (hx, hy, hz) = p.getAABB(scene.bodies[place])
        spot = ((lx + hx) / 2, (ly + hy) / 2, hz + half[2] + d.num("robot", "place_clearance"))
    else:
        found = free_spot(scene, thing, place, scene.layout.stands.get(place))
        if found is None:
            raise FaultError(f"--fault move:{thing}:{place}: no free room on {place} in the "
                             "scene")
        spot = found
    p.resetBasePositionAndOrientation(scene.bodies[thing], spot, (0, 0, 0, 1))
    p.resetBaseVelocity(scene.bodies[thing], (0, 0, 0), (0, 0, 0))
    scene.settle()
