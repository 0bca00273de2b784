"""Saying what happened and why: plans, refusals, questions back, impossible tasks.

"Why?" re-derives the last result, then finds the taught sentences it depends on: the
sentences without which the result would change are the reasons, and the result
without each of them is shown beside it. For a plan, one program with every sentence
under a guard decides most of them (why_task.py); for a question, one program and one
search decide them (why_question.py). All of it runs in one worker within the turn's
time limit; at the deadline the answer says how many sentences it could check.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any, assert_never

from kejia.grammar.drs import DRS
from kejia.grammar.errors import KejiaError
from kejia.kb.store import Entry
from kejia.kb.world import World
from kejia.planner.outcomes import Culprit, Infeasible, NoPlanWithin, Plan, Step
from kejia.planner.solving import Limits
from kejia.transform.engine import Translation
from kejia.workbench.dialogue import answers, why_question, why_task
from kejia.workbench.dialogue.answers import place_said
from kejia.workbench.dialogue.conversation import Conversation
from kejia.workbench.dialogue.outcomes import (
    Clarification,
    RequestError,
    RequestOutcome,
    UnknownReferent,
    said_json,
)
from kejia.workbench.dialogue.referents import candidates
from kejia.workbench.dialogue.reply import Reply
from kejia.workbench.dialogue.request import (
    Understood,
    WhichOne,
    said_named,
    understand,
    unknown_said,
    where_said,
)
from kejia.workbench.dialogue.snapshot import Contradiction
from kejia.workbench.dialogue.state import LastTurn, TurnKind
from kejia.workbench.dialogue.templates import Templates, read_back, reason_said, replies, word
from kejia.workbench.dialogue.verbalise import noun, plan_words, which_question


def outcome_reply(session: Conversation, outcome: RequestOutcome) -> Reply:
    """A task's outcome as a turn of the dialogue, in the session's language.

    A plan is said in words too (``Reply.words``: verbalise.py); the JSON has the
    question back or the reason as said (``Reply.outcome_said``).
    """
    reply = _outcome_reply(session, outcome)
    reply.lang = session.lang
    reply.outcome_said = outcome_said(outcome, session.world(), session.lang)
    return reply


def _outcome_reply(session: Conversation, outcome: RequestOutcome) -> Reply:
    say = replies(session.lang)
    match outcome:
        case Plan(steps=steps, assumed=assumed):
            lines = [say("assumed", assumption=_capital(assumption_said(say, a)))
                     for a in assumed]
            lines.append(say("plan_heading", count=len(steps)) if steps else
                         say("plan_nothing"))
            lines += [say("plan_step", t=s.t, action=s.action) for s in steps]
            lines += why_task.through(session.kb.active, outcome, session.world(), say)
            return Reply("plan", "\n".join(lines), outcome=outcome,
                         words=plan_words(outcome, session.world(), session.lang,
                                          session.substrate))
        case Clarification(question=question, candidates=candidates):
            text = which_one(say, outcome, session.world()) or where_said(say, outcome) \
                or question or say("clarify_default")  # as outcome_said, with its default
            if candidates:
                text += say("clarify_candidates",
                            candidates=say("list_separator").join(candidates))
            return Reply("clarify", text, outcome=outcome)
        case Infeasible(culprits=culprits):
            named = tuple(_culprit(session, c) for c in culprits)
            text = reason_said(say, outcome) + "".join(say("because_of", what=c.sentence or c.fact,
                                        source=c.source) for c in named)
            return Reply("infeasible", text, outcome=replace(outcome, culprits=named),
                         conflicts=[c.to_json() for c in named])
        case UnknownReferent(reason=reason) | NoPlanWithin(reason=reason) \
                | RequestError(reason=reason):
            if isinstance(outcome, NoPlanWithin):
                reason = reason_said(say, outcome)
            elif isinstance(outcome, UnknownReferent):
                reason = unknown_said(say, outcome, session.world())
            text = reason[:1].upper() + reason[1:]
            ended = text.endswith((".", "?", say("full_stop")))
            return Reply(outcome.status.value, text + ("" if ended else say("full_stop")),
                         outcome=outcome)
    assert_never(outcome)


def outcome_said(outcome: RequestOutcome, world: World, lang: str) -> str:
    """What the robot says instead of a plan, in `lang`: the question back, or why not.

    As the reply says it, without the culprits and the candidates' line; "" for a plan
    (its words are verbalise.plan_words').
    """
    say = replies(lang)
    match outcome:
        case Plan():
            return ""
        case Clarification():
            return which_one(say, outcome, world) or where_said(say, outcome) \
                or outcome.question or outcome.reason
        case Infeasible() | NoPlanWithin():
            return reason_said(say, outcome)
        case UnknownReferent():
            return unknown_said(say, outcome, world)
        case RequestError():
            return outcome.reason
    assert_never(outcome)


def outcome_json(outcome: RequestOutcome, world: World, lang: str) -> dict[str, Any]:
    """The outcome's schema-1 JSON with what the reply says in `lang` (outcomes.said_json)."""
    return said_json(outcome, lang, outcome_said(outcome, world, lang))


_ASSUMED = ("assumed_someone_said", "assumed_someone_sent", "assumed_said", "assumed_sent",
            "assumed_found", "assumed_unknown")  # in the order their English is read back


def assumption_said(say: Templates, english: str) -> str:
    """What a task was taken to say, in `say`'s language (its English read back).

    The English is built from the ``assumed_*`` templates (request.py, categories.py);
    one that none of them gives back is kept as it is.
    """
    if say.lang == "en":
        return english
    source = replies("en")
    for key in _ASSUMED:
        found = read_back(source.replies[key].text(None), english)
        if found is None:
            continue
        values: dict[str, Any] = {k: said_named(say, v) if k in ("thing", "place") else v
                                  for k, v in found.items()}
        if "category" in values:
            values["category"] = word(say, values["category"])
        if "relation" in values:
            values["where"] = place_said(say, values["relation"], values["place"])
        return say(key, **values)
    return english


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]


