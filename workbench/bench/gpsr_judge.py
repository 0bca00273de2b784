"""What a generated GPSR command asks, and whether a plan does it (``kejia bench gpsr-plan``).

The tasks come from the generator's own JSON (``values`` and ``wildcards`` give the true
object, placement, beacon, room and name) and from the shape of the grammar rule the
command was made from, never from our own parse of it. A command of several parts
("Go to the bedroom, find a person, and tell the time") gives one `Task` per part, and
each is judged on the plan's steps and final state by the rules of the issue 9
vocabulary: a delivery to a person ends ``with(O,P)``, a placement ``on``/``in`` the
named furniture, telling what was perceived comes after a ``look`` at the right place,
speaking to someone at a beacon after going there, finding ends with ``seen(X)``.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

# Intents, as the benchmark's table names them.
TO_USER = "deliver to the user"
TO_PERSON = "deliver to a named person"
PLACE = "place on furniture"
COUNT = "count objects and tell"
COUNT_PEOPLE = "count people and tell"
PICK_OUT = "tell the biggest/heaviest … object"
FIND_OBJECT = "find an object in a room"
FIND_PERSON = "find a person"
TELL_ABOUT = "tell the name/gender/pose of a person"
ANSWER = "answer a question to someone"
SAY = "tell something (time, date, joke …)"
GO = "go to a place"
MEET = "meet a person"
FOLLOW = "follow a person"
GUIDE = "guide a person"
POUR = "pour"
ASK_BACK = "incomplete: ask back"
REFUSE = "erroneous: refuse or ask back"

PEOPLE_WORDS = r"(?:a person|someone|a (?:man|woman|boy|girl|male person|female person))"
SPEAKERS = r"(?:answer|tell|say)"


@dataclass(frozen=True)
class Task:
    """One part of a command: its intent and the world ids it is about.

    `things` are the objects that fit (several for "the drinks" / "the left most
    object"), `person` whom it is for or about, `place` a furniture or beacon id, `room`
    a room id.
    """

    intent: str
    things: tuple[str, ...] = ()
    person: str | None = None
    place: str | None = None
    room: str | None = None


@dataclass(frozen=True)
class Layout:
    """What the judge needs of a world: rooms, furniture's rooms, objects' categories."""

    rooms: frozenset[str]
    located: dict[str, str]
    categories: dict[str, str] = field(default_factory=dict)  # object id → category id
    placed: frozenset[str] = frozenset()  # people the world says where they are
    # object id → (the placement it is on, its position from the placement's left)
    positions: dict[str, tuple[str, float]] = field(default_factory=dict)

    def beside(self, landmark: str, side: str, on: str | None = None) -> tuple[str, ...]:
        """The objects to the landmark's left or right (by position) on its placement.

        `on`: the placement the command says (the robot takes it as so, as planned).
        """
        if landmark not in self.positions:
            return ()
        where, at = self.positions[landmark]
        where = on or where
        return tuple(sorted(o for o, (p, x) in self.positions.items() if p == where
                            and (x < at if side == "left" else x > at)))

    def members(self, category: str) -> tuple[str, ...]:
        """The objects of a generator category ("drinks", "cleaning stuff")."""
        wanted = {ident(category), ident(category).removesuffix("s")}
        return tuple(sorted(o for o, c in self.categories.items() if c in wanted))

    def in_room(self, place: str, room: str) -> bool:
        """Whether `place` is the room itself or a piece of furniture in it."""
        return place == room or self.located.get(place) == room


def ident(words: str) -> str:
    """The world id the arena gives a generator name: snake_case ("end table" → end_table)."""
    return re.sub(r"\W+", "_", words.strip().lower()).strip("_")


# --- what a command asks ----------------------------------------------------------------

def _wildcards(item: dict[str, Any], kind: str) -> list[dict[str, Any]]:
    return [w for w in item.get("wildcards", []) if w.get("type") == kind
            or w.get("wildcard") == kind or w.get("kind") == kind]


def _value(item: dict[str, Any], kind: str, number: int | None = None,
           shown: bool = True) -> str | None:
    """The id of the `kind` wildcard with that number (any when None) shown in the command."""
    for entry in _wildcards(item, kind):
        if (number is None or entry.get("id") == number) and (entry["in_command"] or not shown):
            return ident(entry["value"])
    return None


def _things(item: dict[str, Any], layout: Layout, clause: str) -> tuple[str, ...]:
    """The objects a clause's object phrase may stand for: the object, or any member."""
    beside = re.search(r"\bobject (?:at the )?(left|right) of the (\w+(?: \w+)?)", clause)
    if beside:  # "the object at the right of the knife": not the knife, one beside it
        landmark = next((ident(e["value"]) for e in _wildcards(item, "object")
                         if e["in_command"] and e["value"].lower() in beside.group(2)), "")
        said = re.search(r"\bfrom the (\w+(?: \w+)?)$", clause)
        return layout.beside(landmark, beside.group(1), ident(said.group(1)) if said else None)
    for entry in _wildcards(item, "object"):
        if entry["in_command"] and entry["obfuscated"]:
            return layout.members(entry["category"]) or (ident(entry["value"]),)
        if entry["in_command"] and ident(entry["value"]).replace("_", " ") in clause:
            return (ident(entry["value"]),)
    for entry in _wildcards(item, "category"):
        if entry["in_command"]:
            return layout.members(entry["value"])
    if re.search(r"\bobject\b", clause):  # "the left most object", "the object above …"
        return tuple(sorted(layout.categories))
    # Category III names some objects in its rules, not by wildcard ("the bowl").
    return tuple(o for o in sorted(layout.categories)
                 if re.search(rf"\b{o.replace('_', ' ')}\b", clause))


def _person(item: dict[str, Any], clause: str) -> str | None:
    if re.search(r"\bme\b", clause):
        return "user"
    for name in item["values"].get("name", []):
        if re.search(rf"\b{name.lower()}\b", clause) or re.search(r"\b(him|her)\b", clause):
            return ident(name)
    return None


def _clauses(command: str) -> list[str]:
    text = re.sub(r"^(could you please|could you|robot please|please)\s+", "",
                  command.strip().rstrip(".").lower())
    return [c.strip() for c in re.split(r",\s*(?:and\s+)?|\s+and\s+", text) if c.strip()]


def wanted_outcome(item: dict[str, Any], layout: Layout | None = None) -> str:
    """What a command should get: "plan", "question" (incomplete) or "error" (erroneous).

    Category III mixes in incomplete and erroneous commands; their meta says so. A thing or
    person "not at the X but somewhere else in the same room" is for the robot to find, so
    those are plans; "from the bed to the bed" (meta: "Destination is …") may be refused or
    asked back ("refusal"). "Follow Jennifer" (meta: "Jennifer is at the desk") lacks where
    she is, unless the layout's world says where she is: then it is a plan.
    """
    meta = " ".join(item.get("meta", []))
    known = re.match(r"(\w+) is at the ", meta)
    if known and layout is not None and ident(known.group(1)) in layout.placed:
        return "plan"
    if "Replace " in meta:
        return "error"
    if "Destination is" in meta:
        return "refusal"
    if re.search(r"must be taken from| is at the ", meta):
        return "question"
    command = item["command"].lower()
    obfuscated = any(w["obfuscated"] and w["in_command"] for w in _wildcards(item, "object"))
    if item.get("grammar") == "category3" and obfuscated and not re.search(r"\bfrom\b", command):
        return "question"  # "Bring me the snacks", "Deliver drinks to me": which one?
    return "plan"


def tasks(item: dict[str, Any], layout: Layout) -> list[Task]:
    """Every part of the command `item` (a generator JSON line), in the command's order."""
    wanted = wanted_outcome(item, layout)
    if wanted != "plan":
        return [Task(ASK_BACK if wanted == "question" else REFUSE)]
    found: list[Task] = []
    for clause in _clauses(item["command"]):
        task = _clause_task(item, layout, clause, found)
        if task is not None:
            found.append(task)
    return found


def _clause_task(item: dict[str, Any], layout: Layout, clause: str, before: list[Task]
                 ) -> Task | None:
    """The task of one clause; None for clauses that only set up another ("take the X")."""
    person = _person(item, clause)
    beacon = _value(item, "beacon", 2) if re.search(r"\bto the\b", clause) else None
    if re.match(r"(pour)\b", clause):
        return Task(POUR)
    if re.match(r"(go|navigate|enter)\b", clause):
        where = _named_place(item, clause)
        in_rooms = where in layout.rooms
        return Task(GO, place=None if in_rooms else where, room=where if in_rooms else None)
    if re.match(r"meet\b", clause):
        return Task(MEET, person=person, place=_named_place(item, clause) or _last_place(before))
    if re.match(r"you (may|can|will) find\b", clause):
        return None  # where the person to guide is: the guide task reads it
    if re.match(r"follow\b", clause):
        # Only a room the command says: where the person walks to otherwise is the
        # referee's note (meta), which no plan can know before following.
        return Task(FOLLOW, person=person, room=_value(item, "room", 2))
    guided = re.match(r"(guide|escort|take|lead|accompany)\s+(him|her|[a-z]+)\b", clause)
    if guided and (guided.group(2) in ("him", "her") or person not in (None, "user")):
        return Task(GUIDE, person=person,
                    place=beacon if "back" not in clause else None)
    if re.match(r"tell me how many people\b", clause):
        return Task(COUNT_PEOPLE, person="user", room=_value(item, "room"))
    if re.match(r"tell me how many\b", clause):
        return Task(COUNT, things=_things(item, layout, clause), person="user",
                    place=_value(item, "placement"))
    if re.match(r"tell me the (name|gender|pose) of the person\b", clause):
        return Task(TELL_ABOUT, person="user", place=_value(item, "beacon"),
                    room=_value(item, "room") if " in the " in clause else None)
    if re.match(r"tell me (what's|which are)\b", clause):
        return Task(PICK_OUT, things=_things(item, layout, clause), person="user",
                    place=_value(item, "placement"))
    if re.match(rf"{SPEAKERS}\b", clause) and not re.match(r"tell me\b", clause):
        return _speech(item, clause, person, before)
    if re.match(r"(find|locate|look for)\b", clause):
        room = _value(item, "room")
        if re.search(rf"{PEOPLE_WORDS}|\bperson\b", clause) or (person and person != "user"):
            return Task(FIND_PERSON, person=person if person != "user" else None, room=room,
                        place=None if room else _last_place(before))
        return Task(FIND_OBJECT, things=_things(item, layout, clause), room=room,
                    place=None if room else _last_place(before))
    return _delivery(item, layout, clause, person)


def _speech(item: dict[str, Any], clause: str, person: str | None, before: list[Task]
            ) -> Task:
    """Answering or telling someone: named at a beacon, or the person just found."""
    intent = ANSWER if clause.startswith("answer") else SAY
    if " to " in clause:  # "answer a question to Mary at the desk / to the person … in R"
        return Task(intent, person=person, place=_value(item, "beacon"),
                    room=_value(item, "room") if " in the " in clause else None)
    found = next((t for t in reversed(before) if t.intent in (FIND_PERSON, MEET)), None)
    return Task(intent, person=found.person if found else None,
                place=found.place if found else None, room=found.room if found else None)


def _delivery(item: dict[str, Any], layout: Layout, clause: str, person: str | None
              ) -> Task | None:
    """Bring/give/deliver/put/take clauses; None for "take the X (from the P)" alone."""
    things = _things(item, layout, clause) or _things(item, layout, item["command"].lower())
    if re.match(r"(put|place)\b", clause) or (
            re.match(r"(bring|take)\b", clause) and _value(item, "placement", 2)
            and re.search(r"\bto the\b", clause)):
        return Task(PLACE, things=things, place=_value(item, "placement", 2))
    if re.match(r"(bring|give|deliver)\b", clause):
        if person == "user":
            return Task(TO_USER, things=things, person="user")
        return Task(TO_PERSON, things=things, person=person, place=_value(item, "beacon"))
    return None


def _named_place(item: dict[str, Any], clause: str) -> str | None:
    for kind in ("placement", "beacon", "room"):
        for entry in _wildcards(item, kind):
            if entry["in_command"] and f"the {entry['value'].lower()}" in clause:
                return ident(entry["value"])
    return None


def _last_place(before: Sequence[Task]) -> str | None:
    return next((t.place or t.room for t in reversed(before) if t.intent == GO), None)


# --- whether a plan does it -------------------------------------------------------------

NOT_JUDGED = frozenset({POUR})
SPEECH = ("tell", "answer", "say")


@dataclass(frozen=True)
class PlanView:
    """A plan as the judge reads it: the actions, and the state before each and at the end."""

    actions: tuple[str, ...]
    before: tuple[frozenset[str], ...]  # the state each action starts from
    final: frozenset[str]

    @classmethod
    def of(cls, actions: Sequence[str], states: Sequence[Sequence[str]],
           initial: Sequence[str]) -> PlanView:
        """From the actions, the state after each, and the initial state."""
        after = [frozenset(s) for s in states]
        return cls(tuple(actions), tuple([frozenset(initial), *after[:-1]]),
                   after[-1] if after else frozenset(initial))

    def steps(self, *names: str) -> list[tuple[int, list[str]]]:
        """(index, arguments) of the actions with one of these names."""
        found = []
        for index, action in enumerate(self.actions):
            name, arguments = split_action(action)
            if name in names:
                found.append((index, arguments))
        return found


def split_action(action: str) -> tuple[str, list[str]]:
    """``tell(user,how_many(x,on,f))`` → ("tell", ["user", "how_many(x,on,f)"])."""
    match = re.fullmatch(r"(\w+)(?:\((.*)\))?", action.strip())
    if not match:
        return action, []
    arguments, depth, current = [], 0, ""
    for char in match.group(2) or "":
        depth += (char == "(") - (char == ")")
        if char == "," and depth == 0:
            arguments.append(current)
            current = ""
        else:
            current += char
    return match.group(1), [*arguments, current] if current else arguments


def judge(task: Task, plan: PlanView, layout: Layout) -> str | None:
    """None when the plan does what `task` asks, else why not (for the failure list)."""
    check = _CHECKS.get(task.intent)
    return check(task, plan, layout) if check else None


def _where(thing: str, final: frozenset[str]) -> str:
    for fact in sorted(final):
        match = re.fullmatch(rf"holds\((on|in|at|with)\({thing},(\w+)\)\)", fact)
        if match:
            return f"{match.group(1)} {match.group(2)}"
    return "held by the robot" if f"holds(holding({thing}))" in final else "nowhere known"


def _delivered(task: Task, plan: PlanView, layout: Layout) -> str | None:
    things = task.things or tuple(layout.categories)
    # A person described, not named ("the person waving in the kitchen"): anyone but the user.
    people = {task.person} if task.person else None
    for fact in plan.final:
        match = re.fullmatch(r"holds\(with\((\w+),(\w+)\)\)", fact)
        if match and match.group(1) in things and (
                match.group(2) in people if people else match.group(2) != "user"):
            return None
    shown = things[0] if len(things) == 1 else "no fitting thing"
    ends = f"{shown} ends {_where(shown, plan.final)}" if len(things) == 1 else shown
    whom = task.person or "the person"
    return f"{ends}, not in {whom}'s hands (with({shown},{task.person or 'P'}))"


def _placed(task: Task, plan: PlanView, layout: Layout) -> str | None:
    if any(f"holds({r}({t},{task.place}))" in plan.final for t in task.things
           for r in ("on", "in")):
        return None
    shown = task.things[0] if task.things else "the object"
    return f"{shown} ends {_where(shown, plan.final)}, not on {task.place}"


def _looks_at(plan: PlanView, layout: Layout, place: str | None, room: str | None,
              until: int) -> bool:
    for index, arguments in plan.steps("look", "find"):
        if index < until and arguments and (
                arguments[0] == place or (room and layout.in_room(arguments[0], room))):
            return True
    return False


def _told_after_look(task: Task, plan: PlanView, layout: Layout) -> str | None:
    tells = [i for i, a in plan.steps("tell") if a and a[0] == "user"
             and (task.intent != COUNT or "how_many" in ",".join(a))]
    if not tells:
        return "no tell(user, …) step"
    where = task.place or task.room
    if not _looks_at(plan, layout, task.place, task.room, tells[-1]):
        return f"tells the user without a look at {where} first"
    return None


def _found(task: Task, plan: PlanView, layout: Layout) -> str | None:
    seen = [t for t in task.things if f"holds(seen({t}))" in plan.final]
    if not seen:
        return f"no seen(X) at the end for X in {', '.join(task.things[:4]) or '?'}"
    where = task.room or task.place
    if where is None or _looks_at(plan, layout, task.place, task.room, len(plan.actions)):
        return None
    for thing in seen:
        match = re.search(r"(on|in|at) (\w+)", _where(thing, plan.final))
        if match and layout.in_room(match.group(2), where):
            return None
    return f"{seen[0]} is seen, but not in {where}"


def _found_person(task: Task, plan: PlanView, layout: Layout) -> str | None:
    where = task.room or task.place
    if where and not _looks_at(plan, layout, task.place, task.room, len(plan.actions)):
        return f"no look at {where}"
    if task.person and f"holds(seen({task.person}))" not in plan.final:
        return f"{task.person} is not seen at the end"
    return None


def _spoke(task: Task, plan: PlanView, layout: Layout) -> str | None:
    names = ("answer",) if task.intent == ANSWER else ("tell", "say")
    spoken = [(i, a) for i, a in plan.steps(*names) if a and a[0] != "user"
              and (task.person is None or a[0] == task.person)]
    if not spoken:
        return f"no {names[0]}({task.person or 'the person'}, …) step"
    index = spoken[-1][0]
    state = plan.before[index]
    if task.place and not (f"holds(at(agent,{task.place}))" in state or any(
            a and a[0] == task.place for i, a in plan.steps("goto") if i < index)):
        return f"speaks without going to {task.place} first"
    if task.room and not (_agent_at(state, layout, None, task.room)
                          or _looks_at(plan, layout, None, task.room, index) or any(
            a and layout.in_room(a[0], task.room) for i, a in plan.steps("goto") if i < index)):
        return f"speaks without going to the {task.room} first"
    return None


def _agent_at(state: frozenset[str], layout: Layout, place: str | None, room: str | None
              ) -> bool:
    """Whether the robot is at `place`, or in `room` (at it or at a place in it)."""
    for fact in state:
        match = re.fullmatch(r"holds\(at\(agent,(\w+)\)\)", fact)
        if match and (match.group(1) == place or (room and layout.in_room(match.group(1), room))):
            return True
    return False


def _went(task: Task, plan: PlanView, layout: Layout) -> str | None:
    if _agent_at(plan.before[0] if plan.before else plan.final, layout, task.place, task.room):
        return None  # already there: nothing to do
    for _, arguments in plan.steps("goto"):
        if arguments and (arguments[0] == task.place
                          or (task.room and layout.in_room(arguments[0], task.room))):
            return None
    return f"no goto({task.place or task.room})"


def _met(task: Task, plan: PlanView, layout: Layout) -> str | None:
    if task.place and not any(a and a[0] == task.place for _, a in plan.steps("goto")):
        return f"never goes to {task.place} to meet {task.person}"
    return None


def _accompanied(task: Task, plan: PlanView, layout: Layout) -> str | None:
    names = ("follow", "accompany") if task.intent == FOLLOW else (
        "accompany", "guide", "escort", "lead", "take")
    steps = [a for _, a in plan.steps(*names) if a and a[0] == task.person]
    if not steps:
        return f"no {names[0]}({task.person}, …) step"
    goal = task.room or task.place
    if goal and not any(goal in a[1:] for a in steps) and (
            f"holds(at({task.person},{goal}))" not in plan.final):
        return f"{task.person} is not taken to {goal}"
    return None


_CHECKS = {TO_USER: _delivered, TO_PERSON: _delivered, PLACE: _placed,
           COUNT: _told_after_look, COUNT_PEOPLE: _told_after_look,
           PICK_OUT: _told_after_look, TELL_ABOUT: _told_after_look,
           FIND_OBJECT: _found, FIND_PERSON: _found_person, ANSWER: _spoke, SAY: _spoke,
           GO: _went, MEET: _met, FOLLOW: _accompanied, GUIDE: _accompanied}
