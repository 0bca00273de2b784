"""``kejia bench sim``: the Category I manipulation plans of ``kejia bench gpsr-plan``, in physics.

The commands are gpsr-plan's own (``gpsr_plan.generated``: the GPSR generator's Category I
commands, the same seeds); each is planned as gpsr-plan plans it, and every plan that
moves a thing (a ``pick_up`` step) is executed in the pybullet bridge with monitoring and
replanning (sim_bridge/monitor.py, as ``kejia sim`` does, replans in process). The figure
is the share whose observed final state meets the goal (issue 11: at least 95 %); the
others are grouped by why:

- ``layout``: the scene cannot show the world as the plan assumes it (a world the layout
  cannot fit, someone the command places whom the scene does not have, no free room);
- ``reach``: a routine refused for distance or size (out of reach, too big, no way through,
  blocked);
- ``physics``: every routine did its part, and the observed state still is not the goal
  (something fell, slipped, or came to rest elsewhere).

Per executed step: the median CPU and wall time of the routine and the observation after it.
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path
from typing import Any

from kejia.grammar.errors import KejiaError
from kejia.kb.world import World, load_world
from kejia.planner.outcomes import Plan
from kejia.transform.ruleset import RuleSet

LAYOUT = "gpsr_arena"
TARGET = 0.95
MANIPULATION = ("pick_up",)  # a plan with one of these steps moves a thing
REACH = ("out of reach", "too big", "no way from", "blocked by", "no free hand")
LAYOUT_WORDS = ("is not in the scene", "no place of the scene", "no free room",
                "not a thing of the scene", "is no place")


def why_failed(run: Any) -> tuple[str, str]:
    """The group (physics, reach, layout) of a run whose goal is not met, and the detail."""
    failed = [s for s in run.steps if not s.ok]
    for step in failed:
        if any(word in step.detail for word in LAYOUT_WORDS):
            return "layout", f"{step.action}: {step.detail}"
        if any(word in step.detail for word in REACH):
            return "reach", f"{step.action}: {step.detail}"
    if run.status in ("infeasible", "no_plan", "gave_up") and run.reason:
        first = run.reason.splitlines()[0]
        if failed:
            return "physics", f"{failed[0].action}: {failed[0].detail}; then {first}"
        return "physics", f"{run.status}: {first}"
    missing = run.divergences[-1].missing if run.divergences else []
    return "physics", "predicted, not observed: " + " ".join(missing[:3])


def execute_command(command: str, world: World, rules: RuleSet, transformer: Any,
                    dims: Any) -> dict[str, Any] | None:
    """One command planned (as gpsr-plan does) and, if its plan moves a thing, executed."""
    from kejia.planner.solving import Limits
    from kejia.sim_bridge.dimensions import SimError
    from kejia.sim_bridge.monitor import monitor
    from kejia.sim_bridge.planning import replan
    from kejia.sim_bridge.scene import build_scene
    from kejia.workbench.bench.gpsr_plan import MAX_STEPS, TIME_LIMIT
    from kejia.workbench.dialogue.request import plan_request
    from kejia.workbench.sim_command import _as_said

    time_limit = TIME_LIMIT["category1"]
    try:
        plan = plan_request(transformer, world, command, max_steps=MAX_STEPS,
                            time_limit=time_limit)
    except KejiaError:
        return None
    if not isinstance(plan, Plan) or not any(s.action.split("(")[0] in MANIPULATION
                                             for s in plan.steps):
        return None
    observable = dims.get("observe", "observed")

    def replanner(observed: Any, believed: Any, learned: Any, max_steps: int) -> Any:
        return replan(world, rules, command, (), observed, believed, learned, observable,
                      max_steps, Limits.within(time_limit), plan)

    row: dict[str, Any] = {"command": command, "plan": [s.action for s in plan.steps]}
    cpu = time.process_time()
    try:
        scene = build_scene(_as_said(world, plan, observable), dims)
    except SimError as error:
        return {**row, "goal_met": False, "group": "layout",
                "why": str(error).splitlines()[0], "steps": [], "build_s": 0.0}
    row["build_s"] = time.process_time() - cpu
    try:
        run = monitor(scene, plan, replanner, None, 3, MAX_STEPS)
    finally:
        scene.close()
    row.update(goal_met=run.goal_met, as_planned=not run.divergences,
               replans=len(run.replans),
               steps=[{"action": s.action, "ok": s.ok, "cpu_s": s.cpu_s, "wall_s": s.wall_s}
                      for s in run.steps])
    if not run.goal_met:
        row["group"], row["why"] = why_failed(run)
    return row


def bench_sim(folder: Path, seeds: tuple[int, ...], n: int, rules: RuleSet,
              examples: Path = Path("examples")) -> dict[str, Any]:
    """Every Category I manipulation plan on the arena, executed; the figures."""
    from kejia.sim_bridge.dimensions import load_dimensions
    from kejia.transform.engine import Transformer
    from kejia.workbench.bench.gpsr_plan import generated
    from kejia.workbench.world_words import rules_for

    world = load_world(examples / LAYOUT)
    transformer = Transformer(rules_for(rules, world))
    dims = load_dimensions()
    items = generated(folder, seeds, n, "category1")
    started = time.perf_counter()
    rows = [r for r in (execute_command(i["command"], world, rules, transformer, dims)
                        for i in items) if r is not None]
    steps = [s for r in rows for s in r["steps"]]
    cpu = sorted(s["cpu_s"] for s in steps) or [0.0]
    wall = sorted(s["wall_s"] for s in steps) or [0.0]
    builds = sorted(r["build_s"] for r in rows if r["build_s"]) or [0.0]
    met = sum(r["goal_met"] for r in rows)
    failures: dict[str, list[dict[str, str]]] = {}
    for row in rows:
        if not row["goal_met"]:
            failures.setdefault(row["group"], []).append({"command": row["command"],
                                                          "why": row["why"]})
    return {"layout": LAYOUT, "seeds": list(seeds), "per_seed": n, "commands": len(items),
            "executed": len(rows), "goal_met": met,
            "share": met / len(rows) if rows else 0.0,
            "as_planned": sum(bool(r.get("as_planned")) for r in rows),
            "target": TARGET, "failures": failures,
            "step_time": {"steps": len(steps), "cpu_median_s": statistics.median(cpu),
                          "cpu_worst_s": cpu[-1], "wall_median_s": statistics.median(wall),
                          "wall_worst_s": wall[-1]},
            "build_cpu_median_s": statistics.median(builds),
            "wall_s": time.perf_counter() - started}


def target_met(result: dict[str, Any]) -> bool:
    """At least 95 % of the executed plans meet their goal in the observed state."""
    return bool(result["executed"]) and result["share"] >= TARGET


def report(result: dict[str, Any], failures: int = 5) -> str:
    """The share, the failures by group (the first `failures` of each), the step times."""
    t = result["step_time"]
    lines = [f"GPSR Category I manipulation plans in physics ({result['layout']}): "
             f"{result['goal_met']} of {result['executed']} ({result['share']:.1%}) meet the "
             f"goal in the observed state ({result['as_planned']} as planned); target "
             f"{result['target']:.0%}; {result['executed']} of {result['commands']} commands "
             "got a plan that moves a thing"]
    for group, rows in sorted(result["failures"].items()):
        lines.append(f"  {group}: {len(rows)}")
        lines += [f"    {r['command']} | {r['why']}" for r in rows[:failures]]
    lines.append(f"per step ({t['steps']} executed): median {t['cpu_median_s'] * 1000:.1f} ms "
                 f"CPU, {t['wall_median_s'] * 1000:.1f} ms wall (worst "
                 f"{t['cpu_worst_s'] * 1000:.0f} ms CPU, {t['wall_worst_s'] * 1000:.0f} ms "
                 f"wall); scene built in a median {result['build_cpu_median_s'] * 1000:.0f} ms "
                 "CPU")
    return "\n".join(lines)
