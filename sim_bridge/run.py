"""A plan carried out in a scene of its world: built, monitored, closed, with the timings.

The one way ``kejia sim`` and the session's ``Do it.`` execute a plan (monitor.monitor
over a scene built by scene.build_scene); each gives its own replanner.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from kejia.kb.world import World
from kejia.planner.outcomes import Plan
from kejia.sim_bridge.dimensions import Dimensions
from kejia.sim_bridge.faults import Faults
from kejia.sim_bridge.monitor import Event, Monitored, Replanner, monitor
from kejia.sim_bridge.planning import observed_world
from kejia.sim_bridge.scene import build_scene


@dataclass
class Carried:
    """A monitored run and its timings (schema-1 JSON ``timings``, in seconds)."""

    run: Monitored
    timings: dict[str, float]


def carry_out(world: World, plan: Plan, replanner: Replanner, dims: Dimensions,
              faults: Faults | None = None, max_replans: int = 3, max_steps: int = 30,
              snapshots: Any = None, on_event: Callable[[Event], object] | None = None,
              cancel: threading.Event | None = None) -> Carried:
    """Build the scene of `world` as `plan` takes it, execute the plan monitored, close it.

    `snapshots` (snapshots.Snapshots) takes a picture at the start and after each step.
    """
    cpu = time.process_time()
    scene = build_scene(as_said(world, plan, dims.get("observe", "observed")), dims)
    built = time.process_time()
    try:
        after_step = None
        if snapshots is not None:
            shots = snapshots
            shots.take(scene, 0)
            after_step = lambda number, action: shots.take(scene, number, action)  # noqa: E731
        run = monitor(scene, plan, replanner, faults, max_replans, max_steps, after_step,
                      on_event, cancel)
    finally:
        scene.close()
    done = time.process_time()
    return Carried(run, {"build_cpu_s": round(built - cpu, 4),
                         "execute_cpu_s": round(sum(r.cpu_s for r in run.steps), 4),
                         "replan_wall_s": round(sum(r.wall_s for r in run.replans), 3),
                         "goal_check_wall_s": round(run.judged_s, 3),
                         "monitor_cpu_s": round(done - built, 4)})


def as_said(world: World, plan: Plan, observable: Sequence[str]) -> World:
    """The world the scene shows: the file's, with what the command said of where things are.

    "Bring me the sponge from the desk": the world file's places are defaults, and the
    plan takes the command's word over them (``Plan.assumed``); so does the scene. People
    the command placed who are not in the file (someone at the exit) stay out of it.
    """
    if not plan.assumed:
        return world
    known = {*world.things, "agent"}
    said = [a for a in plan.initial_state
            if a[len("holds("):].split("(", 1)[1].split(",", 1)[0].rstrip(")") in known]
    return observed_world(world, said, (), observable)
