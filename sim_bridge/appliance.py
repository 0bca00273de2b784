"""The simulated appliance's own state machine, and what its display shows.

An appliance (a container with a door of its own, ``door_of(D,M)`` in the world's facts)
has a state: a set of fluents of it, ``heating(microwave1)``. What a press of one of its
controls (``control_of(B,M)``) does is data, by the control's sort (rules/sim
``appliance.controls``: a start button starts heating, only while the door is closed; a
pause button stops it); opening its door ends the states of ``appliance.door_stops``. The
scene, not the planner, runs this machine: a press the fault ``ignore:B`` swallows changes
nothing, whatever the plan predicted.

A display is told what to show by the world's facts ``shows(D,S,F)``: display D shows S
while the state F holds. The bridge lights the display's body in the colour of S
(``appliance.display_colors``), dark (``display_color``) while it shows nothing; the
observation reads that colour back as ``displays(D,S)`` (observe.py), as the robot reads
a display, never the machine's state itself.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import clingo

from kejia.kb.predicates import Holds
from kejia.kb.world import World

if TYPE_CHECKING:
    from kejia.sim_bridge.scene import Scene


def display_facts(world: World) -> list[tuple[str, str, str]]:
    """The world's facts ``shows(D,S,F)``: (display, what it shows, the state it shows)."""
    found = []
    for text in world.extra:
        try:
            term = clingo.parse_term(text.strip().rstrip("."))
        except RuntimeError:  # not a plain atom: nothing shown
            continue
        if term.type == clingo.SymbolType.Function and term.positive \
                and term.name == "shows" and len(term.arguments) == 3:
            display, reading, fluent = term.arguments
            found.append((str(display), str(reading), str(fluent)))
    return found


def initial_state(world: World) -> set[str]:
    """The appliances' states at time 0: the shown fluents the world says hold then."""
    shown = {fluent for _, _, fluent in display_facts(world)}
    return {str(f.fluent) for f in world.facts
            if isinstance(f, Holds) and f.time == 0 and str(f.fluent) in shown}


def press(scene: Scene, control: str) -> None:
    """A press of `control` taken by its appliance: its state changes as the data says."""
    appliance = scene.controls.get(control)
    if appliance is None:
        return
    presses = scene.dims.get("appliance", "controls")
    effect = presses.get(scene.sorts.get(control, ""))
    if effect is None:  # a control whose sort the data gives no effect: nothing changes
        return
    from kejia.sim_bridge.observe import lid_open

    door = next((d for d, m in scene.doors_of.items() if m == appliance), None)
    if effect.when_closed and door is not None and lid_open(scene, door):
        return  # its own sensor: the door is not closed
    state = f"{effect.state}({appliance})"
    if effect.starts:
        scene.states.add(state)
    else:
        scene.states.discard(state)
    show(scene)


def door_opened(scene: Scene, door: str) -> None:
    """Opening an appliance's door ends the states of ``appliance.door_stops``."""
    appliance = scene.doors_of.get(door)
    if appliance is None:
        return
    for name in scene.dims.get("appliance", "door_stops"):
        scene.states.discard(f"{name}({appliance})")
    show(scene)


def show(scene: Scene) -> None:
    """Light each display in the colour of what it shows now (dark: nothing)."""
    colors = scene.dims.get("appliance", "display_colors")
    dark = scene.dims.get("appliance", "display_color")
    lit: dict[str, tuple[float, ...]] = {}
    for display, reading, fluent in scene.shows:
        if fluent in scene.states and display not in lit and reading in colors:
            lit[display] = colors[reading]
    for display in {d for d, _, _ in scene.shows}:
        if display in scene.bodies:
            scene.client.changeVisualShape(scene.bodies[display], -1,
                                           rgbaColor=list(lit.get(display, dark)))


def readings(scene: Scene, display: str) -> list[str]:
    """What `display` is seen to show: the readings whose colour its body has now."""
    rgba = scene.client.getVisualShapeData(scene.bodies[display])[0][7]
    colors = scene.dims.get("appliance", "display_colors")
    return sorted(reading for reading, color in colors.items()
                  if all(abs(a - b) < 1e-3 for a, b in zip(rgba, color, strict=True)))
