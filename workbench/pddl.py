"""``kejia export pddl`` (a world and a task as PDDL) and ``kejia plan --pddl`` (PDDL in).

The task is understood as ``kejia plan`` understands it (referents resolved, things taken
as said, the taught sentences composed); where the planner would start, the world and the
composed program are taken instead, and written as PDDL (planner/pddl_export.py).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from kejia.grammar.errors import KejiaError
from kejia.kb.world import World, load_world
from kejia.planner.compose import Parts
from kejia.planner.pddl_export import Export, export
from kejia.transform.engine import Transformer
from kejia.transform.ruleset import load_rules
from kejia.workbench.exits import EXIT_NEGATIVE, EXIT_OK


def understand(transformer: Transformer, world: World, task: str,
               teach: Sequence[str] = ()) -> tuple[World, Parts] | Any:
    """The world and composed program the planner would get, or the request's outcome.

    The request is understood as for planning (a question back, an impossible reference
    end it earlier, as an outcome), and its program composed, but no planner is made.
    """
    from kejia.workbench.dialogue import request

    understood = request.understand(transformer, world, task, teach)
    if not isinstance(understood, request.Understood):
        return understood
    return understood.world, understood.parts()


def export_task(world_path: Path, task: str, teach: Sequence[str] = (),
                rules: Sequence[Path] = ()) -> Export:
    """The PDDL export of a task in a world file; a KejiaError when it cannot be written."""
    from kejia.workbench.world_words import rules_for

    world = load_world(world_path)
    transformer = Transformer(rules_for(load_rules(list(rules)), world))
    understood = understand(transformer, world, task, teach)
    if not isinstance(understood, tuple):
        raise KejiaError(f"no PDDL for this task: {understood.to_json().get('reason') or ''}"
                         f"{understood.to_json().get('question') or ''}".rstrip(": "))
    world, parts = understood
    return export(world.asp(), parts, name=world_path.stem)


def run_export(arguments: argparse.Namespace) -> int:
    """Write the PDDL domain and problem; say which taught rules it leaves out."""
    if arguments.format != "pddl":
        raise KejiaError(f"unknown export format {arguments.format!r}: pddl")
    written = export_task(arguments.world, arguments.task, arguments.teach, arguments.rules)
    domain, problem = written.write(arguments.output)
    print(f"wrote {domain} and {problem}")
    for note in written.notes:
        print(f"note: {note}", file=sys.stderr)
    return EXIT_OK


def run_plan_pddl(arguments: argparse.Namespace) -> int:
    """Plan a STRIPS PDDL problem, flat or with macros; the plan in the IPC format.

    The whole request (reading the files, grounding, solving) runs in a worker killed at
    --time-limit (planner/worker.py): "no answer within N s", exit 1, as `kejia plan`.
    With ``--macros FILE`` (``kejia macros learn --pddl``) and ``--planner hierarchical``
    or ``auto``, the hierarchical planner plans over the problem's program
    (planner/pddl_hierarchical.py), checked against the flat program; flat when it finds
    no plan. Without macros a PDDL domain has none of its own: flat.
    """
    from kejia.planner.outcomes import NoPlanWithin, Plan
    from kejia.planner.pddl_import import Names, PddlPlanner, ipc_plan, read
    from kejia.planner.solving import Limits
    from kejia.workbench.commands import check_limits
    from kejia.workbench.dialogue.bounded import within

    check_limits(arguments)
    if arguments.world is not None or arguments.task is not None:
        raise KejiaError("--pddl plans the PDDL problem: give no task nor --world with it")
    strategy = getattr(arguments, "planner", "auto")
    macros = list(getattr(arguments, "macros", None) or [])
    if strategy == "hierarchical" and not macros:
        raise KejiaError("--pddl with --planner hierarchical needs --macros FILE: learn them "
                         "with `kejia macros learn --pddl DOMAIN PROBLEM… -o FILE`")
    for path in macros:
        if not path.is_file():
            raise KejiaError(f"{path}: no such macro file (--macros)")
    limits = Limits.within(arguments.time_limit)  # the request has arrived

    def request() -> tuple[Plan | NoPlanWithin, Names]:
        # in the worker: reading the files and every grounding are bounded too
        problem = read(*arguments.pddl)
        if macros and strategy != "flat":
            from kejia.planner.pddl_hierarchical import plan_pddl

            return plan_pddl(problem, arguments.pddl[0], macros, arguments.max_steps, limits)
        planner = PddlPlanner(problem, arguments.max_steps, arguments.time_limit, limits)
        return planner.plan(), planner.names

    answer = within(request, limits, arguments.memory_limit)
    outcome, names = (answer, Names()) if isinstance(answer, NoPlanWithin) else answer
    if arguments.json:
        print(json.dumps(outcome.to_json()))
    elif isinstance(outcome, Plan):
        print(f"plan of {len(outcome.steps)} steps ({outcome.time_s * 1000:.0f} ms, "
              f"{outcome.method}):")
        print(ipc_plan(outcome, names), end="")
    else:
        print(outcome.reason)
    if isinstance(outcome, Plan) and arguments.plan_out is not None:
        arguments.plan_out.write_text(ipc_plan(outcome, names), encoding="utf-8")
    return EXIT_OK if isinstance(outcome, Plan) else EXIT_NEGATIVE
