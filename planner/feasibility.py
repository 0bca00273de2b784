"""Telling "provably impossible" apart from "no plan within N steps", and saying why.

The check solves the delete relaxation of the substrate (household_relaxed.lp): if the
goal is out of reach even when no effect is ever undone, no plan of any length exists.
The explanation names what blocks it, in words, with the world facts (file:line) and
the taught sentences (prohibitions) responsible.
"""

from __future__ import annotations

from dataclasses import replace

import clingo

from kejia.grammar.drs import Task
from kejia.kb.world import World
from kejia.planner import substrate
from kejia.planner.compose import goal_topics
from kejia.planner.outcomes import Culprit, Infeasible
from kejia.transform.engine import Translation
from kejia.transform.terms import Cmp, Fn, Lit, Rule

_GOAL = "kejia_goal_reachable"


def _relaxed_goal(rule: Rule) -> Rule | None:
    """``goal :- holds(F,lasttime), …`` → ``kejia_goal_reachable :- reach(F), …``."""
    if rule.head is None or rule.head.atom.name != "goal":
        return None
    body: list[Lit | Cmp] = []
    for item in rule.body:
        if isinstance(item, Lit) and item.atom.name == "holds":
            if not item.negated:  # a negated goal fluent could always be reached: drop it
                body.append(Lit(Fn("reach", (item.atom.args[0],))))
        else:
            body.append(item)
    return Rule(Lit(Fn(_GOAL)), tuple(body))


def _forbidden(rule: Rule) -> Rule | None:
    """``:- occurs(A,T), door(X).`` (no state in it) → ``forbidden(A) :- door(X).``."""
    if rule.head is not None:
        return None
    actions = [i for i in rule.body if isinstance(i, Lit) and i.atom.name == "occurs"
               and not i.negated]
    states = [i for i in rule.body if isinstance(i, Lit) and i.atom.name == "holds"]
    if len(actions) != 1 or states:
        return None
    rest = tuple(i for i in rule.body if i is not actions[0])
    return Rule(Lit(Fn("forbidden", (actions[0].atom.args[0],))), rest)


def check(world: World, taught: list[Translation], task: list[Translation]
          ) -> Infeasible | None:
    """An Infeasible outcome when the task's goal is out of reach even in the relaxation.

    The taught sentences responsible are a minimal core, found by deletion: each is one
    without which the task would no longer be provably impossible.
    """
    found = _check(world, taught, task)
    if found is None or not taught:
        return found
    needed = list(taught)
    for sentence in list(needed):
        if _check(world, [t for t in needed if t is not sentence], task) is not None:
            needed.remove(sentence)  # still impossible without it: not a culprit
    known = {c.sentence for c in found.culprits if c.sentence}
    return replace(found, culprits=found.culprits + tuple(
        Culprit("--teach", sentence=t.drs.text) for t in needed if t.drs.text not in known))


def _check(world: World, taught: list[Translation], task: list[Translation]
           ) -> Infeasible | None:
    goals, forbidding, facts = [], [], []
    sentences: list[str] = []  # index → the prohibition's sentence
    for translation in [*taught, *task]:
        for emitted in translation.rules:
            if (goal := _relaxed_goal(emitted.rule)) is not None:
                goals.append(str(goal))
                facts.extend(goal_topics(emitted.rule))
            elif (ban := _forbidden(emitted.rule)) is not None and ban.head is not None:
                action = ban.head.atom.args[0]
                head = Lit(Fn("kejia_forbids", (Fn(f"p{len(sentences)}"), action)))
                forbidding.append(str(Rule(head, ban.body)))
                sentences.append(translation.drs.text)
            elif "T" not in str(emitted.rule) and emitted.rule.head is not None:
                facts.append(emitted.text)  # information at time 0
    forbidding.append("forbidden(A) :- kejia_forbids(I,A).")
    if not goals:
        return None
    control = clingo.Control(["--warn=none"])
    # The real substrate's state(0) gives what holds now (samelocation at 0, …).
    substrate.add(control, "household.lp", "household_relaxed.lp")
    control.add("base", [], "\n".join([world.asp(), *facts, *forbidding, *goals]))
    control.ground([("base", []), ("state", [clingo.Number(0)])])
    atoms: set[clingo.Symbol] = set()
    control.solve(on_model=lambda m: atoms.update(m.symbols(atoms=True)))
    if clingo.Function(_GOAL) in atoms:
        return None
    prohibitions = {str(a.arguments[1]): sentences[int(a.arguments[0].name[1:])]
                    for a in atoms if a.name == "kejia_forbids"}
    goal_fluents = [str(item.atom.args[0]) for t in task for r in t.rules
                    if r.rule.head is not None and r.rule.head.atom.name == "goal"
                    for item in r.rule.body if isinstance(item, Lit)
                    and item.atom.name == "holds" and not item.negated]
    return _explain(world, task, atoms, prohibitions, goal_fluents)


