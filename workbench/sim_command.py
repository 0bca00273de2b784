"""``kejia sim``: a task planned, then executed in pybullet step by step.

Each step's predicted state is compared with the observed one; at a divergence execution
stops and the task is planned again from the observed state (sim_bridge/monitor.py, up
to ``--max-replans``), with ``--fault`` injecting faults (sim_bridge/faults.py).

The plans come from the workbench's own planner, each in a worker bounded like ``kejia
plan``; the scene, the routines and the observation are sim_bridge's. Exit 0 when the
goal holds in the observed final state, 1 when it does not (no plan, infeasible, given
up), 2 for bad input (a bad --fault and pybullet missing included).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

from kejia.workbench.exits import EXIT_BAD_INPUT, EXIT_NEGATIVE, EXIT_OK

if TYPE_CHECKING:
    from collections.abc import Sequence

    from kejia.kb.world import World
    from kejia.planner.outcomes import Plan
    from kejia.sim_bridge.monitor import Monitored
    from kejia.workbench.dialogue.outcomes import RequestOutcome


def add_parser(verbs: Any) -> None:
    """The ``sim`` verb's arguments."""
    sim = verbs.add_parser("sim", help="plan a task and execute it in physics (pybullet, "
                           "the [sim] extra): predicted against observed, step by step")
    sim.add_argument("task", help="the task, e.g. \"Put the green can on the table.\"")
    sim.add_argument("--world", type=Path, required=True,
                     help="a world file, or an example folder holding world.yaml")
    sim.add_argument("--teach", action="append", default=[], metavar="SENTENCE",
                     help="knowledge to plan with (repeatable)")
    sim.add_argument("--max-steps", type=int, default=30, help="longest plan tried (30)")
    sim.add_argument("--time-limit", type=float, default=10.0, metavar="SECONDS",
                     help="seconds for planning, from the request to the plan (10)")
    sim.add_argument("--memory-limit", type=int, default=None, metavar="MB",
                     help="megabytes planning may use")
    sim.add_argument("--dimensions", type=Path, metavar="FILE",
                     help="the scene's dimensions (default rules/sim/household.yaml)")
    sim.add_argument("--max-replans", type=int, default=3, metavar="N",
                     help="replans after divergences before giving up (3)")
    sim.add_argument("--fault", action="append", default=[], metavar="F",
                     help="a fault to inject (repeatable): slip:pick_up(THING), "
                     "move:THING:PLACE@STEP, stuck:DOOR, ignore:BUTTON")
    sim.add_argument("--snapshots", type=Path, metavar="DIR",
                     help="write a PNG of the scene at the start and after each step into "
                     "DIR (00-start.png, 01-pick_up-red_can.png, ...)")
    sim.add_argument("--json", action="store_true", help="print the run as JSON (schema 1)")
    sim.add_argument("--rules", metavar="DIR", action="append", default=[], type=Path,
                     help="a folder of lexicon/transformation modules on top of the defaults")


def run_sim(arguments: argparse.Namespace) -> int:
    """Plan, build the scene, execute with monitoring and replanning; print the report."""
    from kejia.kb.world import load_world
    from kejia.planner.outcomes import Plan
    from kejia.planner.solving import Limits
    from kejia.sim_bridge.dimensions import load_dimensions
    from kejia.sim_bridge.faults import FaultError, parse_faults
    from kejia.transform.engine import Transformer
    from kejia.transform.ruleset import load_rules
    from kejia.workbench.commands import _print_outcome, check_limits
    from kejia.workbench.dialogue.bounded import within
    from kejia.workbench.dialogue.outcomes import RequestError
    from kejia.workbench.dialogue.request import plan_request
    from kejia.workbench.world_words import rules_for

    started = time.perf_counter()
    check_limits(arguments)
    if arguments.max_replans < 0:
        raise FaultError(f"--max-replans {arguments.max_replans}: give 0 or more")
    dims = load_dimensions(arguments.dimensions)  # a bad file is reported before planning
    world = load_world(arguments.world)
    faults = parse_faults(arguments.fault, world, dims)
    snapshots = None
    if arguments.snapshots is not None:
        from kejia.sim_bridge.snapshots import Snapshots

        snapshots = Snapshots(arguments.snapshots)
    rules = load_rules(arguments.rules)

    def request() -> RequestOutcome:
        transformer = Transformer(rules_for(rules, world))
        return plan_request(transformer, world, arguments.task, arguments.teach, None,
                            arguments.max_steps, arguments.time_limit, limits=limits)

    limits = Limits.within(arguments.time_limit)
    outcome = within(request, limits, arguments.memory_limit)
    planned = time.perf_counter()
    if not isinstance(outcome, Plan):
        if arguments.json:
            print(json.dumps({"schema": 1, "status": "not_planned", "plan": outcome.to_json(),
                              "goal_met": False}))
        else:
            _print_outcome(outcome)
        return EXIT_BAD_INPUT if isinstance(outcome, RequestError) else EXIT_NEGATIVE

    from kejia.sim_bridge.monitor import monitor
    from kejia.sim_bridge.planning import replan
    from kejia.sim_bridge.scene import build_scene

    def replanner(observed: Sequence[str], believed: Sequence[str], learned: Sequence[str],
                  max_steps: int) -> RequestOutcome:
        bound = Limits.within(arguments.time_limit)  # each replan has the request's time
        return within(lambda: replan(world, rules, arguments.task, arguments.teach, observed,
                                     believed, learned, dims.get("observe", "observed"),
                                     max_steps, bound, outcome),
                      bound, arguments.memory_limit)

    cpu = time.process_time()
    scene = build_scene(_as_said(world, outcome, dims.get("observe", "observed")), dims)
    built = time.process_time()
    try:
        after_step = None
        if snapshots is not None:
            shots = snapshots
            shots.take(scene, 0)
            after_step = lambda number, action: shots.take(scene, number, action)  # noqa: E731
        run = monitor(scene, outcome, replanner, faults, arguments.max_replans,
                      arguments.max_steps, after_step)
    finally:
        scene.close()
    done = time.process_time()
    timings = {"plan_wall_s": round(planned - started, 3),
               "build_cpu_s": round(built - cpu, 4),
               "execute_cpu_s": round(sum(r.cpu_s for r in run.steps), 4),
               "replan_wall_s": round(sum(r.wall_s for r in run.replans), 3),
               "goal_check_wall_s": round(run.judged_s, 3),
               "monitor_cpu_s": round(done - built, 4),
               "wall_s": round(time.perf_counter() - started, 3)}
    if arguments.json:
        print(json.dumps({
            "schema": 1, "status": run.status, "reason": run.reason or None,
            "goal_met": run.goal_met, "as_planned": not run.divergences,
            "plan": outcome.to_json(),
            "steps": [r.to_json() for r in run.steps],
            "divergences": [d.to_json() for d in run.divergences],
            "replans": [r.to_json() for r in run.replans],
            "faults": {"happened": [{"step": s, "fault": f} for s, f in faults.happened],
                       "never_happened": faults.pending()},
            "final_state": run.final_state,
            "snapshots": [str(p) for p in snapshots.written] if snapshots else [],
            "timings": timings}))
    else:
        _print_report(arguments.task, outcome, run, faults.pending(), timings)
        if snapshots is not None:
            print(f"{_count(len(snapshots.written), 'snapshot')} in {arguments.snapshots}")
    return EXIT_OK if run.goal_met else EXIT_NEGATIVE


