"""A monitored run in words: each step, divergence and replan as a few lines, and the end.

``kejia sim`` prints a run's events in order after it; the session (``Do it.``) shows
each as it happens. Both say it with these lines.
"""

from __future__ import annotations

from kejia.planner.outcomes import Plan
from kejia.sim_bridge.execute import StepReport
from kejia.sim_bridge.monitor import Divergence, Event, Monitored, Replan


def event_lines(event: Event) -> list[str]:
    """The lines of one step, divergence or replan."""
    if isinstance(event, StepReport):
        mark = "ok" if event.ok else "FAILED"
        return [f"  {event.t:>2}. {event.action}: {mark} ({event.detail})"]
    if isinstance(event, Divergence):
        return _divergence_lines(event)
    return _replan_lines(event)


def _divergence_lines(divergence: Divergence) -> list[str]:
    where = "at the start" if divergence.step == 0 else \
        f"before step {divergence.step}" if divergence.before_step else \
        f"at step {divergence.step}"
    lines = [f"      new request {where}: {task}" for task in divergence.requests]
    if divergence.missing or divergence.unexpected or not divergence.requests:
        faults = [f for f in divergence.faults if not f.startswith("request:")]
        said = f" (fault {', '.join(faults)})" if faults else ""
        lines.append(f"      divergence {where}{said}:")
    if divergence.missing:
        lines.append("      predicted, not observed: " + " ".join(divergence.missing))
    if divergence.unexpected:
        lines.append("      observed, not predicted: " + " ".join(divergence.unexpected))
    lines += [f"      seen: {seen}" for seen in divergence.seen()]
    return lines


def _replan_lines(replanned: Replan) -> list[str]:
    lines = [f"      learned: {sentence}" for sentence in replanned.learned]
    new = replanned.outcome
    if isinstance(new, Plan):
        actions = " ".join(s.action for s in new.steps) or "(nothing left to do)"
        lines.append(f"      replanned from the observed state: {actions}")
    else:
        lines.append("      replanned from the observed state: "
                     f"{new.status.value.replace('unknown', 'no plan')} (below)")
    for action in replanned.repeats:
        why = "the press did not take" if action.startswith("push(") else \
            "it did not turn out as predicted"
        lines.append(f"      repeated: {action} ({why})")
    return lines


def closing_lines(run: Monitored, pending: list[str], timings: dict[str, float]) -> list[str]:
    """The faults that never came, why the run stopped, and the goal as observed."""
    lines = [f"  fault {fault} never happened" for fault in pending]
    if run.status in ("infeasible", "no_plan", "gave_up", "cancelled"):
        lines.append(f"{run.status.replace('_', ' ')}: {run.reason}")
    if run.status == "cancelled":
        return lines
    asked = sum(len(d.requests) for d in run.divergences)
    goal = "goal" if not asked else "goals of both tasks" if asked == 1 else \
        f"goals of all {asked + 1} tasks"
    verdict = f"{goal} met in the observed state" if run.goal_met else \
        f"{goal} NOT met in the observed state"
    course = "as planned" if not run.divergences else \
        f"not as planned: {count(len(run.divergences), 'divergence')}, " \
        f"{count(len(run.replans), 'replan')}"
    lines.append(f"{verdict}, {course}; scene "
                 f"built in {timings['build_cpu_s'] * 1000:.0f} ms, steps executed in "
                 f"{timings['execute_cpu_s'] * 1000:.0f} ms of CPU")
    return lines


def count(number: int, noun: str) -> str:
    """``1 step``, ``2 steps``."""
    return f"{number} {noun}" + ("" if number == 1 else "s")
