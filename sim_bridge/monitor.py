"""Execution monitoring (issue 11, point 4): execute, compare, stop at a divergence, replan.

After every step the observed state is compared with the plan's prediction; when they
differ (or the routine failed), execution stops there, the divergence is recorded, and
the task is planned again from the observed state (``Replanner``: planning.replan in a
bounded worker), up to `max_replans` times. A fault that changes the world between steps
(someone moving a thing) is seen before the next step is acted on. What a failed step
teaches (a door that did not open) is added to the replanning as a sentence
(rules/sim ``monitor.learned``). What the planner does not model at all (``fallen``
without the taught falling rule) is carried into the predictions after a replan as it
was observed, for the things the new plan does not act on: else a can that fell once
would be a divergence at every later step. The goal is judged on the observed final state: met when
the last plan ran to its end with its final state observed as predicted (the planner
proved the goal there), else when the planner, given that state, needs no step at all.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import clingo

from kejia.planner.outcomes import Plan, Step
from kejia.planner.substrate import default_substrate
from kejia.sim_bridge.execute import StepReport, comparable
from kejia.sim_bridge.faults import Faults
from kejia.sim_bridge.observe import observe
from kejia.sim_bridge.routines import run_action
from kejia.sim_bridge.scene import Scene
from kejia.workbench.dialogue.outcomes import RequestOutcome

# (observed atoms, believed atoms, learned sentences, max steps) → the planner's outcome
Replanner = Callable[[Sequence[str], Sequence[str], Sequence[str], int], RequestOutcome]


@dataclass(frozen=True)
class Divergence:
    """Where the observed state left the predicted one, and how."""

    step: int  # the executed step after which (or, before_step, before which) it was seen
    action: str
    before_step: bool  # seen before acting: the world changed between steps
    missing: list[str]
    unexpected: list[str]
    failed: str = ""  # the routine's own failure, if it failed
    faults: tuple[str, ...] = ()  # the injected faults met there
    requests: tuple[str, ...] = ()  # the new requests that arrived there (their tasks)
    # the displays seen showing other than predicted: (display, predicted, observed)
    displays: tuple[tuple[str, tuple[str, ...], tuple[str, ...]], ...] = ()

    def to_json(self) -> dict[str, Any]:
        """Schema-1 JSON."""
        return {"step": self.step, "action": self.action, "before_step": self.before_step,
                "predicted_not_observed": self.missing,
                "observed_not_predicted": self.unexpected, "failed": self.failed or None,
                "faults": list(self.faults), "requests": list(self.requests),
                "displays": [{"display": d, "predicted": list(p), "observed": list(o)}
                             for d, p, o in self.displays]}

    def seen(self) -> list[str]:
        """What the displays were seen showing, in words (one line each)."""
        return [f"{display} showed {_readings(observed)}, where {_readings(predicted)} was "
                "predicted" for display, predicted, observed in self.displays]


@dataclass(frozen=True)
class Replan:
    """A replan after a divergence: what was learned, and the new outcome."""

    after_step: int
    learned: tuple[str, ...]
    outcome: RequestOutcome
    wall_s: float  # in a forked worker: wall time, its CPU is not this process's
    repeats: tuple[str, ...] = ()  # the step that diverged, done again by the new plan

    def to_json(self) -> dict[str, Any]:
        """Schema-1 JSON: the new plan (or why there is none)."""
        return {"after_step": self.after_step, "learned": list(self.learned),
                "outcome": self.outcome.to_json(), "repeats": list(self.repeats),
                "wall_s": round(self.wall_s, 3)}


Event = StepReport | Divergence | Replan


@dataclass
class Monitored:
    """A monitored run: every executed step, the divergences, the replans and the end."""

    steps: list[StepReport] = field(default_factory=list)
    divergences: list[Divergence] = field(default_factory=list)
    replans: list[Replan] = field(default_factory=list)
    final_state: list[str] = field(default_factory=list)
    status: str = "executed"  # executed | infeasible | no_plan | gave_up | cancelled
    reason: str = ""
    goal_met: bool = False
    judged_s: float = 0.0  # wall time of judging the goal by planning from the final state
    events: list[Event] = field(default_factory=list)  # steps, divergences, replans, in order
    on_event: Callable[[Event], object] | None = None  # told of each event as it happens

    def add(self, event: Event) -> None:
        """Record a step, divergence or replan, and tell `on_event`."""
        self.events.append(event)
        if isinstance(event, StepReport):
            self.steps.append(event)
        elif isinstance(event, Divergence):
            self.divergences.append(event)
        else:
            self.replans.append(event)
        if self.on_event is not None:
            self.on_event(event)


def monitor(scene: Scene, plan: Plan, replanner: Replanner, faults: Faults | None = None,
            max_replans: int = 3, max_steps: int = 30,
            after_step: Callable[[int, str], object] | None = None,
            on_event: Callable[[Event], object] | None = None,
            cancel: threading.Event | None = None) -> Monitored:
    """Execute `plan` in `scene`, replanning from what is observed at each divergence.

    `after_step` is called with each executed step's number and action once it has been
    observed (a snapshot), outside the step's timing; `on_event` with each step,
    divergence and replan as it happens. A set `cancel` stops the run before the next
    step (status ``cancelled``; the goal is not judged).
    """
    faults = faults or Faults()
    faults.arm(scene)
    run = Monitored(on_event=on_event)
    learned: list[str] = []
    requests: tuple[str, ...] = ()  # the new requests that have arrived
    current: Plan | None = plan
    believed: tuple[str, ...] = plan.initial_state
    seen = observe(scene)
    carried: frozenset[str] = frozenset()  # unmodelled atoms expected as last observed
    number = 0  # executed steps, over every plan
    first = _initial(scene, plan, seen)
    if first is not None:
        run.add(first)
    divergence: Divergence | None = first
    while current is not None:
        divergence = first
        first = None
        for step in current.steps if divergence is None else ():
            if cancel is not None and cancel.is_set():
                break
            applied = faults.before_step(scene, number + 1)
            if applied:  # the world was touched between steps: look before acting
                seen = observe(scene)
                expected = comparable(scene, believed) | carried
                asked = tuple(faults.requests()[len(requests):])
                if seen != expected or asked:  # a new request: replanned with the rest
                    requests += asked
                    divergence = Divergence(number + 1, step.action, True,
                                            sorted(expected - seen), sorted(seen - expected),
                                            faults=tuple(applied), requests=asked,
                                            displays=_displays(expected, seen))
                    break
            number += 1
            carried = _untouched(carried, step.action)
            report = _execute(scene, step, number, carried)
            seen = report.observed
            run.add(report)
            if after_step is not None:
                after_step(number, step.action)
            believed = step.state
            met = faults.note(scene, number, step.action)
            if not report.ok or report.diverged:
                divergence = Divergence(number, step.action, False, report.missing,
                                        report.unexpected, "" if report.ok else report.detail,
                                        tuple(met),
                                        displays=_displays(report.predicted, report.observed))
                learned += _learned(scene, report, learned)
                break
        if cancel is not None and cancel.is_set():
            run.status, run.reason = "cancelled", f"cancelled after {number} steps"
            run.final_state = sorted(seen)
            return run
        if divergence is None:
            break
        if divergence not in run.divergences:
            run.add(divergence)
        if len(run.replans) >= max_replans:
            run.status, run.reason = "gave_up", f"still diverging after {max_replans} replans"
            if divergence.displays and not divergence.before_step:
                run.reason += f"; at the last, step {divergence.step} " \
                    f"{divergence.action}: " + "; ".join(divergence.seen())
            break
        started = time.perf_counter()
        outcome = replanner(sorted(seen), believed, learned, max_steps)
        if cancel is not None and cancel.is_set():  # the replan's worker was stopped
            run.status, run.reason = "cancelled", f"cancelled after {number} steps"
            run.final_state = sorted(seen)
            return run
        again = isinstance(outcome, Plan) and not divergence.before_step \
            and divergence.action in {s.action for s in outcome.steps}
        run.add(Replan(number, tuple(learned), outcome, time.perf_counter() - started,
                       (divergence.action,) if again else ()))
        if isinstance(outcome, Plan):
            current, believed = outcome, outcome.initial_state
            carried = _unmodelled(scene, outcome, seen)
        else:
            run.status = "infeasible" if outcome.status.value == "infeasible" else "no_plan"
            run.reason = outcome.said
            current = None
    run.final_state = sorted(seen)
    if current is not None and divergence is None:
        # The last plan ran to its end and its final state was observed as predicted: the
        # planner proved its goal holds there. (Judging again by planning from the final
        # state would read a goal's "from the desk" of time 0 as of now.)
        run.goal_met = True
        return run
    started = time.perf_counter()
    judged = replanner(run.final_state, believed, learned, 0)
    run.goal_met = isinstance(judged, Plan) and not judged.steps
    run.judged_s = time.perf_counter() - started
    return run


def _initial(scene: Scene, plan: Plan, seen: frozenset[str]) -> Divergence | None:
    """A scene that already differs from the plan's world: replan before the first step."""
    predicted = comparable(scene, plan.initial_state)
    if predicted == seen:
        return None
    return Divergence(0, "", True, sorted(predicted - seen), sorted(seen - predicted),
                      displays=_displays(predicted, seen))


