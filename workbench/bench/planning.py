"""``kejia bench planning``: the flat planner against Fast Downward on generated families.

For each instance of families.py: the flat planner, and, when the ``[bench]`` extra is
installed, Fast Downward A* with LM-cut (optimal) and LAMA (its first plan) on the PDDL
export of the same instance, in the same run; the hierarchical planner (macro-actions,
planner/hierarchical.py) beside the flat one. Each of the workbench's planners runs in a
worker process of its own (planner/worker.py), killed at the time limit: clingo cannot
stop a grounding, so a limit checked in process is no promise. Times are CPU seconds of
the worker (its whole life, killed or not) and of Fast Downward's child processes, as
the machine may be shared; ratios are to LAMA's time and to the optimal length.
"""

from __future__ import annotations

import contextlib
import resource
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

from kejia.grammar.errors import KejiaError
from kejia.workbench.bench.families import Instance, suite

FD_PLANNERS = {"fd-opt": ("fast-downward-opt", {}),  # astar(lmcut())
               "lama": ("fast-downward", {"fast_downward_alias": "lama-first"})}


@dataclass
class Run:
    """One planner on one instance: the plan's length (None: no plan) and CPU seconds."""

    planner: str
    length: int | None
    cpu_s: float
    status: str  # plan, no plan within N s, unsolvable, not built, not installed, …
    bound: int | None = None  # the plan's lower bound on the optimum (Plan.lower_bound)


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def bounded_run(instance: Instance, world_file: Path, time_limit: float,
                strategy: str = "flat") -> Run:
    """`flat` in a worker process killed at `time_limit`; CPU seconds of the whole worker."""
    # the planner's modules loaded here, once: each worker inherits them (forked), so
    # its CPU time is the request's, not the imports'
    import kejia.planner.hierarchical  # noqa: F401
    import kejia.workbench.dialogue.request  # noqa: F401
    import kejia.workbench.world_words  # noqa: F401
    from kejia.planner.solving import Limits, OutOfTime, PlanningError
    from kejia.planner.worker import OutOfMemory, bounded, default_memory_limit

    before = _children_cpu()
    try:
        found = bounded(lambda: flat(instance, world_file, time_limit, strategy),
                        Limits.within(time_limit), default_memory_limit())
    except OutOfTime:
        return Run(strategy, None, _children_cpu() - before, f"killed at {time_limit:g} s")
    except OutOfMemory as error:
        return Run(strategy, None, _children_cpu() - before, str(error))
    except PlanningError as error:
        return Run(strategy, None, _children_cpu() - before, f"failed: {error}")
    # the worker has been waited for: its CPU time is the children's
    return replace(found, cpu_s=_children_cpu() - before)


def flat(instance: Instance, world_file: Path, time_limit: float,
         strategy: str = "flat") -> Run:
    """The workbench's flat (or hierarchical) planner, as ``kejia plan`` runs it, here."""
    from kejia.kb.world import load_world
    from kejia.planner.outcomes import NoPlanWithin, Plan
    from kejia.planner.solving import Limits
    from kejia.transform.engine import Transformer
    from kejia.transform.ruleset import load_rules
    from kejia.workbench.dialogue.request import plan_request
    from kejia.workbench.world_words import rules_for

    start = time.process_time()
    world = load_world(world_file)
    transformer = Transformer(rules_for(load_rules([]), world))
    outcome = plan_request(transformer, world, instance.task, max_steps=120,
                           time_limit=time_limit, limits=Limits.within(time_limit),
                           strategy=strategy)
    cpu = time.process_time() - start
    if isinstance(outcome, Plan):  # a hierarchical request that fell back says "flat"
        return Run(strategy, len(outcome.steps), cpu,
                   "plan" if outcome.method == strategy else f"plan ({outcome.method})",
                   outcome.lower_bound)
    if isinstance(outcome, NoPlanWithin):  # the horizon or the time ran out
        return Run(strategy, None, cpu, f"no plan within {time_limit:g} s"
                   if "time limit" in outcome.reason else outcome.reason)
    return Run(strategy, None, cpu, outcome.status.value)


def fast_downward_installed() -> bool:
    """Whether the [bench] extra (unified-planning, up-fast-downward) is importable."""
    try:
        import unified_planning  # noqa: F401
        import up_fast_downward  # noqa: F401
    except ImportError:
        return False
    return True


