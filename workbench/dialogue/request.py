"""A task request end to end: find what it refers to, ask back or report, then plan.

The outcome is one of the paper's dialogue results (a `RequestOutcome`): a plan; a
clarification question naming the candidates; an unknown referent; a request whose
words do not fit together; a provably impossible task; or no plan within the limits.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from kejia.grammar.drs import DRS, Task
from kejia.grammar.errors import KejiaError, KindMismatchError, MissingRoleError
from kejia.grammar.language import language_of
from kejia.grammar.zh_lexicon import read_zh_lexicon
from kejia.kb.world import World
from kejia.planner import feasibility, hierarchical
from kejia.planner.compose import Parts, compose
from kejia.planner.incremental import (
    IncrementalPlanner,
    lean_world,
    needed_world,
    with_fluents,
)
from kejia.planner.lower_bound import lower_bound
from kejia.planner.macros import Macros, taught_macros
from kejia.planner.outcomes import Plan
from kejia.planner.solving import Limits, OutOfTime
from kejia.planner.substrate import Substrate, default_substrate
from kejia.transform.engine import Transformer, Translation
from kejia.transform.ruleset import RuleSet
from kejia.workbench.dialogue import categories, relations, verbalise
from kejia.workbench.dialogue.dialogue_acts import is_knowledge
from kejia.workbench.dialogue.joint_request import conjoined
from kejia.workbench.dialogue.outcomes import (
    Clarification,
    RequestError,
    RequestOutcome,
    UnknownReferent,
)
from kejia.workbench.dialogue.referents import (
    Question,
    Reference,
    answer_matches,
    anyone_there,
    find_references_by_mode,
    question,
    said_places,
    sent_to,
)
from kejia.workbench.dialogue.templates import Templates, replies, word
from kejia.workbench.dialogue.verbalise import which_question


@dataclass(frozen=True)
class WhichOne(Clarification):
    """Which of several things a description means, with the question as data.

    The dialogue says it in its language from `asked` (explain.py); ``question`` is the
    English of the plan JSON. After an answer that fits none or several of them, the
    answer and the candidates it still fits.
    """

    asked: Question | None = None
    answer: str = ""
    chosen: tuple[str, ...] = ()


@dataclass(frozen=True)
class AskedWhere(Clarification):
    """Where someone is, or where in a room to put a thing, with the question as data.

    ``key`` is its template in rules/replies/ (``ask_where``, ``ask_where_look``,
    ``ask_where_put``); ``phrase`` the words of the task that name whom or where (as the
    user said them); ``spots`` the ids to choose from. ``question`` is the English of the
    plan JSON; the dialogue says it in its language (`where_said`).
    """

    key: str = ""
    phrase: str = ""
    spots: tuple[str, ...] = ()


def where_said(say: Templates, outcome: Clarification) -> str:
    """An `AskedWhere` in `say`'s language; "" for another question back.

    Said from its data only when the English templates give back its English exactly.
    """
    if not isinstance(outcome, AskedWhere) or not outcome.key:
        return ""
    if _where(replies("en"), outcome) != outcome.question:
        return outcome.question
    return _where(say, outcome)


def _where(say: Templates, asked: AskedWhere) -> str:
    if asked.key == "ask_where_look":
        return say("ask_where_look", phrase=asked.phrase)
    if asked.key == "ask_where":
        return say("ask_where", thing=said_named(say, asked.phrase))
    spots = [word(say, s.replace("_", " ")) for s in asked.spots]
    return say("ask_where_put", place=said_named(say, asked.phrase),
               options=say("list_separator").join(spots[:-1]), last=spots[-1])


def too_few(say: Templates, unknown: UnknownReferent, world: World) -> str:
    """Why nothing (or too few things) fits, from its data: "there is no blue can here".

    The things that fit by their ids (``things``) or their words (``named``).
    """
    if not unknown.candidates:
        return say("no_such", thing=unknown.phrase)
    return say("too_few", phrase=unknown.phrase, needed=unknown.needed,
               count=len(unknown.candidates),
               things=say("list_separator").join(unknown.candidates),
               named=say("list_separator").join(verbalise.name(world, say, c) or c
                                                for c in unknown.candidates))


def unknown_said(say: Templates, unknown: UnknownReferent, world: World) -> str:
    """An `UnknownReferent` in `say`'s language, when the English gives back its reason."""
    if not unknown.phrase or too_few(replies("en"), unknown, world) != unknown.reason:
        return unknown.reason
    return too_few(say, unknown, world)