def _displays(predicted: frozenset[str], observed: frozenset[str]
              ) -> tuple[tuple[str, tuple[str, ...], tuple[str, ...]], ...]:
    """The displays showing other than predicted: (display, predicted, observed readings)."""
    def shown(atoms: frozenset[str]) -> dict[str, set[str]]:
        found: dict[str, set[str]] = {}
        for atom in atoms:
            if _name(atom) == "displays":
                display, reading = (str(a) for a in clingo.parse_term(atom).arguments[0]
                                    .arguments)
                found.setdefault(display, set()).add(reading)
        return found
    said, seen = shown(predicted), shown(observed)
    return tuple((d, tuple(sorted(said.get(d, ()))), tuple(sorted(seen.get(d, ()))))
                 for d in sorted({*said, *seen}) if said.get(d) != seen.get(d))


def _readings(readings: tuple[str, ...]) -> str:
    return " and ".join(readings) if readings else "nothing"


def _execute(scene: Scene, step: Step, number: int, carried: frozenset[str]) -> StepReport:
    started, wall = time.process_time(), time.perf_counter()
    outcome = run_action(scene, step.action)
    seen = observe(scene)
    return StepReport(number, step.action, outcome.ok, outcome.detail,
                      comparable(scene, step.state) | carried, seen,
                      time.process_time() - started, time.perf_counter() - wall)


