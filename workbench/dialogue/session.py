"""The dialogue manager: one `say(text)` for the CLI and the TUI alike.

Each turn is one of the paper's dialogue results. Knowledge (information, causal rules,
norms) is checked against the KB and taught, or refused with the sentences it
contradicts; a question is answered from the KB; a command is planned, asked back about,
or explained as impossible; "Why?" explains the last result; "Forget …" and undo take
knowledge back. A question back waits in the KB folder, so the next turn (in this
process or the next ``kejia ask``) can answer it.
"""

from __future__ import annotations

import operator
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from kejia.grammar.drs import DRS
from kejia.grammar.errors import KejiaError
from kejia.grammar.language import LANGUAGES, language_of
from kejia.kb import taught as kb_taught
from kejia.kb.folder import KNOWLEDGE
from kejia.kb.predicates import Answer, instances
from kejia.kb.store import Entry, KnowledgeBase, default_folder, open_kb
from kejia.kb.world import WORLDS, World
from kejia.planner.compose import compose
from kejia.planner.outcomes import NoPlanWithin, Plan
from kejia.planner.solving import Limits
from kejia.planner.substrate import Substrate, load_substrate
from kejia.planner.worker import Spare, default_memory_limit, in_worker
from kejia.transform.engine import Transformer, Translation
from kejia.transform.ruleset import load_rules
from kejia.workbench.dialogue import anaphora, answers, do_it, explain, snapshot, teaching
from kejia.workbench.dialogue.bounded import within, within_spare
from kejia.workbench.dialogue.dialogue_acts import is_knowledge, read_act
from kejia.workbench.dialogue.outcomes import Clarification, RequestOutcome
from kejia.workbench.dialogue.referents import candidates
from kejia.workbench.dialogue.reply import Reply, error_reply
from kejia.workbench.dialogue.request import plan_request
from kejia.workbench.dialogue.state import DialogueState, LastTurn, Pending, TurnKind
from kejia.workbench.dialogue.templates import check_all, reason_said, replies
from kejia.workbench.world_words import rules_for

MAX_TEXT = 4000  # characters in one turn; the LSNL's sentences are short
ANSWER_WORDS = 6  # a text this short that is no sentence may answer a question back
KNOWLEDGE_ONLY = ("teach takes knowledge: information, causal rules, norms (and \"Forget "
                  "that …\", \"Undo.\"); for questions and tasks use kejia ask")
WORLDS_KEPT = 4  # worlds kept by the sentences in force (undo goes back to one)
SAID_KEPT = 100  # turns kept for the input history of the next session
T = TypeVar("T")