def said_named(say: Templates, phrase: str) -> str:
    """A referent's phrase in `say`'s words: "the sprite", "Mary" (see `_named`)."""
    words = phrase.split()
    bare = " ".join(w for w in words if w.lower() not in _ARTICLES)
    named = word(say, bare)
    return say.said("thing", noun=named) if len(bare.split()) < len(words) else named


class _References:
    """find_references, computed once per request for each DRS, world and mode."""

    def __init__(self, rules: RuleSet, substrate: Substrate | None = None) -> None:
        self.rules = rules
        self.substrate = substrate
        self._seen: dict[tuple[int, int, bool], tuple[DRS, World, list[Reference]]] = {}

    def __call__(self, drs: DRS, world: World, places_too: bool = True) -> list[Reference]:
        key = (id(drs), id(world), places_too)
        if key not in self._seen:  # the objects are kept, so their ids stay theirs
            # both modes are asked for in turn: one solve answers both
            found = find_references_by_mode(self.rules, drs, world, (places_too,
                                                                     not places_too),
                                            self.substrate)
            for mode, references in found.items():
                self._seen[id(drs), id(world), mode] = (drs, world, references)
        return self._seen[key][2]


@dataclass(frozen=True)
class Understood:
    """A task understood in its world: what the planner is given (before it is made)."""

    world: World  # with what the command says of where things are
    taught: list[Translation]
    translations: list[Translation]
    assumed: tuple[str, ...]  # what was taken as so, in words

    def parts(self, substrate: Substrate | None = None) -> Parts:
        """The composed program: the taught sentences and the task's goal."""
        return compose([*self.taught, *self.translations], substrate)


def plan_request(transformer: Transformer, world: World, task: str,
                 teach: Sequence[str] = (), answer: str | None = None,
                 max_steps: int = 30, time_limit: float = 10.0,
                 knowledge: Sequence[Translation] = (),
                 on_planner: Callable[[IncrementalPlanner], None] | None = None,
                 substrate: Substrate | None = None, limits: Limits | None = None,
                 strategy: str = "auto", macros: Macros | None = None) -> RequestOutcome:
    """Understand `task` in `world` with the taught sentences, and plan it.

    `teach` are sentences to translate first, `knowledge` sentences already translated
    (a KB's); `on_planner` is given the planner before it solves, so a caller can cancel.
    `substrate` is the household one unless given; `limits`, the request's deadline (made
    when it arrived), bounds the feasibility check and the planner (else `time_limit`
    seconds of planning). `strategy`: flat, hierarchical, or auto (hierarchical for a
    large goal; planner/hierarchical.py), flat whenever no hierarchical plan is found;
    `macros` instead of the substrate's rules/macros file (``kejia plan --macros``).
    """
    understood = understand(transformer, world, task, teach, answer, knowledge, substrate)
    if not isinstance(understood, Understood):
        return understood
    world, taught, translations = understood.world, understood.taught, understood.translations
    # One program checks feasibility (the relaxed model) and plans: one grounding of now.
    relaxed = feasibility.relaxed_rules(taught, translations, substrate or default_substrate())
    parts = understood.parts(substrate)
    relaxed_rules = relaxed.rules if relaxed is not None else []
    # The Controls see only the things a plan can need; the others stay where they are,
    # in every state of the plan (needed_world).
    needed, staying = needed_world(world, [*parts.base, *parts.state, *parts.step,
                                           *parts.check, *relaxed_rules],
                                   substrate or default_substrate())
    planner = IncrementalPlanner(needed, parts, max_steps, time_limit, substrate, limits,
                                 relaxed_rules)
    impossible = feasibility.check_planned(planner, world, taught, translations, relaxed, limits)
    if impossible is not None:
        return impossible
    # a procedure taught in a sentence ("To heat food, …") is a macro task beside the
    # substrate's (or the --macros file's) own: a goal it achieves is planned through it
    substrate = substrate or default_substrate()
    macros = taught_macros(taught, substrate, macros)
    limits = limits or Limits.within(time_limit)
    if strategy == "auto" and macros is not None and hierarchical.achieves(
            macros, translations) and hierarchical.small(world, parts, translations, substrate):
        # A small goal a taught procedure achieves: planned flat (shortest, and fast), then
        # through the procedure at that length. The procedure is one way of doing it, kept
        # when it is as short ("Heat the milk and bring it to me."), not when the flat
        # planner does it in fewer steps ("Heat the milk and the bread.": both in at once,
        # not each heated on its own as the procedure says for one food).
        if on_planner is not None:
            on_planner(planner)
        shortest = planner.plan()
        if not isinstance(shortest, Plan):
            return replace(shortest, assumed=understood.assumed)
        length = len(shortest.steps)
        through = _hierarchical("hierarchical", world, needed, parts, translations, substrate,
                                limits, max_steps, macros, planner, length,
                                lambda marks: planner.in_order(marks, length))
        chosen = through if through is not None else shortest
        return replace(with_fluents(chosen, staying), assumed=understood.assumed,
                       lower_bound=len(shortest.steps))
    found = _hierarchical(strategy, world, needed, parts, translations, substrate, limits,
                          max_steps, macros, planner)
    if found is not None:
        return replace(with_fluents(found, staying), assumed=understood.assumed)
    if on_planner is not None:
        on_planner(planner)
    flat = planner.plan()  # shortest: every shorter horizon was proven impossible
    if isinstance(flat, Plan):
        return replace(with_fluents(flat, staying), assumed=understood.assumed,
                       lower_bound=len(flat.steps))
    return replace(flat, assumed=understood.assumed)


