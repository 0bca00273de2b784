"""Telling "provably impossible" apart from "no plan within N steps", and saying why.

The check solves the delete relaxation of the substrate (its declared relaxed model,
which defines ``reach/1``): if the goal is out of reach even when no effect is ever
undone, no plan of any length exists. The explanation names what blocks it, in the
substrate's words, with the world facts (file:line) and the taught sentences
(prohibitions) responsible. A substrate without a relaxed model proves nothing.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import clingo

from kejia.grammar.drs import Task
from kejia.kb.predicates import Forbids, Reach, instances
from kejia.kb.world import World
from kejia.planner.compose import PLANNING, goal_topics
from kejia.planner.incremental import IncrementalPlanner
from kejia.planner.outcomes import Culprit, Infeasible
from kejia.planner.solving import Limits, OutOfTime, Solver, world_text
from kejia.planner.substrate import Substrate, TooLarge, Unreachable, default_substrate
from kejia.transform.engine import Translation
from kejia.transform.terms import Cmp, Fn, Lit, Rule, Term, variables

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


def _relaxed_effect(rule: Rule) -> Rule | None:
    """A taught rule that makes a fluent hold, relaxed: ``reach(F) :- …``, or None.

    [minimal edit, flagged: actions12] What taught action descriptions make true
    (``holds(heating(X),T) :- occurs(push(Y),T), holds(closed(Z),T-1), …``) is reachable
    when each fluent it reads is, and its action is one the substrate offers (action/1):
    negated literals, ends/2 and time/1 are left out, which only adds reach (sound).
    """
    head = rule.head
    if head is None or head.negated or head.atom.name != "holds" or len(head.atom.args) != 2:
        return None
    body: list[Lit | Cmp] = []
    for item in rule.body:
        if isinstance(item, Lit) and item.negated:
            continue
        if isinstance(item, Lit) and item.atom.name == "holds":
            body.append(Lit(Fn("reach", (item.atom.args[0],))))
        elif isinstance(item, Lit) and item.atom.name == "occurs":
            body.append(Lit(Fn("action", (item.atom.args[0],))))
        elif isinstance(item, Lit) and item.atom.name in ("ends", "time"):
            continue
        elif isinstance(item, Lit | Cmp) and "T" not in variables(item):
            body.append(item)
        else:
            return None
    return Rule(Lit(Fn("reach", (head.atom.args[0],))), tuple(body))


def _forbidden(rule: Rule) -> Rule | None:
    """``:- occurs(A,T), door(X).`` (no state in it) → ``forbidden(A) :- door(X).``.

    A thing the sentence does not restrict ("Do not open anything.": ``:- occurs(open(X),T).``)
    ranges over the actions the substrate offers (``forbidden(open(X)) :- action(open(X)).``),
    so that the rule is safe.
    """
    if rule.head is not None:
        return None
    actions = [i for i in rule.body if isinstance(i, Lit) and i.atom.name == "occurs"
               and not i.negated]
    states = [i for i in rule.body if isinstance(i, Lit) and i.atom.name == "holds"]
    if len(actions) != 1 or states:
        return None
    rest = tuple(i for i in rule.body if i is not actions[0])
    action = actions[0].atom.args[0]
    bound = {name for item in rest if isinstance(item, Lit) and not item.negated
             for name in variables(item)}
    offered = (Lit(Fn("action", (action,))),) if set(variables(action)) - bound else ()
    return Rule(Lit(Fn("forbidden", (action,))), (*rest, *offered))


def check(world: World, taught: list[Translation], task: list[Translation],
          substrate: Substrate | None = None, limits: Limits | None = None,
          culprits: bool = True) -> Infeasible | None:
    """An Infeasible outcome when the task's goal is out of reach even in the relaxation.

    The taught sentences responsible are a minimal core, found by deletion: each is one
    without which the task would no longer be provably impossible (not looked for
    without `culprits`: "Why?" says only the reason of a task without a sentence).
    """
    model = _Relaxed(world, substrate or default_substrate(), limits or Limits.none())
    found = model.check(taught, task)
    if found is None or not taught or not culprits:
        return found
    needed = list(taught)
    for sentence in list(needed):
        if model.check([t for t in needed if t is not sentence], task) is not None:
            needed.remove(sentence)  # still impossible without it: not a culprit
    known = {c.sentence for c in found.culprits if c.sentence}
    return replace(found, culprits=found.culprits + tuple(
        Culprit("--teach", sentence=t.drs.text) for t in needed if t.drs.text not in known))


def check_planned(planner: IncrementalPlanner, world: World, taught: list[Translation],
                  task: list[Translation], relaxed: Relaxed | None,
                  limits: Limits | None = None) -> Infeasible | None:
    """`check`, first read from a planner that holds the relaxed model (`relaxed`'s rules).

    The relaxed model is deterministic, so grounding decides it: a reachable goal is a
    fact there, with no solve and no second program. Otherwise (impossible, or not
    decided by grounding) `check` proves it and explains it on its own.
    """
    if relaxed is None or planner.substrate.relaxed is None:
        return None
    if planner.fact(clingo.Function(_GOAL)):
        return None
    return check(world, taught, task, planner.substrate, limits)


@dataclass(frozen=True)
class _Relaxed:
    """The relaxed model of one substrate over one world, solved per set of sentences."""

    world: World
    substrate: Substrate
    limits: Limits

    def check(self, taught: list[Translation], task: list[Translation]
              ) -> Infeasible | None:
        """An Infeasible outcome when the goal is out of reach even here."""
        if self.substrate.relaxed is None:
            return None
        relaxed = relaxed_rules(taught, task, self.substrate)
        if relaxed is None:
            return None
        try:
            atoms = self._solve(relaxed.rules)
        except OutOfTime:
            return None  # nothing proven: the planner says what it finds in the time left
        return relaxed.judge(self.world, task, atoms)

    def _solve(self, rules: list[str]) -> set[clingo.Symbol]:
        solver = Solver(self.limits)
        # The real substrate's state(0) gives what holds now (samelocation at 0, …).
        solver.add_substrate(self.substrate, relaxed=True)
        world = world_text(self.world, self.substrate, rules)
        solver.add("base", [], "\n".join([world, *rules, PLANNING]))
        # Read back only what the proof and its explanation use: far fewer atoms to copy.
        solver.add("base", [], "".join(f"#show {signature}." for signature in
                                       shown(self.substrate)))
        solver.ground([("base", []), ("state", [clingo.Number(0)])])
        return solver.atoms(shown=True)


def shown(substrate: Substrate) -> list[str]:
    """The signatures the proof and its explanation read."""
    signatures = [f"{_GOAL}/0", f"{Reach.meta.name}/1", f"{Forbids.meta.name}/2"]
    if substrate.unreachable is not None:
        signatures.append(f"{substrate.unreachable.place}/2")
    return signatures


@dataclass(frozen=True)
class Relaxed:
    """The rules of a task's relaxed goal (over the relaxed model), and how to read them."""

    substrate: Substrate
    rules: list[str]
    sentences: list[str]  # index → the prohibition's sentence

    def judge(self, world: World, task: list[Translation], atoms: set[clingo.Symbol]
              ) -> Infeasible | None:
        """None when the goal is reached in `atoms`, else why it is out of reach."""
        if clingo.Function(_GOAL) in atoms:
            return None
        prohibitions = {str(a.action): self.sentences[int(a.sentence[1:])]
                        for a in instances(Forbids, atoms)}
        goal_fluents = {str(item.atom.args[0]): _in_words(item.atom.args[0], r.rule, world,
                                                          self.substrate)
                        for t in task for r in t.rules
                        if r.rule.head is not None and r.rule.head.atom.name == "goal"
                        for item in r.rule.body if isinstance(item, Lit)
                        and item.atom.name == "holds" and not item.negated}
        return _Explanation(world, self.substrate, task, atoms, prohibitions
                            ).infeasibility(goal_fluents)


def relaxed_rules(taught: list[Translation], task: list[Translation],
                  substrate: Substrate) -> Relaxed | None:
    """The relaxed goal, the prohibitions and the facts of now; None without a goal."""
    goals, forbidding, facts = [], [], []
    sentences: list[str] = []
    for translation in [*taught, *task]:
        for emitted in translation.rules:
            if (goal := _relaxed_goal(emitted.rule)) is not None:
                goals.append(str(goal))
                facts.extend(goal_topics(emitted.rule, substrate))
            elif (ban := _forbidden(emitted.rule)) is not None and ban.head is not None:
                action = ban.head.atom.args[0]
                head = Lit(Fn("kejia_forbids", (Fn(f"p{len(sentences)}"), action)))
                forbidding.append(str(Rule(head, ban.body)))
                sentences.append(translation.drs.text)
            elif "T" not in str(emitted.rule) and emitted.rule.head is not None:
                facts.append(emitted.text)  # information at time 0
            elif (effect := _relaxed_effect(emitted.rule)) is not None:
                facts.append(str(effect))  # what taught rules make true (actions12)
    forbidding.append("forbidden(A) :- kejia_forbids(I,A).")
    if not goals:
        return None
    return Relaxed(substrate, [*facts, *forbidding, *goals], sentences)


@dataclass
class _Explanation:
    """Why a goal is out of reach, in the substrate's words."""

    world: World
    substrate: Substrate
    task: list[Translation]
    atoms: set[clingo.Symbol]
    prohibitions: dict[str, str]
    reasons: list[str] = field(default_factory=list)
    parts: list[tuple[tuple[str, tuple[str, ...]], ...]] = field(default_factory=list)
    culprits: list[Culprit] = field(default_factory=list)

    def infeasibility(self, goal_fluents: dict[str, tuple[str, str]]) -> Infeasible:
        """The whole explanation: "I cannot …: reason; reason."."""
        reached = {str(r.fluent) for r in instances(Reach, self.atoms)}
        if self.substrate.too_large is not None:
            self._too_large(self.substrate.too_large, reached)
        if self.substrate.unreachable is not None:
            self._unreachable(self.substrate.unreachable, reached)
        said = dict.fromkeys(zip(self.reasons, self.parts, strict=True))  # a reason, its data
        reasons, parts = [r for r, _ in said], tuple(p for _, p in said)
        substrate_reasons = tuple(reasons)
        unmade: tuple[tuple[str, str], ...] = ()
        if not reasons:  # a goal fluent that no action ever makes true
            unreached = sorted(w for w in goal_fluents if w.split("(")[0] not in
                               {r.split("(")[0] for r in reached})
            unmade = tuple(dict.fromkeys(goal_fluents[u] for u in unreached[:2]))
            reasons = [_unmade_said(pair) for pair in unmade]
        reason = "; ".join(reasons) or ("the goal cannot be reached even if "
                                        "no effect were ever undone")
        doing = _doing(self.task)
        return Infeasible(f"I cannot {doing}: {reason}.", tuple(self.culprits), doing=doing,
                          unmade=unmade, substrate_reasons=substrate_reasons,
                          substrate_parts=parts)

    def _line(self, thing: str) -> str:
        return f"{self.world.source}:{self.world.lines.get(thing, 1)}"

    def _too_large(self, words: TooLarge, reached: set[str]) -> None:
        world = self.world
        for thing, kind in world.things.items():
            if kind == words.kind and f"{words.fluent}({thing})" not in reached \
                    and not world.has(words.allowed, thing) and _named(self.task, thing, world):
                size = next((p for p, t in world.unary if t == thing and p in words.sizes),
                            words.otherwise)
                noun = _noun(world, thing, words.generic)
                self.reasons.append(words.says.format(thing=noun, size=size))
                self.parts.append((("too_large", (noun, size)),))
                self.culprits.append(Culprit(self._line(thing), fact=f"size({thing},{size})"))

    def _unreachable(self, words: Unreachable, reached: set[str]) -> None:
        world, task = self.world, self.task
        places = {(str(a.arguments[0]), str(a.arguments[1])) for a in self.atoms
                  if a.name == words.place and len(a.arguments) == 2}
        wanted_rooms = {r for r in world.rooms if _named(task, r, world)} | {
            room for thing, room in places if _named(task, thing, world) and thing != words.agent}
        opener = self.substrate.action(words.opener)
        for room in sorted(wanted_rooms):
            if (words.agent, room) in places:
                continue
            doors = [d for d, k in world.things.items() if k == words.door
                     and f"{words.opened}({d})" not in reached]
            blocked = [d for d in doors if f"{words.opener}({d})" in self.prohibitions]
            closed = " and ".join(f"the {d.replace('_', ' ')}" for d in doors)
            self.reasons.append(words.says.format(room=room.replace("_", " "))
                                + (words.closed.format(doors=closed) if doors else ""))
            parts = [("unreachable", (room,))] + ([("closed", tuple(doors))] if doors else [])
            self.culprits += [Culprit(self._line(d), fact=f"closed({d})") for d in doors]
            self.culprits += [Culprit("--teach", sentence=self.prohibitions[
                f"{words.opener}({d})"]) for d in blocked]
            if blocked and opener is not None:
                self.reasons[-1] += (" and '" + self.prohibitions[f"{words.opener}({blocked[0]})"]
                                     + f"' forbids {opener.doing}")
                parts.append(("forbids", (self.prohibitions[f"{words.opener}({blocked[0]})"],
                                          opener.doing)))
            self.parts.append(tuple(parts))


def _unmade_said(pair: tuple[str, str]) -> str:
    """The English reason of the plan JSON: "no action of mine makes the milk hot".

    The dialogue says it from its templates (``infeasible_unmade``), in its language.
    """
    thing, state = pair
    made = f"the {thing} {state}" if thing else f"{state} true"
    return f"no action of mine makes {made}"


def _in_words(fluent: Term, rule: Rule, world: World, substrate: Substrate
              ) -> tuple[str, str]:
    """What a goal fluent says, for "no action of mine makes …": ("milk", "hot").

    A fluent of one thing is its state (the fluent's name, read as an adjective) of the
    thing: a constant by its own sort in the world, a variable by the sort the goal gives
    it (``milk(X)``); else the fluent as a term with no thing, ("", "hot(X)").
    """
    if not isinstance(fluent, Fn) or len(fluent.args) != 1:
        return "", str(fluent)
    thing = str(fluent.args[0])
    generic = substrate.too_large.generic if substrate.too_large is not None else ()
    if thing in world.things:
        noun = _noun(world, thing, generic)
    else:
        sorts = [item.atom.name for item in rule.body if isinstance(item, Lit)
                 and not item.negated and item.atom.name != "holds"
                 and [str(a) for a in item.atom.args] == [thing]
                 and item.atom.name not in generic]
        if not sorts:
            return "", str(fluent)
        # a world's id said as a word ("the bread1") is a sort of its own: its sort then
        noun = _noun(world, sorts[0], generic) if sorts[0] in world.things \
            else sorts[0].replace("_", " ")
    return noun, fluent.name.replace("_", " ")


def _doing(task: list[Translation]) -> str:
    """The task in the robot's words: "Bring me the fridge" → "bring you the fridge"."""
    tasks = [c for t in task for c in t.drs.box.conditions if isinstance(c, Task)]
    whole = next((t.drs.text.rstrip(".!?") for t in task if t.drs.mood == "command"), "")
    phrase = tasks[0].phrase if len(tasks) == 1 else (whole or "do that")
    words = {"me": "you", "my": "your", "myself": "yourself"}
    return " ".join(words.get(w.lower(), w) for w in (phrase[:1].lower() + phrase[1:]).split())


def _named(task: list[Translation], thing: str, world: World) -> bool:
    """Whether the task's words could mean this thing (one of its sorts is in the ASP)."""
    text = " ".join(r.text for t in task for r in t.rules)
    return any(f"{p}(" in text for p, t in world.unary if t == thing)


def _noun(world: World, thing: str, generic: tuple[str, ...]) -> str:
    """The thing's own sort in words ("fridge"), not its kind or size."""
    sorts = sorted(p for p, t in world.unary if t == thing and p not in {*generic, thing})
    return sorts[0].replace("_", " ") if sorts else thing.replace("_", " ")