def _unmodelled(scene: Scene, plan: Plan, seen: frozenset[str]) -> frozenset[str]:
    """The observed atoms of fluents neither the substrate nor `plan` predicts."""
    modelled = {f.name for f in default_substrate().fluents}
    for state in (plan.initial_state, *(s.state for s in plan.steps)):
        modelled |= {_name(a) for a in comparable(scene, state)}
    return frozenset(a for a in seen if _name(a) not in modelled)


def _untouched(carried: frozenset[str], action: str) -> frozenset[str]:
    """`carried` without the atoms of the things `action` acts on."""
    acted = {str(a) for a in clingo.parse_term(action).arguments}
    return frozenset(a for a in carried if not acted & {
        str(x) for x in clingo.parse_term(a).arguments[0].arguments[:1]})


def _name(atom: str) -> str:
    """``holds(fallen(red_can))`` → ``fallen``."""
    return atom[len("holds("):].split("(", 1)[0].rstrip(")")


def _learned(scene: Scene, report: StepReport, known: list[str]) -> list[str]:
    """The sentence a failed step teaches (rules/sim monitor.learned), if any and new."""
    if report.ok:
        return []
    term = clingo.parse_term(report.action)
    template = scene.dims.get("monitor", "learned").get(term.name)
    if template is None or not term.arguments:
        return []
    sentence = str(template).format(*(str(a).replace("_", " ") for a in term.arguments))
    return [] if sentence in known else [sentence]