def _hierarchical(strategy: str, world: World, needed: World, parts: Parts,
                  translations: list[Translation], substrate: Substrate, limits: Limits,
                  max_steps: int, macros: Macros | None, planner: IncrementalPlanner,
                  exactly: int | None = None,
                  refine: Callable[[list[str]], Plan | None] | None = None) -> Plan | None:
    """A hierarchical plan (hierarchical.plan_with) with h+ as its lower bound, or None.

    Its Controls (the macro level, the check, the bound) read the world without the
    things the flat planner's grounding found unmoved and no other fact names
    (incremental.lean_world): they are placed in the plan's states as they were. A short
    task planned flat does not make that world.
    """
    made: list[tuple[World, tuple[str, ...]]] = []

    def lean() -> World:  # made once, and only when a hierarchical plan is tried
        if not made:
            made.append(lean_world(needed, planner.solver, substrate))
        return made[0][0]

    found = hierarchical.plan_with(strategy, world, parts, translations, substrate, limits,
                                   max_steps, macros, lean=lean, exactly=exactly,
                                   refine=refine)
    if found is None:
        return None
    leaner, staying = lean(), made[0][1]
    try:  # within what is left of the request's time
        # (h+ of the substrate's relaxation knows no taught effect: none through a
        # procedure, whose goal only taught sentences reach)
        bound = None if found.procedures else lower_bound(leaner, parts, substrate, limits)
    except OutOfTime:
        bound = None
    return replace(with_fluents(found, staying), lower_bound=bound)