def fast_downward(planner: str, domain: Path, problem: Path, time_limit: float) -> Run:
    """Fast Downward (via unified-planning) on PDDL files: its plan length and CPU time."""
    from unified_planning.engines import PlanGenerationResultStatus as Status
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner, get_environment

    get_environment().credits_stream = None
    name, params = FD_PLANNERS[planner]
    start, children = time.process_time(), _children_cpu()
    parsed = PDDLReader().parse_problem(str(domain), str(problem))
    # Fast Downward writes output.sas where it runs and leaves it when stopped at the
    # limit: run it in a folder of its own
    with tempfile.TemporaryDirectory(prefix="kejia-fd-") as work, contextlib.chdir(work), \
            OneshotPlanner(name=name, params=params) as engine:
        result = engine.solve(parsed, timeout=time_limit)
    cpu = time.process_time() - start + _children_cpu() - children
    if result.status in (Status.SOLVED_SATISFICING, Status.SOLVED_OPTIMALLY):
        return Run(planner, len(result.plan.actions), cpu, "plan")
    if result.status == Status.TIMEOUT:  # killed at the limit: its CPU time is not counted
        return Run(planner, None, 0.0, f"no plan within {time_limit:g} s")
    return Run(planner, None, cpu, result.status.name.lower())


def bench_instance(instance: Instance, folder: Path, time_limit: float,
                   with_fd: bool) -> dict[str, Any]:
    """Every planner on one instance, in this run."""
    from kejia.workbench.pddl import export_task

    world_file = instance.write(folder)
    runs = [bounded_run(instance, world_file, time_limit),
            bounded_run(instance, world_file, time_limit, "hierarchical")]
    if with_fd:
        domain, problem = export_task(world_file, instance.task).write(folder / instance.name)
        runs += [fast_downward(p, domain, problem, time_limit) for p in FD_PLANNERS]
    else:
        runs += [Run(p, None, 0.0, "not installed") for p in FD_PLANNERS]
    optimal = next((r.length for r in runs if r.planner == "fd-opt"), None) or instance.optimal
    return {"instance": instance.name, "family": instance.family, "size": instance.size,
            "optimal": optimal, "runs": [asdict(r) for r in runs]}


def run(quick: bool, time_limit: float,
        progress: Callable[[int, int, str], None] | None = None) -> dict[str, Any]:
    """The whole benchmark: every instance of the suite, each planner in turn."""
    if time_limit <= 0:
        raise KejiaError("--time-limit is a positive number of seconds")
    instances = suite(quick)
    with_fd = fast_downward_installed()
    results = []
    with tempfile.TemporaryDirectory(prefix="kejia-bench-") as folder:
        for number, instance in enumerate(instances):
            if progress is not None:
                progress(number, len(instances), instance.name)
            results.append(bench_instance(instance, Path(folder), time_limit, with_fd))
    if progress is not None:
        progress(len(instances), len(instances), "")
    return {"time_limit_s": time_limit, "fast_downward": with_fd, "instances": results}


def progress_bar(number: int, total: int, name: str) -> None:
    """A one-line progress bar on standard error."""
    done = int(30 * number / total) if total else 30
    end = "\n" if number == total else ""
    print(f"\r[{'#' * done}{'.' * (30 - done)}] {number}/{total} {name:<40}", end=end,
          file=sys.stderr, flush=True)


def _cell(run: dict[str, Any]) -> str:
    if run["length"] is not None:
        return f"{run['length']} ({run['cpu_s']:.2f} s)"
    if run["status"] in ("not built", "not installed") or not run["cpu_s"]:
        return run["status"]
    return f"{run['status']} ({run['cpu_s']:.1f} s cpu)"


def _ratio(top: float | None, bottom: float | None, digits: int = 2) -> str:
    if top is None or not bottom:
        return "-"
    return f"{top / bottom:.{digits}f}"