def which_one(say: Templates, outcome: Clarification, world: World) -> str:
    """"Which one do you mean by …?" in `say`'s language; "" for another question back.

    Said from the question's data only when the English templates give back its English
    exactly (a question worded elsewhere is kept as it is).
    """
    if not isinstance(outcome, WhichOne) or outcome.asked is None:
        return ""
    asked = outcome.asked
    said = [which_question(s, world, asked.phrase, asked.options, outcome.answer,
                           outcome.chosen) for s in (replies("en"), say)]
    return outcome.question if said[0] != outcome.question else said[1]


def _culprit(session: Conversation, culprit: Culprit) -> Culprit:
    """A taught culprit named by its KB entry instead of "--teach"."""
    if culprit.sentence:
        for entry in session.kb.active:
            if entry.text == culprit.sentence:
                return replace(culprit, entry=entry.id,
                               source=f"{shown(session.kb.folder / 'knowledge.yaml')} "
                                      f"[{entry.id}]")
    return replace(culprit, source=shown(culprit.source)) if culprit.source else culprit


def shown(path: object) -> str:
    """A path as an explanation shows it: relative to the current folder when inside it.

    "kb/knowledge.yaml" or "world.yaml:12" reads better than the absolute path; a path
    elsewhere is kept whole (with its ":line", if any).
    """
    text = str(path)
    where, colon, line = text.rpartition(":")
    if not (colon and line.isdigit()):
        where, colon, line = text, "", ""
    try:
        inside = Path(where).resolve().relative_to(Path.cwd().resolve())
    except (ValueError, OSError):
        return text
    return f"{inside}{colon}{line}"


def refusal(session: Conversation, new: list[Translation], conflict: Contradiction) -> Reply:
    """Knowledge refused because it contradicts the KB or the world."""
    entries = {id(k): e for e, k in session.items()}
    conflicts: list[dict[str, Any]] = []
    for item in conflict.sentences:
        entry = entries.get(id(item))
        conflicts.append({"id": entry.id if entry else None,
                          "sentence": item.translation.drs.text,
                          "source": shown(session.kb.folder / "knowledge.yaml"), "fact": None})
    conflicts += [{"id": None, "sentence": None, "source": shown(source), "fact": fact}
                  for fact, source in conflict.facts]
    said = " ".join(t.drs.text for t in new)
    say = replies(session.lang)
    lines = [say("refused")]
    lines += [say("refused_sentence", id=c["id"], sentence=c["sentence"]) for c in conflicts
              if c["sentence"]]
    lines += [say("refused_fact", fact=c["fact"], source=c["source"]) for c in conflicts
              if c["fact"]]
    if not conflicts:
        lines.append(say("refused_itself"))
    session.remember(LastTurn(TurnKind.REFUSED, said or "that", because="\n".join(lines[1:])))
    return Reply("refused", "\n".join(lines), translations=new, conflicts=conflicts)