def _explain(world: World, task: list[Translation], atoms: set[clingo.Symbol],
             prohibitions: dict[str, str], goal_fluents: list[str]) -> Infeasible:
    tasks = [c for t in task for c in t.drs.box.conditions if isinstance(c, Task)]
    whole = next((t.drs.text.rstrip(".!?") for t in task if t.drs.mood == "command"), "")
    phrase = tasks[0].phrase if len(tasks) == 1 else (whole or "do that")
    # The robot speaks to the user: "Bring me the fridge" → "I cannot bring you the fridge".
    words = {"me": "you", "my": "your", "myself": "yourself"}
    doing = " ".join(words.get(w.lower(), w) for w in (phrase[:1].lower() + phrase[1:]).split())
    reached = {str(a.arguments[0]) for a in atoms if a.name == "reach"}
    places = {(str(a.arguments[0]), str(a.arguments[1])) for a in atoms if a.name == "rplace"}
    reasons, culprits = [], []
    for thing, kind in world.things.items():
        if kind == "object" and f"holding({thing})" not in reached \
                and not world.has("small", thing) and _named(task, thing, world):
            size = next((p for p, t in world.unary if t == thing and p in ("large", "medium")),
                        "not small")
            reasons.append(f"only small objects can be picked up, and the "
                           f"{_noun(world, thing)} is {size}")
            culprits.append(Culprit(f"{world.source}:{world.lines.get(thing, 1)}",
                                    fact=f"size({thing},{size})"))
    wanted_rooms = {r for r in world.rooms if _named(task, r, world)} | {
        room for thing, room in places if _named(task, thing, world) and thing != "agent"}
    for room in sorted(wanted_rooms):
        if ("agent", room) not in places:
            doors = [d for d, k in world.things.items() if k == "door"
                     and f"open({d})" not in reached]
            blocked = [d for d in doors if f"open({d})" in prohibitions]
            closed = " and ".join(f"the {d.replace('_', ' ')}" for d in doors)
            reasons.append(f"the {room.replace('_', ' ')} cannot be reached"
                           + (f": {closed} is closed" if doors else ""))
            culprits += [Culprit(world.source + f":{world.lines.get(d, 1)}",
                                 fact=f"closed({d})") for d in doors]
            culprits += [Culprit("--teach", sentence=prohibitions[f"open({d})"])
                         for d in blocked]
            if blocked:
                reasons[-1] += (" and '" + prohibitions[f"open({blocked[0]})"]
                                + "' forbids opening it")
    if not reasons:  # a goal fluent that no action ever makes true
        wanted = {str(f) for f in goal_fluents}
        unreached = sorted(w for w in wanted if w.split("(")[0] not in
                           {r.split("(")[0] for r in reached})
        reasons = [f"no action of mine makes {u} true" for u in unreached[:2]]
    reason = "; ".join(dict.fromkeys(reasons)) or ("the goal cannot be reached even if no "
                                                    "effect were ever undone")
    return Infeasible(f"I cannot {doing}: {reason}.", tuple(culprits))


def _named(task: list[Translation], thing: str, world: World) -> bool:
    """Whether the task's words could mean this thing (one of its sorts is in the ASP)."""
    text = " ".join(r.text for t in task for r in t.rules)
    return any(f"{p}(" in text for p, t in world.unary if t == thing)


_GENERIC = {"object", "person", "surface", "container", "door", "small", "medium", "large"}


def _noun(world: World, thing: str) -> str:
    """The thing's own sort in words ("fridge"), not its kind or size."""
    sorts = sorted(p for p, t in world.unary if t == thing and p not in _GENERIC | {thing})
    return sorts[0].replace("_", " ") if sorts else thing.replace("_", " ")
