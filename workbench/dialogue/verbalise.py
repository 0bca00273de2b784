"""A plan said in words, in the language of the dialogue.

"I will go to the dining room, take both beers, come back and give them to you." Each step
is said by its action's template (``actions:`` in ``rules/replies/LANG.yaml``), its
arguments named by the world's words: a thing by its sort and colour ("the red can", "the
beer"), a room or door by its id ("the dining room"), the user as "you"; in Chinese
through ``rules/replies/zh_words.yaml``. Steps in a row that do the same to several
things are said once ("take both beers"); things just named are "it" or "them"; going
back to the room the robot started in is "come back"; going to a piece of furniture in
another room is going to that room.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from kejia.grammar.language import language_of
from kejia.kb.world import World
from kejia.planner.outcomes import Plan
from kejia.planner.substrate import Substrate, default_substrate
from kejia.workbench.dialogue.templates import Templates, field_names, replies, word


@dataclass(frozen=True)
class _Step:
    """One step, or steps in a row doing the same to several things (`things`)."""

    name: str
    things: tuple[str, ...]  # the first argument of each step
    rest: tuple[str, ...]  # the other arguments, the same in each


def plan_words(plan: Plan, world: World, lang: str = "en",
               substrate: Substrate | None = None) -> str:
    """The plan said in words, in `lang` ("I will take the red can, put it on …")."""
    say = replies(lang)
    if not plan.steps:
        return say.said("nothing")
    namer = _Namer(world, say)
    actions = {a.name: field_names(a.parameters)
               for a in (substrate or default_substrate()).actions}
    start = world.whereabouts("agent")
    home = world.room_of(start[1]) if start is not None else None
    here = home
    last: tuple[str, ...] = ()  # the things named last: "it", "them"
    phrases = []
    for step in _grouped([_parsed(s.action) for s in plan.steps], world):
        fields = actions.get(step.name)
        if step.name == "goto" and step.things:
            place = step.things[0]
            room = world.room_of(place) or place
            if room == home and here != home:
                phrases.append(say.said("come_back"))
            else:
                shown = room if room != here or place in world.rooms else place
                phrases.append(_action(say, step.name, fields, [namer.one(shown)], step))
            here = room
            continue
        if not step.things:  # an action without arguments ("wait")
            phrases.append(_action(say, step.name, fields, [], step))
            continue
        if fields is None or len(fields) != 1 + len(step.rest):
            phrases.append(say.said("other", action=", ".join(
                f"{step.name}({', '.join((t, *step.rest))})" for t in step.things)))
            continue
        first = (say.said("it" if len(step.things) == 1 else "them")
                 if set(step.things) == set(last) else namer.many(step.things))
        if all(world.things.get(t) == "object" for t in step.things):
            last = step.things
        phrases.append(_action(say, step.name, fields,
                               [first, *(namer.one(a) for a in step.rest)], step))
    return say.said("say", steps=_joined(say, phrases))


def name(world: World, say: Templates, thing: str) -> str | None:
    """A world's thing in `say`'s words ("the red can", "红色的罐子"); None if it has none.

    A thing has words when it is named by its sort (and colour), is a person, a room or
    the user, or the language's words (zh_words.yaml) list its id; else only its id names it.
    """
    namer = _Namer(world, say)
    return namer.one(thing) if namer.has_words(thing) else None


def noun(world: World, say: Templates, thing: str) -> str:
    """A world's thing by its noun, without an article: "red can", "红色的罐子", "kitchen".

    Its sort (and colour) when named by them, else its word or its letters.
    """
    return _Namer(world, say).noun(thing)


def task_words(world: World, say: Templates, task: str) -> str:
    """A task term in words: ``heat(milk1)`` → "heat the milk", "加热牛奶".

    The verb by its word (zh_words.yaml, else its letters), its things by `name`; a task
    whose things have no words is said as the term it is.
    """
    verb, things = _parsed(task)
    said = [name(world, say, t) for t in things]
    if any(s is None for s in said):
        return task
    verb_said = say.words.get(verb) or verb.replace("_", " ")
    if not said:
        return verb_said
    return say.said("task", verb=verb_said, things=_joined(say, [s for s in said if s]))


def which_question(say: Templates, world: World, phrase: str,
                   options: Sequence[tuple[str, tuple[str, ...]]], answer: str = "",
                   chosen: Sequence[str] = ()) -> str:
    """"Which one do you mean by 'the can': can1 (red) or can2 (green)?" in `say`'s words.

    Each candidate by ``clarify_option`` (``…_bare`` when no sort tells it apart) when
    every candidate has words and no two are said alike (its id, the telling sorts and
    its words: the template chooses; Chinese says 绿色的罐子), else by ``clarify_option_id``
    (its id and the sorts that tell it apart) or its id alone. After an answer that fits
    none or several of them, the answer and what it still fits.
    """
    named = [name(world, say, thing) for thing, _ in options]
    by_words = all(named) and len(set(named)) == len(named)
    if len({telling for _, telling in options}) == 1:  # nothing told apart: "beer1 (beer)"
        options = [(thing, ()) for thing, _ in options]
    said: list[str] = []
    for (thing, telling), words in zip(options, named, strict=True):
        told = say("list_separator").join(word(say, t) for t in telling)
        if by_words:
            key = "clarify_option" if telling else "clarify_option_bare"
            said.append(say(key, thing=thing, telling=told, named=words))
        else:
            said.append(say("clarify_option_id", thing=thing, telling=told) if telling
                        else thing)
    text = say("clarify_which", phrase=phrase,
               options=say("list_separator").join(said[:-1]) + say("which_or") + said[-1])
    if not answer:
        return text
    if not chosen:
        return say("clarify_means_none", question=text, answer=answer)
    chosen_named = [name(world, say, c) for c in chosen]
    if not all(chosen_named) or len(set(chosen_named)) < len(chosen_named):
        chosen_named = list(chosen)  # said alike: by their ids
    return say("clarify_means_still", question=text, answer=answer,
               chosen=say("or").join(chosen),
               chosen_named=say("or").join(n or "" for n in chosen_named))


def outcome_words(outcome: object, world: World, task: str, lang: str | None = None,
                  substrate: Substrate | None = None) -> str:
    """A task's plan in words, in `lang` or else the task's language; "" for no plan."""
    if not isinstance(outcome, Plan):
        return ""
    return plan_words(outcome, world, lang or language_of(task), substrate)


def _action(say: Templates, name: str, fields: tuple[str, ...] | None, named: list[str],
            step: _Step) -> str:
    said = say.action(name, **dict(zip(fields or (), named, strict=False)))
    if said is None or fields is None or len(fields) != len(named):
        arguments = ", ".join((*step.things, *step.rest))
        return say.said("other", action=f"{name}({arguments})" if arguments else name)
    return said


def _joined(say: Templates, phrases: Sequence[str]) -> str:
    if len(phrases) == 1:
        return phrases[0]
    return say.said("separator").join(phrases[:-1]) + say.said("last_separator") + phrases[-1]


def _parsed(action: str) -> tuple[str, tuple[str, ...]]:
    """``hand_over(beer1,user)`` → ("hand_over", ("beer1", "user"))."""
    name, _, inside = action.partition("(")
    return name, tuple(a.strip() for a in inside.rstrip(")").split(",") if a.strip())


def _grouped(steps: list[tuple[str, tuple[str, ...]]], world: World) -> list[_Step]:
    """Steps in a row with the same action and other arguments, on things of one sort, as one.

    "take both beers"; two buttons pressed one after the other stay two presses.
    """
    listed = world.data.get("objects") or []
    sorts = {e["id"]: e.get("sort") for e in listed if isinstance(e, dict) and "id" in e} \
        if isinstance(listed, list) else {}
    found: list[_Step] = []
    for name, arguments in steps:
        thing, rest = (arguments[0], arguments[1:]) if arguments else ("", ())
        previous = found[-1] if found else None
        if previous is not None and previous.name == name and previous.rest == rest \
                and thing and world.things.get(thing) == "object" \
                and thing not in previous.things \
                and sorts.get(thing) == sorts.get(previous.things[0]) \
                and all(world.things.get(t) == "object" for t in previous.things):
            found[-1] = _Step(name, (*previous.things, thing), rest)
        else:
            found.append(_Step(name, (thing,) if thing else (), rest))
    return found


class _Namer:
    """A world's things in words: "the red can", "the dining room", "you", "Jim"."""

    def __init__(self, world: World, say: Templates) -> None:
        self.world = world
        self.say = say
        self.entries: dict[str, dict[str, Any]] = {}
        for section in ("objects", "furniture", "people", "doors"):
            listed = world.data.get(section) or []
            for entry in listed if isinstance(listed, list) else []:
                if isinstance(entry, dict) and isinstance(entry.get("id"), str):
                    self.entries[entry["id"]] = entry

    def has_words(self, thing: str) -> bool:
        """Whether words name the thing, not only its id (see `name`)."""
        return thing == "user" or thing in self.say.words \
            or self.world.things.get(thing) == "person" or thing in self.world.rooms \
            or self.described(thing)[0] is not None

    def word(self, ident: str) -> str:
        """An id or sort in words: the language's word for it, else its own letters."""
        return self.say.words.get(ident) or ident.replace("_", " ")

    def described(self, thing: str) -> tuple[str | None, str | None]:
        """(sort, colour) when the thing is named by its sort ("beer1": a beer), else Nones."""
        entry = self.entries.get(thing)
        if entry is None:  # a thing taught ("There is a blue can on the table.": blue_can_1)
            return self._taught(thing)
        sort, colour = entry.get("sort"), entry.get("color")
        if not isinstance(sort, str):
            return None, None
        colour = colour if isinstance(colour, str) else None
        if re.fullmatch(re.escape(sort) + r"_?\d*", thing) or \
                colour is not None and thing == f"{colour}_{sort}":
            return sort, colour
        return None, None

    def _taught(self, thing: str) -> tuple[str | None, str | None]:
        """(sort, colour) of a thing not in the world file, from its id and its sorts.

        A taught thing's id is its words and a number (``blue_can_1``, ``cup_1``).
        """
        stem = re.sub(r"_\d+$", "", thing)
        own = {p for p, t in self.world.unary if t == thing}
        if stem in own:
            return stem, None
        colour, _, sort = stem.partition("_")
        if sort in own and colour in own:
            return sort, colour
        return None, None

    def noun(self, thing: str) -> str:
        sort, colour = self.described(thing)
        if sort is None:
            return self.word(thing)
        if colour is None:
            return self.word(sort)
        return self.say.said("described", colour=self.word(colour), noun=self.word(sort))

    def one(self, thing: str) -> str:
        if thing == "user":
            return self.say.said("you")
        if self.world.things.get(thing) == "person":
            name = self.say.words.get(thing) or " ".join(
                w[:1].upper() + w[1:] for w in thing.split("_"))
            return self.say.said("person", name=name)
        return self.say.said("thing", noun=self.noun(thing))

    def many(self, things: tuple[str, ...]) -> str:
        """Several things: "both beers" when they are of one sort and look alike, else a list."""
        if len(things) == 1:
            return self.one(things[0])
        kinds = {self.described(t) for t in things}
        sort, colour = next(iter(kinds))
        if len(kinds) == 1 and sort is not None:
            noun = self.noun(things[0])
            word = self.word(sort)
            plural = self.say.plurals.get(word) or self.say.said("plural", noun=word)
            if colour is not None:
                plural = self.say.said("described", colour=self.word(colour), noun=plural)
            classifier = self.say.classifiers.get(sort, self.say.classifiers.get("default", ""))
            return self.say.said("things", count=len(things), noun=noun,
                                 plural=plural,
                                 number=self.say.numbers.get(str(len(things)),
                                                             str(len(things))),
                                 classifier=classifier)
        return _joined(self.say, [self.one(t) for t in things])