def understand(transformer: Transformer, world: World, task: str,
               teach: Sequence[str] = (), answer: str | None = None,
               knowledge: Sequence[Translation] = (), substrate: Substrate | None = None
               ) -> Understood | RequestOutcome:
    """What `task` asks in `world`, ready to plan; or the outcome that ends it earlier.

    A question back, a referent that fits nothing, a role of the wrong kind end it here;
    what the command says of where things are is taken as so (`Understood.assumed`).
    """
    taught = [*knowledge, *_knowledge(transformer, teach)]
    try:
        structures = transformer.drs(task)
    except MissingRoleError as missing:  # "Go and find the fruits": go where?
        return Clarification(missing.question, reason=missing.reason)
    except KindMismatchError as mismatch:  # "Find the waving": a gesture, no thing
        return RequestError(mismatch.reason)
    if not any(drs.mood == "command" for drs in structures):
        raise KejiaError(f"{task!r} is not a task: give a command such as \"Bring me the "
                         "book.\" (knowledge goes in --teach)")
    translations: list[Translation] = []
    assumed: list[str] = []
    references = _References(transformer.rules, substrate)
    for drs in structures:
        bindings: dict[str, str] = {}
        if drs.mood == "command":
            world = _take_as_said(references, world, drs, assumed)
            world = categories.take_categories_as_said(transformer.rules, references, world,
                                                       drs, assumed)
            world = categories.take_unknown_things_as_there(transformer.rules, references,
                                                            world, drs, assumed)
            world, asked = _place_people(references, world, drs, assumed, bindings)
            if asked is not None:
                return asked
            outcome = _resolve(transformer, references, world, drs, answer, bindings)
            if outcome is not None:
                return outcome
        translations.append(transformer.compile(drs, bindings))
    # two task sentences ask for both: side by side their goal rules would be met by either
    return Understood(world, taught, conjoined(translations), tuple(assumed))


def _knowledge(transformer: Transformer, teach: Sequence[str]) -> list[Translation]:
    """The translations of sentences given as knowledge; a task or question is refused.

    "--teach 'Bring me the can.'" would otherwise become a goal of its own beside the task.
    """
    translations = [t for sentence in teach for t in transformer.translate(sentence)]
    for translation in translations:
        if not is_knowledge(translation.drs):
            raise KejiaError(f"{translation.drs.text!r} is a {translation.drs.mood}, not "
                             "knowledge: --teach takes information, causal rules and norms; "
                             "give the task itself as the last argument")
    return translations


def _take_as_said(references: _References, world: World, drs: DRS,
                  assumed: list[str]) -> World:
    """Take where the command says a thing is now as true, over the world's default.

    "The sprite from the side table": when the thing itself is clear, it is moved there at
    time 0, and each such override is reported.
    """
    described = {r.referent.name: r for r in references(drs, world)}
    plain = {r.referent.name: r for r in references(drs, world, False)}
    for name, reference in described.items():
        if reference.candidates or len(plain.get(name, reference).candidates) != 1:
            continue
        thing = plain[name].candidates[0]
        for _, place in said_places(drs, name):
            spots = plain.get(place)
            sent = place == sent_to(drs, name)
            if spots is None or len(spots.candidates) != 1:
                continue
            where = spots.candidates[0]
            relation = "in" if where in world.rooms else world.placement(thing, where)[0]
            if sent and _already_at(world, thing, where):
                continue
            world = world.relocated(thing, where)
            assumed.append(replies("en")("assumed_sent" if sent else "assumed_said",
                                         thing=_named(reference), relation=relation,
                                         place=_named(spots)))
    return world


def _in_or_at(world: World, spots: Reference) -> str:
    return "in" if spots.candidates[0] in world.rooms else "at"


def _already_at(world: World, thing: str, place: str) -> bool:
    """Whether `thing` is at `place` now (in it, when `place` is a room)."""
    where = world.whereabouts(thing)
    if where is None:
        return False
    if place in world.rooms:
        return world.room_of(where[1]) == place
    return where[1] == place