class Session:
    """A dialogue over one knowledge base."""

    def __init__(self, kb: KnowledgeBase, transformer: Transformer, max_steps: int = 30,
                 time_limit: float = 10.0, memory_limit: int | None = None,
                 substrate: Substrate | None = None, lang: str | None = None) -> None:
        if lang is not None and lang not in LANGUAGES:
            raise KejiaError(f"no language {lang!r}; the languages are: {', '.join(LANGUAGES)}")
        check_all()  # a damaged reply template is reported now (file:line), not mid-dialogue
        self.forced_lang = lang  # --lang: replies in it, whatever the user's sentences are in
        self.lang = lang or "en"  # replies follow the language of the last sentence said
        self.kb = kb
        self.transformer = transformer
        self.substrate = substrate  # the KB's --substrate; None: the household one
        self.max_steps = max_steps
        self.time_limit = time_limit  # seconds from a turn to its answer
        self.memory_limit = memory_limit or default_memory_limit()  # MB of a request's worker
        self.state = DialogueState.load(kb.read_dialogue())
        self.busy = threading.Event()  # set while a request runs in its worker
        self._cancelled = threading.Event()
        self._limits: Limits | None = None  # the running turn's, made when it arrived
        self._knowledge: list[tuple[Entry, snapshot.Knowledge]] | None = None
        # the last list made (kept past a change: the next one reuses what it shares), with
        # its translations, ids and whether any of its rules computes a term
        self._made = _InForce([], [], (), (), frozenset(), False)
        self._parsed: dict[int, tuple[Entry, snapshot.Knowledge]] = {}
        self._composed: set[int] = set()  # entries whose rules were composed
        self._world: World | None = None  # the world now, until a change
        self._worlds: dict[tuple[int, ...], World] = {}  # by the sentences in force
        self.hidden: int | None = None  # a sentence left out, to see what it changes
        # the sets of sentences in force checked consistent in this process (by id): a
        # change of one is checked by what it reaches (reach.py), not by grounding it all
        self.verified: set[frozenset[int]] = set()
        self._knowledge_only = False
        self._unsaved = False  # the dialogue's state changed since it was saved
        self._generation = 0  # counts `changed` (with the KB's revision: a spare's key)
        self._spare: Spare | None = None  # a worker forked ahead of time (`prepare`)
        self._turn = threading.RLock()  # a turn and `prepare` never run at once
        self._closed = False
        self.progress: Callable[[str], object] | None = None  # told "Do it."'s lines live
        self._planned: do_it.Planned | None = None  # the last plan made, for "Do it."
        self.items()  # a damaged knowledge.yaml is reported now, not mid-dialogue

    # --- what the KB knows -------------------------------------------------------------
    def items(self) -> list[tuple[Entry, snapshot.Knowledge]]:
        """The sentences in force, each with its rules and moves (cached until a change)."""
        if self._knowledge is None:
            self._made = self._remade(self.kb.active)
            self._knowledge = self._made.items
        if self.hidden is None:  # the same list until a change (callers never change it): a
            return self._knowledge  # copy would touch, in a forked worker copy, every entry
        return [(e, k) for e, k in self._knowledge if e.id != self.hidden]

    def in_force(self) -> tuple[tuple[Translation, ...], frozenset[int]]:
        """The translations and the ids of `items`, kept with the list (made once each)."""
        items = self.items()
        if self.hidden is None:
            return self._made.translations, self._made.ids
        return tuple(k.translation for _, k in items), frozenset(e.id for e, _ in items)

    def _remade(self, active: list[Entry]) -> _InForce:
        """The sentences in force, from the last list made: what the two share is kept.

        Teaching appends and undo takes the last one back, so a change costs its own
        sentences, not the KB's (the shared start is found by identity, in C for the
        usual case). Nothing is kept until the whole list has passed the checks.
        """
        made = self._made
        old = made.entries
        common = min(len(old), len(active))
        if not all(map(operator.is_, old, active)):
            common = next(i for i, (a, b) in enumerate(zip(old, active, strict=False))
                          if a is not b)
        new = [(e, self._read(e)) for e in active[common:]]
        items = made.items[:common] + new
        added = [k.translation for _, k in new]
        computes = made.computes or kb_taught.computes(added)
        if computes:  # the whole program is walked for a cycle through arithmetic
            kb_taught.check_finite([(e, k.translation) for e, k in items], self.kb)
            computes = kb_taught.computes([k.translation for _, k in items])
        # composed here, not in a worker, so the cache outlives it (each one once)
        compose([k.translation for e, k in new if e.id not in self._composed], self.substrate)
        self._composed |= {e.id for e, _ in new}
        key = made.key[:common] + tuple(e.id for e, _ in new)
        return _InForce(active, items, made.translations[:common] + tuple(added), key,
                        frozenset(key), computes)

    def _read(self, entry: Entry) -> snapshot.Knowledge:
        """An entry's stored rules, parsed once (entries never change in place)."""
        kept = self._parsed.get(entry.id)
        if kept is None or kept[0] is not entry:
            kept = (entry, snapshot.Knowledge(kb_taught.translation(entry, self.kb),
                                              entry.placements))
            self._parsed[entry.id] = kept
        return kept[1]

    def knowledge(self) -> list[tuple[Entry, Translation]]:
        """The sentences in force with their translations."""
        return [(e, k.translation) for e, k in self.items()]

    def world(self) -> World:
        """The world now, with what was taught about where things are."""
        if self.hidden is not None:
            return snapshot.world_of(self.kb.base_world, [k for _, k in self.items()])
        if self._world is None:
            self._world = self._world_now()
        return self._world

    def _world_now(self) -> World:
        """The world of the sentences in force, from the last one made when they extend it.

        Teaching appends sentences, so the world after it is the one before with their
        moves (a few facts), not the world file with every move again; undo goes back to
        a world kept from before.
        """
        items = self.items()
        key = self._made.key
        kept = self._worlds.get(key)
        if kept is None:
            start, world = 0, self.kb.base_world
            for known, made in self._worlds.items():
                if len(known) > start and key[:len(known)] == known:
                    start, world = len(known), made
            kept = snapshot.world_of(world, [k for _, k in items[start:]])
            self._worlds[key] = kept
            while len(self._worlds) > WORLDS_KEPT:
                self._worlds.pop(next(iter(self._worlds)))
        return kept

    def program(self) -> str:
        """The whole knowledge as one standalone ASP program (``kejia kb export``)."""
        from kejia.planner.export import export

        return export(self.world(), [(f"[{e.id}] {e.text}", t) for e, t in self.knowledge()],
                      self.kb.origin)

    def changed(self) -> None:
        """Forget cached knowledge after the KB changed."""
        self._knowledge = self._world = None
        self._generation += 1

    # --- one turn -----------------------------------------------------------------------
    def check(self, text: str) -> KejiaError | None:
        """Whether `text` parses (for feedback as the user types); the error if not."""
        if len(text) > MAX_TEXT:
            return _too_long(text)
        if read_act(text).kind != "say":
            return None
        try:
            self.transformer.drs(text)
        except KejiaError as error:
            return error
        return None

    def awaits_answer(self, text: str) -> bool:
        """Whether `text`, if it is no sentence, answers a question back ("the red one")."""
        return self.state.pending is not None and len(text.split()) <= ANSWER_WORDS

    def say(self, text: str, knowledge_only: bool = False) -> Reply:
        """Take one turn of the dialogue.

        With `knowledge_only` (``kejia teach``), questions and tasks are refused as bad input.
        """
        start = time.perf_counter()
        with self._turn:
            self._cancelled.clear()
            self._knowledge_only = knowledge_only
            self._limits = Limits.within(self.time_limit)
            if self.forced_lang is None and text.strip():
                self.lang = language_of(text)  # --lang (force_language) or detected
            try:
                reply = self._one_turn(text)
            except KejiaError as error:
                reply = error_reply(text, error)
            finally:
                self._limits = None
            self._said(text)
        reply.said = text
        reply.lang = self.lang
        reply.time_s = time.perf_counter() - start
        return reply

    def close(self) -> None:
        """Stop the spare worker; release the KB folder."""
        with self._turn:
            self._closed = True
            self.drop_spare()
        self.kb.close()

    def drop_spare(self) -> None:
        """Stop the spare worker, if there is one (the next request forks its own)."""
        with self._turn:
            if self._spare is not None:
                self._spare.close()
                self._spare = None

    def cancel(self) -> None:
        """Stop a running request (from another thread, e.g. the TUI's Esc): kill its worker."""
        self._cancelled.set()


    @property
    def limits(self) -> Limits:
        """The running turn's limits; outside a turn, `time_limit` seconds from now."""
        return self._limits or Limits.within(self.time_limit)

    def bounded(self, call: Callable[[], T], limits: Limits | None = None) -> T | NoPlanWithin:
        """``call()`` in a worker stopped at the turn's deadline, a cancel or the memory limit."""
        if in_worker():  # "Why?" plans again inside its own worker
            return call()
        self.items()  # parsed here, so the cache outlives the worker
        self.busy.set()
        try:
            return within(call, limits or self.limits, self.memory_limit, self._cancelled)
        finally:
            self.busy.clear()

    def request(self, function: Callable[..., T], *arguments: Any,
                limits: Limits | None = None) -> T | NoPlanWithin:
        """``function(self, *arguments)`` as `bounded` does, in the spare when it is fresh.

        `function` is a module's function and `arguments` plain values (they are sent to
        the spare, forked by `prepare` before this turn); a spare made before a change of
        the KB is stopped, and a worker forked now.
        """
        if in_worker():
            return function(self, *arguments)
        limits = limits or self.limits
        spare, self._spare = self._spare, None
        if spare is not None and (spare.key != self._key() or not spare.ready):
            spare.close()
            spare = None
        if spare is None:
            return self.bounded(lambda: function(self, *arguments), limits)
        turn = _TurnState(self.state, limits, self._knowledge_only, self.hidden, self.lang)
        self.busy.set()
        try:
            return within_spare(spare, _in_turn, (turn, function, arguments), limits,
                                self.memory_limit, self._cancelled)
        finally:
            self.busy.clear()

    def prepare(self) -> None:
        """Fork a spare worker for the next request now (a shell calls it while idle).

        The next request then pays for its own work, not for the fork: a long-lived
        dialogue (the TUI) calls this after showing each answer, while the user types.
        """
        if in_worker():
            return
        with self._turn:
            if self._closed:
                return
            key = self._key()
            if self._spare is not None:
                if self._spare.key == key and self._spare.ready:
                    return
                self._spare.close()
                self._spare = None
            try:
                teaching.prepare(self)  # what each request reads, made before the fork
            except (KejiaError, OSError):
                return  # the request will say what is wrong, from a worker forked then
            self._spare = Spare(key, self)

    def _key(self) -> tuple[int, ...]:
        """What a spare worker's copy of the session must equal to serve a request."""
        return (self.kb.revision, self._generation, -1 if self.hidden is None else self.hidden,
                self.max_steps, round(self.time_limit * 1000))

    def _one_turn(self, text: str) -> Reply:
        if not text.strip():
            raise KejiaError("say a sentence, e.g. \"The book is on the table.\" or "
                             "\"Bring me the book.\"")
        if len(text) > MAX_TEXT:
            raise _too_long(text)
        act = read_act(text)
        if act.kind in _ACTS:
            return _ACTS[act.kind](self, act.text)
        notes: list[str] = []
        try:
            structures = self.transformer.drs(text)
        except KejiaError as error:
            pending = self.state.pending
            if pending is not None and self.awaits_answer(text):  # "the red one": an answer
                return self._task(pending.task, answer=text)
            resolved = anaphora.resolve(text, error, self.context, self.transformer.drs,
                                        self.transformer.rules.lexicon)
            if resolved is None:
                raise error from None
            _, structures, notes = resolved  # "Bring it to me.": it is the red cup
        self.state.context = " ".join(d.text for d in structures)  # for the next 'it'
        reply = self._sentences(structures)
        if notes:
            reply.text = " ".join(notes) + "\n" + reply.text
        return reply

    def _sentences(self, structures: list[DRS]) -> Reply:
        """Each run of knowledge, each question and each run of commands, in the order said."""
        if self._knowledge_only and not all(is_knowledge(d) for d in structures):
            asked = next(d.text for d in structures if not is_knowledge(d))
            raise KejiaError(f"{asked!r}: {KNOWLEDGE_ONLY}")
        replies: list[Reply] = []
        groups: list[tuple[str, list[DRS]]] = []
        for drs in structures:
            kind = ("knowledge" if is_knowledge(drs) else
                    "question" if drs.mood == "question" else "task")
            if groups and groups[-1][0] == kind and kind != "question":
                groups[-1][1].append(drs)
            else:
                groups.append((kind, [drs]))
        for kind, group in groups:
            if kind == "knowledge":
                replies.append(teaching.teach(self, group))
                if replies[-1].kind not in ("learned", "known"):
                    break  # refused: the rest of the turn would build on it
            elif kind == "question":
                replies.append(self.ask(group[0]))
            else:
                replies.append(self._task(" ".join(d.text for d in group)))
        return _joined(replies)

    # --- knowledge (workbench/teaching.py) ----------------------------------------------
    def switch(self, ident: int, on: bool) -> Reply:
        """Switch a taught sentence off (kept, not used) or back on (checked again)."""
        with self._turn:
            return teaching.switch(self, ident, on)

    def forget(self, ident: int) -> Reply:
        """Forget a taught sentence (undo gives it back)."""
        with self._turn:
            return teaching.forget(self, ident)

    def undo(self) -> Reply:
        """Take back the last change to the KB."""
        with self._turn:
            return teaching.undo(self)

    # --- questions and tasks ------------------------------------------------------------
    def ask(self, drs: DRS) -> Reply:
        """Answer a question from the KB (in a worker, within the turn's limits)."""
        question = self.transformer.compile(drs)  # bad input is reported here, as it is
        reply = self.request(_answer, drs, question)
        if self.hidden is None and not in_worker():  # "Why?" asks again: nothing to keep
            self.remember(LastTurn(TurnKind.QUESTION, drs.text))
        return reply if isinstance(reply, Reply) else explain.outcome_reply(self, reply)

    def _task(self, task: str, answer: str | None = None) -> Reply:
        outcome = self.plan(task, answer)
        pending = (Pending(task, outcome.question)
                   if isinstance(outcome, Clarification) and outcome.candidates else None)
        kind, because = TurnKind.TASK, ""
        if isinstance(outcome, NoPlanWithin):
            # "Why?" after no plan within the limits says so, not plan to the limit again
            kind = TurnKind.CANCELLED if outcome.cancelled else TurnKind.UNKNOWN
            because = reason_said(replies(self.lang), outcome)  # in the turn's language
        self.remember(LastTurn(kind, task, answer, because), pending)
        if isinstance(outcome, Plan) and self.hidden is None:
            self._planned = do_it.Planned(task, answer, outcome, self._key())
            self.state.planned = LastTurn(TurnKind.TASK, task, answer)  # for a later process
            self._unsaved = True
        return explain.outcome_reply(self, outcome)

    def do_it(self) -> Reply:
        """Carry out the last plan in the pybullet bridge ("Do it."; do_it.carry_out)."""
        return do_it.carry_out(self, self._planned, self._key(), self.time_limit,
                               self._cancelled, self.progress)

    def plan(self, task: str, answer: str | None = None,
             without: int | None = None) -> RequestOutcome:
        """Plan a task with the KB (optionally leaving out one taught sentence).

        The request runs in a worker within the turn's limits (`bounded`). Within a
        request ("Why?"), the last plan this process made for the KB as it is is that one.
        """
        last = self._planned
        if without is None and last is not None and in_worker() and \
                (last.task, last.answer, last.key) == (task, answer, self._key()):
            return last.plan
        limits = self.limits
        return self.request(_planned, task, answer, without, limits, limits=limits)

    def remember(self, last: LastTurn, pending: Pending | None = None) -> None:
        """Save what the last turn was (for "Why?") and a question waiting for its answer.

        Within `say`, the turn's end saves it (once, with what was said).
        """
        self.state.last, self.state.pending = last, pending
        self._unsaved = True
        if self._limits is None:
            self._save_dialogue()

    def _save_dialogue(self) -> None:
        if self._unsaved:
            self.kb.write_dialogue(self.state.dump())
            self._unsaved = False

    @property
    def context(self) -> list[str]:
        """Earlier turns a pronoun may refer back to: the last understood one first."""
        last = self.state.context
        return [*self.said, *([last] if last is not None else [])]

    @property
    def said(self) -> list[str]:
        """What was said in this KB's dialogue, oldest first (the last SAID_KEPT turns)."""
        return list(self.state.said)

    def _said(self, text: str) -> None:
        if text.strip() and len(text) <= MAX_TEXT and self.said[-1:] != [text]:
            self.state.said = (self.said + [text])[-SAID_KEPT:]
            self._unsaved = True
        self._save_dialogue()


