"""``kejia macros learn``: macros learned from small instances, written as a macro file.

Each instance is a world file of the household substrate with a task (default "Put each
thing where it belongs.") or a PDDL problem of one domain; each is planned optimally by
the flat planner, and planner/macro_learning.py finds the macros that recur and pay off
on the held-out instances. The file is the macro schema's (rules/macros), origin: learned.
"""

from __future__ import annotations

import argparse
import re
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from kejia.grammar.errors import KejiaError
from kejia.workbench.exits import EXIT_NEGATIVE, EXIT_OK

if TYPE_CHECKING:  # the planner is imported when the verb runs, not for every CLI start
    from kejia.planner.learn_model import ActionModel
    from kejia.planner.macro_learning import Result, Trace
    from kejia.planner.outcomes import Plan

DEFAULT_TASK = "Put each thing where it belongs."
MIN_PAYOFF = 0.1  # the share of held-out steps a macro must save


def add_parser(verbs: Any) -> None:
    """The ``macros`` verb and its ``learn`` action."""
    macros = verbs.add_parser("macros", help="learn macro-actions from small instances")
    macros.add_argument("action", choices=["learn"])
    macros.add_argument("--world", type=Path, action="append", default=[], metavar="W",
                        help="a small instance's world file (repeatable)")
    macros.add_argument("--task", default=DEFAULT_TASK,
                        help=f"the task of every world (default: \"{DEFAULT_TASK}\")")
    macros.add_argument("--pddl", type=Path, nargs="+", metavar="FILE",
                        help="a PDDL domain and its small problems, instead of worlds")
    macros.add_argument("-o", "--output", type=Path, required=True, metavar="FILE",
                        help="the macro file to write (YAML, the rules/macros schema)")
    macros.add_argument("--time-limit", type=float, default=20.0, metavar="SECONDS",
                        help="seconds of planning per instance (default 20)")
    macros.add_argument("--max-steps", type=int, default=30,
                        help="the longest plan an instance may need (default 30)")
    macros.add_argument("--min-payoff", type=float, default=MIN_PAYOFF,
                        help="the share of held-out steps a macro must save beyond the "
                        f"macros kept before it (default {MIN_PAYOFF})")


def run_macros(arguments: argparse.Namespace) -> int:
    """Learn the macros and write them; exit 1 when none pays off."""
    from kejia.kb.atomic import write_atomic
    from kejia.planner.macro_learning import Settings, learn

    if arguments.pddl and arguments.world:
        raise KejiaError("give --world files or --pddl DOMAIN PROBLEM…, not both")
    if arguments.pddl:
        if len(arguments.pddl) < 3:
            raise KejiaError("--pddl takes a domain and at least two problems")
        model, traces, substrate = pddl_traces(arguments.pddl[0], arguments.pddl[1:],
                                               arguments.max_steps, arguments.time_limit)
    elif arguments.world:
        model, traces = world_traces(arguments.world, arguments.task, arguments.max_steps,
                                     arguments.time_limit)
        substrate = "household"
    else:
        raise KejiaError("give the small instances: --world W (repeatable) or "
                         "--pddl DOMAIN PROBLEM…")
    result = learn(model, traces, Settings(min_payoff=arguments.min_payoff))
    print(summary(result))
    if not result.kept:
        print(f"kejia macros: no macro pays off on the held-out instances "
              f"({', '.join(result.held_out)}): no file written", file=sys.stderr)
        return EXIT_NEGATIVE
    _check_output(arguments.output)
    # wanted(F), the hierarchical planner's relevance: a macro only for what the goal wants
    # a PDDL domain's macro level plans with the actions its plans took beside the macros
    # (gripper: move back, and a drop of the odd ball); the workbench's substrate with all
    write_atomic(arguments.output, macro_yaml(result, substrate,
                                              primitives=bool(arguments.pddl)))
    print(f"wrote {arguments.output}")
    return EXIT_OK


def _check_output(path: Path) -> None:
    if path.is_dir():
        raise KejiaError(f"{path} is a folder: give the macro file to write (e.g. {path}/"
                         "learned.yaml)")
    if not path.parent.is_dir():
        raise KejiaError(f"{path}: no folder {path.parent} to write it in")


