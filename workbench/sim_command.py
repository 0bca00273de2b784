"""``kejia sim``: a task planned, then executed in pybullet step by step.

Each step's predicted state is compared with the observed one; at a divergence execution
stops and the task is planned again from the observed state (sim_bridge/monitor.py, up
to ``--max-replans``), with ``--fault`` injecting faults (sim_bridge/faults.py).

The plans come from the workbench's own planner, each in a worker bounded like ``kejia
plan``, with what ``--kb DIR`` knows (taught, read from a manual) in the KB's world; the
scene, the routines and the observation are sim_bridge's. Exit 0 when the
goal holds in the observed final state, 1 when it does not (no plan, infeasible, given
up), 2 for bad input (a bad --fault and pybullet missing included).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

from kejia.grammar.errors import KejiaError
from kejia.workbench.exits import EXIT_BAD_INPUT, EXIT_NEGATIVE, EXIT_OK

if TYPE_CHECKING:
    from collections.abc import Iterator, Sequence

    from kejia.kb.world import World
    from kejia.planner.outcomes import Plan
    from kejia.sim_bridge.monitor import Monitored
    from kejia.transform.engine import Translation
    from kejia.transform.ruleset import RuleSet
    from kejia.workbench.dialogue.outcomes import RequestOutcome


def add_parser(verbs: Any) -> None:
    """The ``sim`` verb's arguments."""
    sim = verbs.add_parser("sim", help="plan a task and execute it in physics (pybullet, "
                           "the [sim] extra): predicted against observed, step by step")
    sim.add_argument("task", help="the task, e.g. \"Put the green can on the table.\"")
    sim.add_argument("--world", type=Path,
                     help="a world file, or an example folder holding world.yaml (with --kb: "
                     "the KB's own, which it may name)")
    sim.add_argument("--kb", metavar="DIR", type=Path,
                     help="plan with what this knowledge base knows (taught, read from a "
                     "manual) in its world; it is read, not changed")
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
                     "move:THING:PLACE@STEP, stuck:DOOR, ignore:BUTTON[:N|:all] (the "
                     "first N presses, or every one, do not take), "
                     "request:\"TASK\"@STEP (a new request before that step, planned "
                     "with what is left of the task)")
    sim.add_argument("--snapshots", type=Path, metavar="DIR",
                     help="write a PNG of the scene at the start and after each step into "
                     "DIR (00-start.png, 01-pick_up-red_can.png, ...)")
    sim.add_argument("--json", action="store_true", help="print the run as JSON (schema 1)")
    sim.add_argument("--rules", metavar="DIR", action="append", default=[], type=Path,
                     help="a folder of lexicon/transformation modules on top of the defaults")