@dataclass(frozen=True)
class _InForce:
    """The sentences in force as `Session.items` made them, with what callers ask of them."""

    entries: list[Entry]
    items: list[tuple[Entry, snapshot.Knowledge]]
    translations: tuple[Translation, ...]
    key: tuple[int, ...]  # their ids, in order
    ids: frozenset[int]
    computes: bool  # whether a rule of theirs computes a term (check_finite walks them)


@dataclass(frozen=True)
class _TurnState:
    """What a turn set in the session before its request, sent to a spare worker with it."""

    state: DialogueState
    limits: Limits
    knowledge_only: bool
    hidden: int | None
    lang: str


def _in_turn(session: Session, turn: _TurnState, function: Callable[..., T],
             arguments: tuple[Any, ...]) -> T:
    """In a spare worker: the session as the turn has it, then ``function(session, …)``."""
    session.state, session._limits = turn.state, turn.limits
    session._knowledge_only, session.hidden = turn.knowledge_only, turn.hidden
    session.lang = turn.lang
    return function(session, *arguments)


def _answer(session: Session, drs: DRS, question: Translation) -> Reply:
    """The answer to a question from the KB (in the request's worker)."""
    world = session.world()
    atoms = snapshot.model(world, [*(t for _, t in session.knowledge()), question],
                           session.substrate)
    found = sorted(str(a.value) for a in instances(Answer, atoms or ()))
    described = candidates(session.transformer.rules, drs, world, list(drs.referents),
                           False, session.substrate)
    said = answers.answer(drs, found, atoms, world, described, session.lang)
    return Reply("answer", said.text, translations=[question], answers=said.things,
                 negative=not said.known)