def _as_said(world: World, plan: Plan, observable: Sequence[str]) -> World:
    """The world the scene shows: the file's, with what the command said of where things are.

    "Bring me the sponge from the desk": the world file's places are defaults, and the
    plan takes the command's word over them (``Plan.assumed``); so does the scene. People
    the command placed who are not in the file (someone at the exit) stay out of it.
    """
    if not plan.assumed:
        return world
    from kejia.sim_bridge.planning import observed_world

    known = {*world.things, "agent"}
    said = [a for a in plan.initial_state
            if a[len("holds("):].split("(", 1)[1].split(",", 1)[0].rstrip(")") in known]
    return observed_world(world, said, (), observable)


def _print_report(task: str, plan: Plan, run: Monitored, pending: list[str],
                  timings: dict[str, float]) -> None:
    from kejia.planner.outcomes import Plan

    print(f"{task}  (a plan of {len(plan.steps)} steps; {len(run.steps)} steps executed in "
          "pybullet)")
    replans = iter(run.replans)
    divergences = {(d.step, d.before_step): d for d in run.divergences}
    shown: set[tuple[int, bool]] = set()

    def diverged(key: tuple[int, bool]) -> None:
        divergence = divergences[key]
        shown.add(key)
        where = "at the start" if divergence.step == 0 else \
            f"before step {divergence.step}" if divergence.before_step else \
            f"at step {divergence.step}"
        faults = f" (fault {', '.join(divergence.faults)})" if divergence.faults else ""
        print(f"      divergence {where}{faults}:")
        _print_lists(divergence.missing, divergence.unexpected)
        replanned = next(replans, None)
        if replanned is not None:
            for sentence in replanned.learned:
                print(f"      learned: {sentence}")
            new = replanned.outcome
            if isinstance(new, Plan):
                actions = " ".join(s.action for s in new.steps) or "(nothing left to do)"
                print(f"      replanned from the observed state: {actions}")
            else:
                print("      replanned from the observed state: "
                      f"{new.status.value.replace('unknown', 'no plan')} (below)")

    if (0, True) in divergences:
        diverged((0, True))
    for report in run.steps:
        if (report.t, True) in divergences:
            diverged((report.t, True))
        mark = "ok" if report.ok else "FAILED"
        print(f"  {report.t:>2}. {report.action}: {mark} ({report.detail})")
        if (report.t, False) in divergences:
            diverged((report.t, False))
    for key in sorted(set(divergences) - shown):
        diverged(key)
    for fault in pending:
        print(f"  fault {fault} never happened")
    if run.status in ("infeasible", "no_plan", "gave_up"):
        print(f"{run.status.replace('_', ' ')}: {run.reason}")
    verdict = "goal met in the observed state" if run.goal_met else \
        "goal NOT met in the observed state"
    course = "as planned" if not run.divergences else \
        f"not as planned: {_count(len(run.divergences), 'divergence')}, " \
        f"{_count(len(run.replans), 'replan')}"
    print(f"{verdict}, {course}; scene "
          f"built in {timings['build_cpu_s'] * 1000:.0f} ms, steps executed in "
          f"{timings['execute_cpu_s'] * 1000:.0f} ms of CPU")


def _print_lists(missing: list[str], unexpected: list[str]) -> None:
    if missing:
        print("      predicted, not observed: " + " ".join(missing))
    if unexpected:
        print("      observed, not predicted: " + " ".join(unexpected))


def _count(number: int, noun: str) -> str:
    return f"{number} {noun}" + ("" if number == 1 else "s")