def world_traces(worlds: Sequence[Path], task: str, max_steps: int, time_limit: float
                 ) -> tuple[ActionModel, list[Trace]]:
    """The household action model and an optimal plan of the task in each world."""
    from kejia.kb.world import load_world
    from kejia.planner.learn_model import substrate_model
    from kejia.planner.macro_learning import trace_of
    from kejia.planner.substrate import default_substrate
    from kejia.transform.engine import Transformer
    from kejia.transform.ruleset import load_rules
    from kejia.workbench.dialogue.request import plan_request
    from kejia.workbench.world_words import rules_for

    rules = load_rules([])
    traces = []
    for path in worlds:
        if not path.exists():
            raise KejiaError(f"{path}: no such world file")
        world = load_world(path)
        outcome = plan_request(Transformer(rules_for(rules, world)), world, task,
                               max_steps=max_steps, time_limit=time_limit)
        plan = _plan(outcome, path)
        traces.append(trace_of(path.stem, plan.initial_state,
                               [(s.action, s.state) for s in plan.steps]))
    return substrate_model(default_substrate()), traces


def pddl_traces(domain: Path, problems: Sequence[Path], max_steps: int, time_limit: float
                ) -> tuple[ActionModel, list[Trace], str]:
    """The PDDL domain's action model and an optimal plan of each problem."""
    from kejia.planner.learn_model import pddl_model
    from kejia.planner.macro_learning import trace_of
    from kejia.planner.pddl_import import PddlPlanner, read

    traces, model = [], None
    for path in problems:
        problem = read(domain, path)
        planner = PddlPlanner(problem, max_steps, time_limit)
        plan = _plan(planner.plan(), path)
        model = model or pddl_model(problem, planner.names)
        traces.append(trace_of(path.stem, plan.initial_state,
                               [(s.action, s.state) for s in plan.steps]))
    assert model is not None  # at least two problems
    found = re.search(r"\(\s*domain\s+([^\s)]+)", domain.read_text(encoding="utf-8"), re.I)
    return model, traces, re.sub(r"[^a-z0-9_]", "_", found.group(1).lower()) if found else "pddl"


def _plan(outcome: Any, path: Path) -> Plan:
    from kejia.planner.outcomes import Plan

    if isinstance(outcome, Plan):
        if not outcome.steps:
            raise KejiaError(f"{path}: the task already holds there (an empty plan): give "
                             "instances with something to do")
        return outcome
    json = outcome.to_json()
    why = json.get("reason") or json.get("question") or json.get("status")
    raise KejiaError(f"{path}: no plan to learn from: {why} (a smaller instance, or a "
                     "larger --time-limit / --max-steps)")


def summary(result: Result) -> str:
    """What was learned, in a few lines."""
    lines = [f"learned from {len(result.learned_from)} instances, checked on "
             f"{len(result.held_out)} ({result.held_out_steps} steps); "
             f"{result.candidates} candidate macros, {len(result.kept)} kept"]
    for kept in result.kept:
        lines.append(f"  {kept.macro.task}({','.join(kept.macro.parameters)}): "
                     f"{', '.join(kept.macro.subtasks)} — seen {kept.seen} times in "
                     f"{kept.instances} instances, saves {kept.payoff:.0%} of held-out steps")
    return "\n".join(lines)


def macro_yaml(result: Result, substrate: str, wanted: bool = True,
               primitives: bool = False) -> str:
    """The macro file of the kept macros (the rules/macros schema, origin: learned).

    With `wanted`, a macro applies only where the task's goal wants what it did for the
    task in every plan it was learned from (``wanted(on(O,P))``, the hierarchical planner's
    relevance): not every thing to every place. With `primitives`, the file's
    `primitives:` lists the actions the learned-from plans took beside the macros: the
    only primitives the macro level plans with (the hierarchical PDDL planner tries all
    of them when it finds no plan so).
    """
    tasks = []
    for kept in result.kept:
        macro = kept.macro
        where = [*(f"wanted({f})" for f in macro.lasting if wanted), *macro.where]
        method = {"method": "learned", "where": where, "pre": list(macro.pre),
                  "subtasks": list(macro.subtasks), "effects": list(macro.effects),
                  "deletes": list(macro.deletes),
                  "stats": {"seen": kept.seen, "instances": kept.instances,
                            "payoff": kept.payoff}}
        tasks.append({"task": macro.task, "parameters": list(macro.parameters),
                      "description": "learned: " + ", ".join(macro.subtasks),
                      "origin": "learned", "methods": [method]})
    import yaml

    header = (f"# Learned by `kejia macros learn` from {', '.join(result.learned_from)};\n"
              f"# checked on {', '.join(result.held_out)} (payoff: the share of their optimal\n"
              "# plans' steps each macro saves beyond those above it).\n")
    document: dict[str, Any] = {"macros": 1, "substrate": substrate}
    if primitives and result.primitives:
        document["primitives"] = list(result.primitives)
    document["tasks"] = tasks
    body = yaml.safe_dump(document,
                          sort_keys=False, default_flow_style=False, width=100)
    return header + body
