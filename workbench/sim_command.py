"""``kejia sim``: a task planned, then executed in pybullet step by step.

Each step's predicted state is reported against the observed one (issue 11; no
replanning yet).

The plan comes from the workbench's own planner, in a worker bounded like ``kejia plan``;
the scene, the routines and the observation are sim_bridge's. Exit 0 when every step was
done and observed as predicted, 1 when a step failed or diverged (or no plan), 2 for bad
input (pybullet missing included).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

from kejia.workbench.exits import EXIT_BAD_INPUT, EXIT_NEGATIVE, EXIT_OK

if TYPE_CHECKING:
    from kejia.sim_bridge.execute import StepReport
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
    sim.add_argument("--json", action="store_true", help="print the run as JSON (schema 1)")
    sim.add_argument("--rules", metavar="DIR", action="append", default=[], type=Path,
                     help="a folder of lexicon/transformation modules on top of the defaults")


def run_sim(arguments: argparse.Namespace) -> int:
    """Plan, build the scene, execute and compare; print the report."""
    from kejia.kb.world import load_world
    from kejia.planner.outcomes import Plan
    from kejia.planner.solving import Limits
    from kejia.sim_bridge.dimensions import load_dimensions
    from kejia.transform.engine import Transformer
    from kejia.transform.ruleset import load_rules
    from kejia.workbench.commands import _print_outcome, check_limits
    from kejia.workbench.dialogue.bounded import within
    from kejia.workbench.dialogue.outcomes import RequestError
    from kejia.workbench.dialogue.request import plan_request
    from kejia.workbench.world_words import rules_for

    started = time.perf_counter()
    check_limits(arguments)
    dims = load_dimensions(arguments.dimensions)  # a bad file is reported before planning
    world = load_world(arguments.world)
    limits = Limits.within(arguments.time_limit)
    rules = load_rules(arguments.rules)

    def request() -> RequestOutcome:
        transformer = Transformer(rules_for(rules, world))
        return plan_request(transformer, world, arguments.task, arguments.teach, None,
                            arguments.max_steps, arguments.time_limit, limits=limits)

    outcome = within(request, limits, arguments.memory_limit)
    planned = time.perf_counter()
    if not isinstance(outcome, Plan):
        if arguments.json:
            print(json.dumps({"schema": 1, "status": "not_planned", "plan": outcome.to_json()}))
        else:
            _print_outcome(outcome)
        return EXIT_BAD_INPUT if isinstance(outcome, RequestError) else EXIT_NEGATIVE

    from kejia.sim_bridge.execute import execute, initial_divergence
    from kejia.sim_bridge.observe import observe
    from kejia.sim_bridge.scene import build_scene

    cpu = time.process_time()
    scene = build_scene(world, dims)
    built = time.process_time()
    try:
        missing, unexpected = initial_divergence(scene, outcome)
        reports = execute(scene, outcome)
        final = sorted(observe(scene))
    finally:
        scene.close()
    done = time.process_time()
    as_planned = not missing and not unexpected and all(r.ok and not r.diverged
                                                        for r in reports)
    timings = {"plan_wall_s": round(planned - started, 3),
               "build_cpu_s": round(built - cpu, 4), "execute_cpu_s": round(done - built, 4),
               "wall_s": round(time.perf_counter() - started, 3)}
    if arguments.json:
        print(json.dumps({
            "schema": 1, "status": "executed", "as_planned": as_planned,
            "plan": outcome.to_json(),
            "initial": {"predicted_not_observed": missing, "observed_not_predicted": unexpected},
            "steps": [r.to_json() for r in reports],
            "divergences": [r.t for r in reports if r.diverged],
            "final_state": final, "timings": timings}))
    else:
        _print_report(arguments.task, reports, missing, unexpected, as_planned, timings)
    return EXIT_OK if as_planned else EXIT_NEGATIVE


def _print_report(task: str, reports: list[StepReport], missing: list[str],
                  unexpected: list[str], as_planned: bool, timings: dict[str, float]) -> None:
    print(f"{task}  ({len(reports)} steps executed in pybullet)")
    if missing or unexpected:
        print("  at the start the scene differs from the plan's world:")
        _print_lists(missing, unexpected)
    for report in reports:
        mark = "ok" if report.ok else "FAILED"
        print(f"  {report.t:>2}. {report.action}: {mark} ({report.detail})")
        if report.diverged:
            _print_lists(report.missing, report.unexpected)
    verdict = "as planned" if as_planned else "not as planned"
    print(f"{verdict}; scene built in {timings['build_cpu_s'] * 1000:.0f} ms, executed in "
          f"{timings['execute_cpu_s'] * 1000:.0f} ms of CPU")


def _print_lists(missing: list[str], unexpected: list[str]) -> None:
    if missing:
        print("      predicted, not observed: " + " ".join(missing))
    if unexpected:
        print("      observed, not predicted: " + " ".join(unexpected))
