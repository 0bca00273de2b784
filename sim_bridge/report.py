"""A monitored run in words: each step, divergence and replan as a few lines, and the end.

``kejia sim`` prints a run's events in order after it; the session (``Do it.``) shows
each as it happens. Both say it with these lines, from the templates of
``rules/replies/sim.LANG.yaml`` in the language of the task (English by default): things
by their words (zh_words.yaml), actions and atoms as the plan's terms.
"""

from __future__ import annotations

from collections.abc import Callable

from kejia.kb.world import World
from kejia.planner.outcomes import Plan
from kejia.sim_bridge.execute import StepReport
from kejia.sim_bridge.monitor import Divergence, Event, Monitored, Replan
from kejia.workbench.dialogue.templates import SimTemplates, replies, sim_replies, word


def event_lines(event: Event, lang: str = "en", world: World | None = None) -> list[str]:
    """The lines of one step, divergence or replan (`world` names things in words)."""
    say, named = sim_replies(lang), namer(lang, world)
    if isinstance(event, StepReport):
        return [say("step", t=f"{event.t:>2}", action=event.action,
                    mark=say("ok" if event.ok else "failed"),
                    detail=say.detail(event.detail, named))]
    if isinstance(event, Divergence):
        return _divergence_lines(event, say, named)
    return _replan_lines(event, say)


def namer(lang: str, world: World | None) -> Callable[[str], str]:
    """A thing's id in `lang`'s words (English: the id itself, as the routines say it)."""
    if lang == "en":
        return str
    say = replies(lang)
    if world is None:
        return lambda thing: word(say, thing)
    from kejia.workbench.dialogue.verbalise import noun

    return lambda thing: noun(world, say, thing)


def _divergence_lines(divergence: Divergence, say: SimTemplates,
                      named: Callable[[str], str]) -> list[str]:
    where = say("at_start") if divergence.step == 0 else \
        say("before_step", step=divergence.step) if divergence.before_step else \
        say("at_step", step=divergence.step)
    lines = [say("new_request", where=where, task=task) for task in divergence.requests]
    if divergence.missing or divergence.unexpected or not divergence.requests:
        faults = [f for f in divergence.faults if not f.startswith("request:")]
        said = say("faults", faults=", ".join(faults)) if faults else ""
        lines.append(say("divergence", where=where, faults=said))
    if divergence.missing:
        lines.append(say("missing", atoms=" ".join(divergence.missing)))
    if divergence.unexpected:
        lines.append(say("unexpected", atoms=" ".join(divergence.unexpected)))
    lines += [say("seen", what=seen) for seen in _seen(divergence, say, named)]
    return lines


def _seen(divergence: Divergence, say: SimTemplates, named: Callable[[str], str]
          ) -> list[str]:
    """What the displays were seen showing (monitor.Divergence.seen, in `say`'s words)."""
    return [say("display_seen", display=named(display), observed=_readings(observed, say),
                predicted=_readings(predicted, say))
            for display, predicted, observed in divergence.displays]


def _readings(readings: tuple[str, ...], say: SimTemplates) -> str:
    """What a display shows: "heating", "nothing" (monitor.Divergence.seen in English)."""
    if not readings:
        return say("nothing")
    words = replies(say.lang)
    return say("readings_and").join(word(words, r) if say.lang != "en" else r
                                    for r in readings)


def _replan_lines(replanned: Replan, say: SimTemplates) -> list[str]:
    lines = [say("learned", sentence=sentence) for sentence in replanned.learned]
    new = replanned.outcome
    if isinstance(new, Plan):
        actions = " ".join(s.action for s in new.steps) or say("nothing_left")
        lines.append(say("replanned", actions=actions))
    else:
        lines.append(say("replanned_none", status=say(f"status_{new.status.value}")))
    for action in replanned.repeats:
        lines.append(say("repeated_press" if action.startswith("push(") else "repeated",
                         action=action))
    return lines


def closing_lines(run: Monitored, pending: list[str], timings: dict[str, float],
                  lang: str = "en", world: World | None = None) -> list[str]:
    """The faults that never came, why the run stopped, and the goal as observed."""
    say = sim_replies(lang)
    lines = [say("never_happened", fault=fault) for fault in pending]
    if run.status in ("infeasible", "no_plan", "gave_up", "cancelled"):
        lines.append(say("stopped", status=say(f"status_{run.status}"),
                         reason=_why_stopped(run, say, world)))
    if run.status == "cancelled":
        return lines
    asked = sum(len(d.requests) for d in run.divergences)
    goal = say("goal") if not asked else say("goals_both") if asked == 1 else \
        say("goals_all", count=asked + 1)
    course = say("as_planned") if not run.divergences else \
        say("not_as_planned", divergences=say("divergences", count=len(run.divergences)),
            replans=say("replans", count=len(run.replans)))
    lines.append(say("met" if run.goal_met else "not_met", goal=goal, course=course,
                     build=f"{timings['build_cpu_s'] * 1000:.0f}",
                     execute=f"{timings['execute_cpu_s'] * 1000:.0f}"))
    return lines



def _why_stopped(run: Monitored, say: SimTemplates, world: World | None) -> str:
    """Why the run stopped, in `say`'s language when its data gives back the English.

    Given up: the replans and what the last divergence saw; no plan: the last replan's
    outcome as the dialogue says it (explain.outcome_said). Else the reason as it is.
    """
    if say.lang == "en":
        return run.reason
    if run.status == "gave_up":
        english = sim_replies("en")
        last = run.divergences[-1] if run.divergences else None

        def said(words: SimTemplates, named: Callable[[str], str]) -> str:
            text = words("gave_up", count=len(run.replans))
            if last is not None and last.displays and not last.before_step:
                text += words("gave_up_seen", step=last.step, action=last.action,
                              seen=words("seen_separator").join(_seen(last, words, named)))
            return text

        if said(english, str) == run.reason:
            return said(say, namer(say.lang, world))
    elif run.replans and world is not None and run.status in ("infeasible", "no_plan"):
        from kejia.workbench.dialogue.explain import outcome_said

        outcome = run.replans[-1].outcome
        if outcome.said == run.reason:
            return outcome_said(outcome, world, say.lang) or run.reason
    return run.reason