def _planned(session: Session, task: str, answer: str | None, without: int | None,
             limits: Limits) -> RequestOutcome:
    """A task planned with the KB, less one taught sentence (in the request's worker)."""
    items = [k for e, k in session.items() if e.id != without]
    world = snapshot.world_of(session.kb.base_world, items)
    return plan_request(session.transformer, world, task, answer=answer,
                        max_steps=session.max_steps, time_limit=session.time_limit,
                        knowledge=[k.translation for k in items], limits=limits,
                        substrate=session.substrate)


_ACTS = {"undo": lambda session, _text: teaching.undo(session),
         "forget_last": lambda session, _text: teaching.forget_last(session),
         "why": lambda session, _text: explain.why(session),
         "do": lambda session, _text: session.do_it(),
         "forget": teaching.forget_sentence}


def _too_long(text: str) -> KejiaError:
    return KejiaError(f"that is {len(text)} characters; one turn takes at most {MAX_TEXT} "
                      "(say it in several turns)")


def _joined(replies: list[Reply]) -> Reply:
    if len(replies) == 1:
        return replies[0]
    last = replies[-1]
    return Reply(last.kind, "\n".join(r.text for r in replies),
                 entries=[e for r in replies for e in r.entries],
                 translations=[t for r in replies for t in r.translations],
                 outcome=last.outcome, answers=last.answers, conflicts=last.conflicts,
                 words=" ".join(r.words for r in replies if r.words))