def why(session: Conversation) -> Reply:
    """Explain the last result of the dialogue."""
    last = session.state.last
    say = replies(session.lang)
    if last is None:
        return Reply("nothing", say("nothing_to_explain"))
    match last.kind:
        case TurnKind.TASK:
            return _bounded(session, _why_task, last.text, last.answer)
        case TurnKind.QUESTION:
            return _bounded(session, _why_question, last.text)
        case TurnKind.REFUSED:
            return Reply("explanation", say("why_refused", text=last.text, because=last.because))
        case TurnKind.LEARNED:
            return Reply("explanation", say("why_learned", text=last.text))
        case TurnKind.UNKNOWN:
            return Reply("explanation", say("why_unknown", text=last.text, because=last.because))
        case TurnKind.CANCELLED:
            return Reply("explanation", say("why_cancelled", text=last.text))
        case TurnKind.CHANGED:
            return Reply("explanation", say("why_changed", text=last.text))
    assert_never(last.kind)


def _bounded(session: Conversation, explained: Callable[..., Reply], *arguments: Any
             ) -> Reply:
    """``explained(session, *arguments)``, or why there is none within the turn's limits."""
    reply = session.request(explained, *arguments)
    if isinstance(reply, Reply):
        return reply
    stopped = outcome_reply(session, reply)
    stopped.text = replies(session.lang)("why_stopped",
                                         text=stopped.text[:1].lower() + stopped.text[1:])
    return stopped


def _until_deadline(limits: Limits, taught: Sequence[tuple[Entry, Translation]]
                    ) -> Iterator[Entry]:
    """The taught sentences one by one, while the turn's deadline has not passed."""
    for entry, _ in taught:
        if limits.expired():
            return
        yield entry


def _checked(session: Conversation, done: int, total: int) -> str:
    """What a "Why?" stopped at the deadline could check (empty when it checked all)."""
    if done == total:
        return ""
    return replies(session.lang)("why_checked", done=done, total=total,
                                 seconds=f"{session.limits.seconds:g}")


def _why_task(session: Conversation, task: str, answer: str | None) -> Reply:
    outcome = session.plan(task, answer)
    say = replies(session.lang)
    if not isinstance(outcome, Plan):
        reply = outcome_reply(session, outcome)
        if isinstance(outcome, Clarification):
            reply.text = say("why_asked", text=reply.text)
        reply.kind = "explanation"
        return reply
    actions = [s.action for s in outcome.steps]
    reasons, done, total = _task_reasons(session, task, answer, outcome)
    world = session.world()
    mentioned = sorted({t for a in actions for t in _arguments(a) if t in world.things})
    moved = {p.thing: e for e in session.kb.active for p in e.placements}
    facts = [f"  {line}" for line in _placements(session, world, mentioned, moved)]
    text = say("why_plan", task=task,
               actions=", ".join(actions) or say("why_plan_empty"))
    if reasons:
        text += say("why_plan_taught", reasons="\n".join(reasons))
    else:
        text += say("why_plan_untaught")
    if facts:
        text += say("why_plan_world", facts="\n".join(facts))
    return Reply("explanation", text + _checked(session, done, total), outcome=outcome)