def run_sim(arguments: argparse.Namespace) -> int:
    """Plan, build the scene, execute with monitoring and replanning; print the report."""
    from kejia.grammar.language import language_of
    from kejia.kb.world import load_world
    from kejia.planner.outcomes import Plan
    from kejia.planner.solving import Limits
    from kejia.sim_bridge.dimensions import load_dimensions
    from kejia.sim_bridge.faults import FaultError, parse_faults
    from kejia.transform.engine import Transformer
    from kejia.transform.ruleset import load_rules
    from kejia.workbench.commands import _print_outcome, check_limits
    from kejia.workbench.dialogue.bounded import within
    from kejia.workbench.dialogue.explain import outcome_json, outcome_said
    from kejia.workbench.dialogue.outcomes import RequestError
    from kejia.workbench.dialogue.request import plan_request
    from kejia.workbench.dialogue.templates import replies, sim_replies
    from kejia.workbench.world_words import rules_for

    started = time.perf_counter()
    check_limits(arguments)
    if arguments.max_replans < 0:
        raise FaultError(f"--max-replans {arguments.max_replans}: give 0 or more")
    if arguments.kb is None and arguments.world is None:
        raise KejiaError("kejia sim needs --world W (a world file or an example folder), or "
                         "--kb DIR (a knowledge base, planned in its own world)")
    dims = load_dimensions(arguments.dimensions)  # a bad file is reported before planning
    knowledge: list[Translation] = []
    if arguments.kb is not None:
        with _kb_session(arguments) as session:
            world = session.world()
            rules = session.transformer.rules
            knowledge = [k.translation for _, k in session.items()]
    else:
        world = load_world(arguments.world)
        rules = load_rules(arguments.rules)
    faults = parse_faults(arguments.fault, world, dims)
    for fault in faults.faults:
        if fault.kind == "request":
            _check_request(fault.text, fault.thing, rules, world)
    snapshots = None
    if arguments.snapshots is not None:
        from kejia.sim_bridge.snapshots import Snapshots

        snapshots = Snapshots(arguments.snapshots)

    def request() -> RequestOutcome:
        transformer = Transformer(rules_for(rules, world))
        return plan_request(transformer, world, arguments.task, arguments.teach, None,
                            arguments.max_steps, arguments.time_limit, limits=limits,
                            knowledge=knowledge)

    limits = Limits.within(arguments.time_limit)
    outcome = within(request, limits, arguments.memory_limit)
    planned = time.perf_counter()
    lang = language_of(arguments.task)  # the run is said in the task's language
    if not isinstance(outcome, Plan):
        if arguments.json:
            print(json.dumps({"schema": 1, "status": "not_planned", "lang": lang,
                              "plan": outcome_json(outcome, world, lang), "goal_met": False},
                             ensure_ascii=False))
        elif lang != "en":  # the question back or the reason, as the dialogue says it
            say = replies(lang)
            print(outcome_said(outcome, world, lang) + "".join(
                say("because_of", what=c.sentence or c.fact, source=c.source)
                for c in getattr(outcome, "culprits", ())))
        else:
            _print_outcome(outcome)
        return EXIT_BAD_INPUT if isinstance(outcome, RequestError) else EXIT_NEGATIVE

    from kejia.sim_bridge.planning import replan
    from kejia.sim_bridge.run import carry_out

    def replanner(observed: Sequence[str], believed: Sequence[str], learned: Sequence[str],
                  max_steps: int) -> RequestOutcome:
        bound = Limits.within(arguments.time_limit)  # each replan has the request's time
        requests = faults.requests()  # arrived during execution: planned with the rest
        return within(lambda: replan(world, rules, arguments.task, arguments.teach, observed,
                                     believed, learned, dims.get("observe", "observed"),
                                     max_steps, bound, outcome, requests, knowledge),
                      bound, arguments.memory_limit)

    carried = carry_out(world, outcome, replanner, dims, faults, arguments.max_replans,
                        arguments.max_steps, snapshots)
    run = carried.run
    timings = {"plan_wall_s": round(planned - started, 3), **carried.timings,
               "wall_s": round(time.perf_counter() - started, 3)}
    if arguments.json:
        print(json.dumps({
            "schema": 1, "status": run.status, "reason": run.reason or None, "lang": lang,
            "goal_met": run.goal_met, "as_planned": not run.divergences,
            "plan": outcome_json(outcome, world, lang),
            "steps": [r.to_json() for r in run.steps],
            "divergences": [d.to_json() for d in run.divergences],
            "replans": [r.to_json() for r in run.replans],
            "faults": {"happened": [{"step": s, "fault": f} for s, f in faults.happened],
                       "never_happened": faults.pending()},
            "requests": faults.requests(),
            "final_state": run.final_state,
            "snapshots": [str(p) for p in snapshots.written] if snapshots else [],
            "timings": timings}, ensure_ascii=False))
    else:
        _print_report(arguments.task, outcome, run, faults.pending(), timings, lang, world)
        if snapshots is not None:
            print(sim_replies(lang)("snapshots", count=len(snapshots.written),
                                    folder=arguments.snapshots))
    return EXIT_OK if run.goal_met else EXIT_NEGATIVE


@contextlib.contextmanager
def _kb_session(arguments: argparse.Namespace) -> Iterator[Any]:
    """The session of an existing KB (--kb), closed after its knowledge is read.

    ``kejia sim`` starts no KB: a folder without one is bad input, saying how to start it.
    """
    from kejia.kb.folder import KNOWLEDGE
    from kejia.workbench.dialogue.session import open_session

    folder = arguments.kb
    if not (folder / KNOWLEDGE).exists():
        raise KejiaError(f"{folder}: no knowledge base there; start one with kejia ask, "
                         f"teach or read --kb {folder} --world W (kejia sim only reads it)")
    session = open_session(folder, arguments.world, arguments.rules, arguments.max_steps,
                           arguments.time_limit, arguments.memory_limit)
    try:
        if session.kb.dialogue_problem:
            print(f"kejia: {session.kb.dialogue_problem}", file=sys.stderr)
        yield session
    finally:
        session.kb.close()


def _as_said(world: World, plan: Plan, observable: Sequence[str]) -> World:
    """sim_bridge.run.as_said (kept here for kejia bench sim)."""
    from kejia.sim_bridge.run import as_said

    return as_said(world, plan, observable)


def _check_request(text: str, task: str, rules: RuleSet, world: World) -> None:
    """A request fault's task must be a task of the LSNL: else bad input, said before planning."""
    from kejia.grammar.errors import KejiaError
    from kejia.sim_bridge.faults import FaultError
    from kejia.transform.engine import Transformer
    from kejia.workbench.world_words import rules_for

    try:
        structures = Transformer(rules_for(rules, world)).drs(task)
    except KejiaError as error:
        raise FaultError(f"--fault {text!r}: {task!r} is no sentence: {error}") from None
    if not any(drs.mood == "command" for drs in structures):
        raise FaultError(f"--fault {text!r}: {task!r} is not a task; a request is a command "
                         "such as \"Bring me the book.\"")


def _print_report(task: str, plan: Plan, run: Monitored, pending: list[str],
                  timings: dict[str, float], lang: str, world: World) -> None:
    from kejia.sim_bridge.report import closing_lines, event_lines
    from kejia.workbench.dialogue.templates import sim_replies

    print(sim_replies(lang)("heading", task=task, count=len(plan.steps),
                            executed=len(run.steps)))
    for event in run.events:
        for line in event_lines(event, lang, world):
            print(line)
    for line in closing_lines(run, pending, timings, lang, world):
        print(line)