def _place_people(references: _References, world: World, drs: DRS, assumed: list[str],
                  bindings: dict[str, str]) -> tuple[World, Clarification | None]:
    """People the task is about whose whereabouts nobody knows (no 'at' in the world).

    "The person at the exit": someone is there, so an unnamed person is added there (and
    said so); "Find a person": where should the robot look? is asked back.
    """
    described = {r.referent.name: r for r in references(drs, world)}
    plain = references(drs, world, False)
    for reference in plain:
        people = reference.candidates
        if not people or any(world.things.get(c) != "person" for c in people):
            continue
        name = reference.referent.name
        located = [c for c in people if c not in world.unplaced and c != "user"]
        places = said_places(drs, name)
        if places and not described[name].candidates:
            spots = {r.referent.name: r for r in plain}.get(places[0][1])
            if spots is None or len(spots.candidates) != 1:
                continue
            someone = _someone(world)
            world = world.with_someone(someone, spots.candidates[0])
            bindings[name] = someone
            preposition = places[0][0]
            sent_there = places[0][1] == sent_to(drs, name)
            assumed.append(replies("en")(
                "assumed_someone_sent" if sent_there else "assumed_someone_said",
                relation=_in_or_at(world, spots) if sent_there else preposition,
                place=_named(spots)))
        elif not places and not located and (sent := _sent_to(drs, plain, name)) is not None:
            # "Navigate to the corridor, locate Robin": Robin is where I am sent.
            room, spots = sent
            if len(people) == 1:
                world = world.relocated(people[0], room)
                assumed.append(replies("en")("assumed_sent", thing=_named(reference),
                                             relation="in", place=_named(spots)))
            else:
                someone = _someone(world)
                world = world.with_someone(someone, room)
                bindings[name] = someone
                assumed.append(replies("en")("assumed_someone_sent", relation="in",
                                             place=_named(spots)))
        elif not places and not located:
            whom = _named(reference)
            question = (f"Where is {whom}?" if reference.referent.definite else
                        f"Where should I look for {reference.referent.phrase}?")
            return world, AskedWhere(question, key="ask_where" if reference.referent.definite
                                     else "ask_where_look", phrase=reference.referent.phrase)
    return world, None


def _someone(world: World) -> str:
    """A fresh id for an unnamed person: someone_1, someone_2, …."""
    return f"someone_{sum(t.startswith('someone_') for t in world.things) + 1}"


def _sent_to(drs: DRS, plain: list[Reference], referent: str
             ) -> tuple[str, Reference] | None:
    """The room an earlier task of the sentence sends the robot to, before `referent`."""
    by_name = {r.referent.name: r for r in plain}
    room = None
    for task in (c for c in drs.box.conditions if isinstance(c, Task)):
        if referent in {r for _, refs in task.roles for r in refs}:
            return room
        for role, refs in task.roles:
            spots = by_name.get(refs[0]) if role == "place" and refs else None
            if spots is not None and len(spots.candidates) == 1:
                room = (spots.candidates[0], spots)
    return None


def _named(reference: Reference) -> str:
    """A referent in words: "the sprite", "Mary" (names take no article)."""
    words = reference.referent.phrase.split()
    bare = [w for w in words if w.lower() not in _ARTICLES]
    return ("the " if len(bare) < len(words) else "") + " ".join(bare)


_ARTICLES = ("the", "a", "an", "my", "your", "some")
_KIND_OF = {"object": "object", "person": "person", "furniture": "place", "end": "place",
            "room": "place"}
_WORDS = {"object": "a thing", "person": "a person", "place": "a place"}


def _incongruent(transformer: Transformer, world: World, drs: DRS,
                 references: dict[str, Reference]) -> RequestError | None:
    """A role filled by the wrong kind of thing ("Grasp the kitchen."), named."""
    for task in (c for c in drs.box.conditions if isinstance(c, Task)):
        sense = transformer.rules.lexicon.verbs[task.verb].senses[task.sense]
        for role, names in task.roles:
            allowed = sense.kinds_of(role)
            for name in names:
                reference = references.get(name)
                if not allowed or reference is None or not reference.candidates:
                    continue
                kinds = {_KIND_OF.get(world.things.get(c, ""), "thing")
                         for c in reference.candidates}
                if not kinds & set(allowed):
                    phrase, first = reference.referent.phrase, sorted(kinds)[0]
                    if language_of(drs.text) != "en":  # the grammar's template, in words
                        return RequestError(_mismatch_said(
                            transformer, language_of(drs.text), task, phrase, first, allowed,
                            role), tuple(reference.candidates))
                    kind = _WORDS.get(first, first)
                    need = " or ".join(_WORDS[k] for k in allowed)
                    return RequestError(
                        f"'{phrase}' is {kind}, but '{task.verb}' needs "
                        f"{need} as its {role}", tuple(reference.candidates))
    return None