def _task_reasons(session: Conversation, task: str, answer: str | None, plan: Plan
                  ) -> tuple[list[str], int, int]:
    """The taught sentences the plan depends on, in words; how many were checked, of how many.

    One guarded program decides most of them (why_task.py); the few it cannot (a sentence
    that moved a thing, or made one the task names, or one the plan relied on) are
    planned again without the sentence, within the turn's deadline. A plan that need not
    be shortest (the macro level's) is planned again without each sentence, as before.
    """
    limits = session.limits
    items = session.items()
    if not why_task.shortest(plan):  # the macro level's, not shortest: plan again, each
        return _replanned(session, task, answer, plan, [e.id for e, _ in items], 0)
    understood = understand(session.transformer, session.world(), task, answer=answer,
                            knowledge=[k.translation for _, k in items],
                            substrate=session.substrate)
    if not isinstance(understood, Understood):  # the task was planned: it is understood
        raise KejiaError(f"{task!r} was planned, but not understood again")
    found = why_task.dependence(items, session.kb.base_world, session.world(), understood,
                                session.transformer.drs(task), plan, session.transformer.rules,
                                session.substrate, session.max_steps, limits)
    say = replies(session.lang)
    instead: dict[int, str] = {i: ", ".join(a) for i, a in found.shorter.items()}
    # what the task comes to without a sentence relied on
    instead.update({i: o if isinstance(o, str) else reason_said(say, o)
                    for i, o in found.instead.items()})
    impossible = {i for i, o in found.instead.items() if isinstance(o, Infeasible)}
    done = len(items) - len(found.again) if found.complete else 0
    return _replanned(session, task, answer, plan, found.again, done, instead, impossible)


def _other_plan(session: Conversation, say: Templates, ident: int, sentence: str,
                actions: str) -> str:
    """A sentence without which the plan is another one: its actions, and them in words."""
    steps = tuple(Step(t, a, ()) for t, a in enumerate(actions.split(", "), 1))
    words = plan_words(Plan(steps, (), 0.0), session.world(), session.lang, session.substrate)
    return say("why_plan_other", id=ident, sentence=sentence, actions=actions, words=words)


def _replanned(session: Conversation, task: str, answer: str | None, plan: Plan,
               again: list[int], done: int, instead: dict[int, str] | None = None,
               impossible: set[int] | None = None) -> tuple[list[str], int, int]:
    """The reasons, with the sentences `again` each left out and the task planned again.

    `impossible`: the ids without which the task is impossible; their reason is said
    after "without it," (``why_plan_impossible``), its own colon the only one.
    """
    limits = session.limits
    items = session.items()
    instead = dict(instead or {})
    impossible = set(impossible or ())
    said = set(impossible)  # without these, no plan: `instead` says why, not a plan
    said |= {i for i, text in instead.items() if not _is_plan(text)}
    actions = [s.action for s in plan.steps]
    say = replies(session.lang)
    followed = why_task.followed(items, plan, session.world(), say)  # cited so
    for entry in _until_deadline(limits, [(e, k.translation) for e, k in items
                                          if e.id in again and e.id not in followed]):
        other = session.plan(task, answer, without=entry.id)
        if isinstance(other, NoPlanWithin) and limits.expired():
            break  # stopped by the deadline: not a changed result
        done += 1
        others = [s.action for s in other.steps] if isinstance(other, Plan) else []
        if not isinstance(other, Plan) or others != actions:
            instead[entry.id] = ", ".join(others) if isinstance(other, Plan) else \
                _said(other, session.lang)
            if isinstance(other, Infeasible):
                impossible.add(entry.id)
            if not isinstance(other, Plan):
                said.add(entry.id)
    reasons = [say("why_plan_followed", id=e.id, sentence=e.cited, how=followed[e.id])
               if e.id in followed else
               say("why_plan_impossible", id=e.id, sentence=e.cited, reason=instead[e.id])
               if e.id in impossible else
               _other_plan(session, say, e.id, e.cited, instead[e.id])
               if instead[e.id] and e.id not in said else
               say("why_plan_reason", id=e.id, sentence=e.cited,
                   instead=instead[e.id] or say("why_nothing"))
               for e, _ in items if e.id in instead or e.id in followed]
    return reasons, done + len(set(followed) & set(again)), len(items)


def _is_plan(text: str) -> bool:
    """Whether what the task comes to without a sentence is a plan: its actions' terms."""
    return bool(text) and all(_ACTION.fullmatch(a) for a in text.split(", "))


_ACTION = re.compile(r"[a-z_][A-Za-z0-9_]*(\([^()]*\))?")