def report(result: dict[str, Any]) -> str:
    """The table: each planner's plan length and CPU time, and the ratios."""
    header = ("instance", "opt", "flat", "hierarchical", "bound", "FD A*+LM-cut", "LAMA",
              "flat/LAMA time", "flat/opt len", "hier/opt len", "LAMA/opt len")
    rows = [header]
    for item in result["instances"]:
        runs = {r["planner"]: r for r in item["runs"]}
        flat_run, lama = runs["flat"], runs["lama"]
        bound = runs["hierarchical"].get("bound")  # h+, or the length of a flat fallback
        rows.append((item["instance"], str(item["optimal"] or "?"), _cell(flat_run),
                     _cell(runs["hierarchical"]), "-" if bound is None else str(bound),
                     _cell(runs["fd-opt"]), _cell(lama),
                     _ratio(flat_run["cpu_s"] if flat_run["length"] else None,
                            lama["cpu_s"] if lama["length"] else None, 1),
                     _ratio(flat_run["length"], item["optimal"]),
                     _ratio(runs["hierarchical"]["length"], item["optimal"]),
                     _ratio(lama["length"], item["optimal"])))
    widths = [max(len(row[i]) for row in rows) for i in range(len(header))]
    lines = ["  ".join(cell.ljust(width) for cell, width in zip(row, widths, strict=True))
             .rstrip() for row in rows]
    lines.insert(1, "  ".join("-" * width for width in widths))
    lines.append(f"lengths in steps, times in CPU seconds (Fast Downward: with its child "
                 f"processes), each in a process killed at {result['time_limit_s']:g} s of "
                 "wall time; opt: "
                 "Fast Downward A*+LM-cut's length, else the family's own (gripper: 3n - 1, "
                 "the 47-step home: proven by A*+LM-cut beforehand); bound: the hierarchical "
                 "plan's lower bound (h+ of the delete relaxation, and the gotos every plan "
                 "makes); not gated")
    if not result["fast_downward"]:
        lines.append("Fast Downward is not installed: pip install -e '.[bench]'")
    return "\n".join(lines)


def plot(result: dict[str, Any], path: Path) -> None:
    """Time and plan length against the optimal length, or the shortest plan found.

    Where no planner proved the optimum, the shortest plan any planner found stands in
    (an upper bound), never the instance's number: the axis is a length throughout.
    """
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import matplotlib.ticker
    except ImportError:
        raise KejiaError("--plot needs matplotlib: pip install -e '.[bench]'") from None
    figure, (times, lengths) = plt.subplots(1, 2, figsize=(11, 4.5))
    items = result["instances"]
    sizes = [item["optimal"] or min((r["length"] for r in item["runs"] if r["length"]),
                                    default=None) for item in items]
    # each planner its own marker and size, so that equal points stay visible
    styles = {"flat": ("o", 90, "C0"), "hierarchical": ("s", 50, "C1"),
              "fd-opt": ("^", 30, "C2"), "lama": ("x", 30, "C3")}
    for planner, (marker, size, colour) in styles.items():
        runs = [next(r for r in item["runs"] if r["planner"] == planner) for item in items]
        solved = [(s, r) for s, r in zip(sizes, runs, strict=True)
                  if r["length"] is not None and s is not None]
        if not solved:
            continue
        style = {"label": planner, "marker": marker, "s": size,
                 **({"facecolors": "none", "edgecolors": colour} if marker in "os"
                    else {"color": colour})}
        times.scatter([s for s, _ in solved], [r["cpu_s"] for _, r in solved], **style)
        lengths.scatter([s for s, _ in solved], [r["length"] for _, r in solved], **style)
    known = [s for s in sizes if s is not None]
    if known:  # a plan on this line is as short as the optimum
        lengths.plot([min(known), max(known)], [min(known), max(known)], "k:", lw=1,
                     label="optimal")
    label = "optimal plan length (else the shortest found)"
    times.set(xlabel=label, ylabel="CPU seconds (log scale)", yscale="log",
              title="time per instance")
    times.yaxis.set_major_locator(matplotlib.ticker.LogLocator(subs=(1.0, 2.0, 5.0)))
    times.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%g"))
    times.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    lengths.set(xlabel=label, ylabel="plan length (steps)", title="plan length")
    for axes in (times, lengths):
        axes.grid(alpha=0.3)
        axes.legend()
    figure.tight_layout()
    figure.savefig(path)
    plt.close(figure)


def main_text(arguments: Any) -> tuple[dict[str, Any], str]:
    """Run the benchmark for the CLI (progress on stderr); the result and its table."""
    result = run(arguments.quick, arguments.time_limit,
                 None if arguments.json else progress_bar)
    if arguments.plot is not None:
        plot(result, arguments.plot)
    return result, report(result)


__all__: Sequence[str] = ("Run", "bounded_run", "fast_downward", "flat", "main_text", "plot",
                          "report", "run")