def builtin_world(name: str = "balance") -> Path:
    """A world shipped with kejia (kb/worlds/NAME.yaml)."""
    return WORLDS / f"{name}.yaml"


def world_argument(value: Path | None) -> Path | None:
    """--world: a file, an example folder, or the name of a built-in world ("balance")."""
    if value is None or value.exists() or value.suffix or len(value.parts) > 1:
        return value
    builtin = builtin_world(str(value))
    if not builtin.exists():
        names = ", ".join(sorted(p.stem for p in WORLDS.glob("*.yaml")))
        raise KejiaError(f"{value}: no such world file or folder, and no built-in world of that "
                         f"name (built in: {names})")
    return builtin


def open_session(folder: Path | None = None, world: Path | None = None,
                 rules: Sequence[Path] = (), max_steps: int = 30,
                 time_limit: float = 10.0, memory_limit: int | None = None,
                 substrate: Path | None = None, lang: str | None = None) -> Session:
    """A session on the KB in `folder` (default ./.kejia/kb), created with `world` if new.

    A KB keeps the rule folders and the substrate folder it was started with. `lang`
    (--lang en|zh) makes every reply be in that language; without it, replies follow
    the language of the last sentence said.
    """
    if substrate is not None:
        load_substrate(substrate)  # a bad folder is reported before a KB keeps it
    folder = folder or default_folder()
    # so are bad rule folders, for a new KB (an existing one says first if they are its own)
    new = not (folder / KNOWLEDGE).exists()
    given = load_rules(list(rules)) if rules and new else None
    kb = open_kb(folder, world_argument(world), builtin_world(), rules, substrate)
    try:
        # the KB's own rule folders (those it was started with: `rules`, when given), and
        # the world's names
        rule_set = rules_for(given if given is not None else
                             load_rules([Path(r) for r in kb.rules]), kb.base_world)
        own = load_substrate(Path(kb.substrate)) if kb.substrate else None
        return Session(kb, Transformer(rule_set), max_steps, time_limit, memory_limit, own,
                       lang)
    except BaseException:
        kb.close()
        raise