def _mismatch_said(transformer: Transformer, lang: str, task: Task, phrase: str, kind: str,
                   allowed: Sequence[str], role: str) -> str:
    """A role filled by the wrong kind of thing, by semantics.LANG.yaml's ``kind_mismatch``.

    The verb as the user said it: the longest of its words in the task's phrase.
    """
    from kejia.grammar.messages import WORDS, messages

    said = messages(lang)
    verbs = [w.surface for w in read_zh_lexicon(transformer.rules.lexicon).words.values()
             if w.english == task.verb and w.surface in task.phrase]
    return said.say("kind_mismatch", phrase=phrase, what=said.word(f"need_{kind}"),
                    verb=max(verbs, key=len) if verbs else task.verb,
                    need=said.word("need_or").join(said.word(f"need_{k}") for k in allowed),
                    role=said.word(f"role_{role}") if f"role_{role}" in WORDS else role)[0]


def _which_spot(world: World, drs: DRS, found: dict[str, Reference]
                ) -> Clarification | None:
    """An object taken to a room with several places in it: where in the room?"""
    for task in (c for c in drs.box.conditions if isinstance(c, Task)):
        roles = dict(task.roles)
        themes = [found.get(n) for n in roles.get("theme", ())]
        if not themes or not all(t and t.candidates and all(
                world.things.get(c) == "object" for c in t.candidates) for t in themes):
            continue
        for role in ("recipient", "place"):
            for name in roles.get(role, ()):
                target = found.get(name)
                if target is None or len(target.candidates) != 1 \
                        or target.candidates[0] not in world.rooms:
                    continue
                room = target.candidates[0]
                spots = sorted(f for f, r in world.located.items()
                               if r == room and world.has("surface", f))
                if len(spots) > 1:
                    options = ", ".join(s.replace("_", " ") for s in spots[:-1])
                    return AskedWhere(
                        f"Where in {_named(target)} should I put it: on the {options} or "
                        f"the {spots[-1].replace('_', ' ')}?", tuple(spots),
                        key="ask_where_put", phrase=target.referent.phrase,
                        spots=tuple(spots))
    return None


def _resolve(transformer: Transformer, references: _References, world: World, drs: DRS,
             answer: str | None, bindings: dict[str, str]
             ) -> Clarification | UnknownReferent | RequestError | None:
    found = {r.referent.name: r for r in references(drs, world)}
    plain = {r.referent.name: r for r in references(drs, world, False)}
    # "Lead the food from the desk to the bed": no food there, but food is no person; the
    # kind of a phrase is that of what it names, wherever the command says it is
    kinds = {**plain, **{name: r for name, r in found.items() if r.candidates}}
    mismatch = _incongruent(transformer, world, drs, kinds)
    if mismatch is not None:
        return mismatch
    spot = _which_spot(world, drs, found) if answer is None else None
    if spot is not None:
        return spot
    for reference in references(drs, world):
        unsure = None if reference.candidates else relations.undecided(
            transformer.rules, drs, reference.referent.name, references.substrate)
        if unsure is not None:  # "the object above the pringles": above is not recorded
            return UnknownReferent(unsure)
        without_place = plain.get(reference.referent.name)
        if not reference.candidates and without_place and len(without_place.candidates) > 1:
            reference = without_place  # "the fruits from the table": none there, so which?
        phrase = reference.referent.phrase
        bare = _named(reference).removeprefix("the ")
        if len(reference.candidates) < reference.needed:
            count = len(reference.candidates)
            unknown = UnknownReferent("", tuple(reference.candidates),
                                      bare if not count else phrase, reference.needed)
            return replace(unknown, reason=too_few(replies("en"), unknown, world))
        if reference.referent.definite and len(reference.candidates) > 1 \
                and not anyone_there(world, drs, reference) \
                and not categories.any_member(transformer.rules, drs, world, reference):
            asked = question(world, reference)
            if answer is None:
                return WhichOne(asked.text, tuple(asked.candidates), asked=asked)
            chosen = answer_matches(answer, asked.candidates, world, transformer.rules.lexicon)
            if len(chosen) != 1:
                return WhichOne(which_question(replies("en"), world, asked.phrase,
                                               asked.options, answer, chosen),
                                tuple(chosen or asked.candidates), asked=asked,
                                answer=answer, chosen=tuple(chosen))
            bindings[reference.referent.name] = chosen[0]
    return None