def _why_question(session: Conversation, question: str) -> Reply:
    drs = session.transformer.drs(question)[0]
    first = session.ask(drs)
    limits = session.limits
    taught = session.knowledge()
    answered = _answered_without(session, drs, first.text)
    if answered is None:  # the program did not answer as the question did: ask each again
        again, done = [e.id for e, _ in taught], 0
        instead: dict[int, str] = {}
    else:
        instead, again, done = answered
    for entry in _until_deadline(limits, [(e, t) for e, t in taught if e.id in again]):
        session.hidden = entry.id
        try:
            other = session.ask(drs)
        finally:
            session.hidden = None
        done += 1
        if other.text != first.text:
            instead[entry.id] = other.text
    say = replies(session.lang)
    reasons = [say("why_answer_reason", id=e.id, sentence=e.cited, instead=instead[e.id])
               for e, _ in taught if e.id in instead]
    text = (say("why_answer_taught", answer=first.text, reasons="\n".join(reasons))
            if reasons else
            say("why_answer_world", answer=first.text,
                source=shown(session.kb.base_world.source)))
    return Reply("explanation", text + _checked(session, done, len(taught)),
                 answers=first.answers)


def _answered_without(session: Conversation, drs: DRS, first: str
                      ) -> tuple[dict[int, str], list[int], int] | None:
    """The answers without each taught sentence that changes it, from one program.

    With the sentences to ask again without (why_question.py) and how many were decided;
    None when the program's answer with every sentence is not the question's own.
    """
    world, items = session.world(), session.items()
    described = candidates(session.transformer.rules, drs, world, list(drs.referents), False,
                           session.substrate)
    named = {thing for things in described.values() for thing in things}
    found = why_question.dependence(items, session.kb.base_world, world,
                                    session.transformer.compile(drs), named, session.substrate,
                                    session.limits)
    read = why_question.Read.of(found.first or ())
    if _in_words(drs, read, world, described, session.lang) != first:
        return None
    instead: dict[int, str] = {}
    for ident, change in found.without.items():
        without = world.without_things(found.introduced[ident])  # as if never said
        said = _in_words(drs, read.changed(change) if change else None, without, described,
                         session.lang)
        if said != first:
            instead[ident] = said
    return instead, found.again, found.checked


def _in_words(drs: DRS, read: why_question.Read | None, world: World,
              described: dict[str, set[str]], lang: str) -> str:
    """The answer's text, from what it reads of time 0 (as Session.ask says it).

    None: the knowledge has no answer set (asked, it answers from no atoms).
    """
    read = read or why_question.Read()
    return answers.answer_of(drs, sorted(read.answers), set(read.placed), set(read.parts),
                             world, described, lang).text


def _arguments(action: str) -> list[str]:
    inside = action.partition("(")[2].rstrip(")")
    return [a.strip() for a in inside.split(",") if a.strip()]


def _said(outcome: RequestOutcome, lang: str = "en") -> str:
    """What an outcome other than a plan says: its question back, or why there is none."""
    if isinstance(outcome, Infeasible | NoPlanWithin):
        return reason_said(replies(lang), outcome) or outcome.status.value
    if isinstance(outcome, Clarification):
        return outcome.reason or outcome.question or outcome.status.value
    if isinstance(outcome, Plan):
        return ""
    return outcome.reason or outcome.status.value


def _placements(session: Conversation, world: World, things: list[str],
                moved: dict[str, Entry]) -> list[str]:
    """Where the things a plan handles are: by the world file (file:line) or a sentence."""
    say = replies(session.lang)
    lines = []
    for fact in world.facts:
        fluent = getattr(fact, "fluent", None)
        if fluent is not None and getattr(fact, "time", None) == 0 \
                and fluent.name in ("on", "in") and str(fluent.arguments[0]) in things:
            thing = str(fluent.arguments[0])
            entry = moved.get(thing)
            source = (say("why_told", id=entry.id, text=entry.text) if entry is not None else
                      shown(f"{world.source}:{world.lines.get(thing, 1)}"))
            place = str(fluent.arguments[1])
            lines.append(say(f"why_placed_{fluent.name}", thing=thing, place=place,
                             named=noun(world, say, thing),
                             spot=answers.spot_words(world, place, say),
                             source=source))
    return sorted(lines)
