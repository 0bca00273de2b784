"""``Do it.``: the session carries out its last plan in the pybullet bridge (issue 11).

The plan is executed in a scene of the KB's world as ``kejia sim`` executes one
(sim_bridge.run.carry_out: each step's predicted against observed state, a replan from
the observed state at a divergence, the goal judged on the observed final state); the
replans use the KB's knowledge, each in a worker the session can stop. Each step,
divergence and replan is told to the session's `progress` as it happens (the TUI's
dialogue, ``kejia ask``'s output); a cancel (the TUI's Esc) stops the run before its
next step. pybullet (the ``[sim]`` extra) is imported only here, only when asked.
"""

from __future__ import annotations

import importlib.util
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from kejia.grammar.errors import KejiaError
from kejia.planner.outcomes import Plan
from kejia.planner.solving import Limits
from kejia.workbench.dialogue.reply import Reply
from kejia.workbench.dialogue.templates import replies

if TYPE_CHECKING:
    import threading

    from kejia.workbench.dialogue.conversation import Conversation
    from kejia.workbench.dialogue.outcomes import RequestOutcome

NEEDS_SIM = ("carrying out a plan needs the simulation (pybullet, the [sim] extra): "
             "pip install -e '.[sim]' (Linux x86-64 wheels exist up to Python 3.11)")


@dataclass(frozen=True)
class Planned:
    """The session's last plan: its task, the answer to its question back, the key it had."""

    task: str
    answer: str | None
    plan: Plan
    key: tuple[int, ...]  # the session's key when it was made (a change of the KB: replan)


def carry_out(session: Conversation, planned: Planned | None, key: tuple[int, ...],
              time_limit: float, cancel: threading.Event,
              progress: Callable[[str], object] | None) -> Reply:
    """The last plan executed in physics; the reply says how it went.

    `key` is the session's now (a plan made under another is made again), `time_limit`
    each replan's seconds, and a set `cancel` stops the run before its next step. With
    `progress`, each line is told as it happens and the reply holds only the end;
    without, the reply holds every line.
    """
    if importlib.util.find_spec("pybullet") is None:
        raise KejiaError(NEEDS_SIM)
    say = replies(session.lang)
    if planned is None:
        planned = _from_dialogue(session, key)
        if planned is None:
            return Reply("nothing", say("no_plan_yet"))
    plan: RequestOutcome = planned.plan
    if planned.key != key:  # the KB changed since: the task planned again now
        plan = session.plan(planned.task, planned.answer)
    if not isinstance(plan, Plan):
        from kejia.workbench.dialogue.explain import outcome_said

        return Reply("nothing", say("no_plan_now", task=planned.task,
                                    reason=outcome_said(plan, session.world(), session.lang)
                                    or plan.said), outcome=plan)
    from kejia.sim_bridge.dimensions import load_dimensions
    from kejia.sim_bridge.faults import Faults
    from kejia.sim_bridge.planning import replan
    from kejia.sim_bridge.report import closing_lines, event_lines
    from kejia.sim_bridge.run import carry_out as execute

    dims = load_dimensions()
    world = session.world()
    knowledge = [k.translation for _, k in session.items()]
    observable = dims.get("observe", "observed")
    first = plan

    def replanner(observed: Sequence[str], believed: Sequence[str], learned: Sequence[str],
                  max_steps: int) -> RequestOutcome:
        bound = Limits.within(time_limit)  # each replan has a turn's time
        return session.bounded(lambda: replan(
            world, session.transformer.rules, planned.task, (), observed, believed, learned,
            observable, max_steps, bound, first, (), knowledge, planned.answer), bound)

    lines = [say("carrying_out", count=len(plan.steps), task=planned.task)]

    def told(event: Any) -> None:
        for line in event_lines(event, session.lang, world):
            lines.append(line)
            if progress is not None:
                progress(line)

    if progress is not None:
        progress(lines[0])
    done = execute(world, plan, replanner, dims, Faults(), 3, session.max_steps,
                   on_event=told, cancel=cancel)
    run = done.run
    end = closing_lines(run, [], done.timings, session.lang, world)
    if run.status == "cancelled":
        end = [say("cancelled_after", count=len(run.steps))]
    lines += end
    kind = "executed" if run.goal_met else "cancelled" if run.status == "cancelled" else \
        "not_met"
    text = "\n".join(end if progress is not None else lines)
    return Reply(kind, text, outcome=plan, execution=_json(run, done.timings))


def _from_dialogue(session: Conversation, key: tuple[int, ...]) -> Planned | None:
    """The dialogue's last task that had a plan (saved by an earlier ``kejia ask``), planned.

    Planned now, with what the KB knows now (taught since: the plan that follows from it).
    """
    last = session.state.planned
    if last is None:
        return None
    found = session.plan(last.text, last.answer)
    if not isinstance(found, Plan):
        return None
    return Planned(last.text, last.answer, found, key)


def _json(run: Any, timings: dict[str, float]) -> dict[str, Any]:
    """The run as ``kejia sim --json`` gives it (schema 1)."""
    return {"status": run.status, "reason": run.reason or None, "goal_met": run.goal_met,
            "as_planned": not run.divergences, "steps": [r.to_json() for r in run.steps],
            "divergences": [d.to_json() for d in run.divergences],
            "replans": [r.to_json() for r in run.replans], "final_state": run.final_state,
            "timings": timings}
