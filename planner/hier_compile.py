"""Macros compiled into macro-level actions over the substrate's own fluents.

A method of a task becomes, in the macro-level program (planner/hierarchical.py):

- ``base``: ``action(fetch(O,P)) :- …`` where the static part of `where` holds (holds(F)
  read as the relaxed model's ``reach(F)`` when a parameter needs it), so the
  substrate's own choice rule offers the macro beside the primitives;
- ``step(t)``: ``kejia_app(k, fetch(O,P), kejia_b(X,…), t)`` where `where` and `pre`
  hold in the state before (t-1); one applicable method is used (``kejia_use``) when
  the macro occurs; its effects hold at t and its deletes end at t (``ends(F,t)``: the
  substrate's inertia stops there);
- the cost, minimised: one per subtask, less each ``goto`` to where the robot already is
  (the number of primitive steps the macro substitutes to in its state).

Every item was checked when the file was loaded (planner/macros.py); the text is added
through the Solver, which parses it.
"""

from __future__ import annotations

import functools
import re
from collections.abc import Mapping
from dataclasses import dataclass, replace

from clingo import ast

from kejia.planner.compose import goal_topics
from kejia.planner.hier_routes import DOOR, ROUTE
from kejia.planner.macros import Macros, Method, Routes, Task, variables
from kejia.planner.substrate import GoalNeed, Substrate
from kejia.transform.engine import Translation

# The schema's one primitive with a meaning of its own: a goto to where the robot stands
# is dropped, and the robot is where it went (MACROS_SCHEMA.md).
MOVE = "goto"
AGENT_AT = "at(agent,{})"
AGENT_PREFIX = AGENT_AT.partition("{")[0]  # "at(agent,": where the robot is
NOOP = "kejia_noop"
COST = 10  # the priority of the macro level's cost, above the substrate's preferences


@dataclass(frozen=True)
class Compiled:
    """The macro level's program text, by part."""

    base: str
    step: str
    relaxed: bool  # an offer reads the relaxed model (reach/1)
    primitives: bool = True  # primitive actions beside the macros


@functools.cache
def projected(method: Method) -> frozenset[str]:
    """Helpers read from one holds(F) of `where` for a delete only (the robot's spot A).

    They are left out of the macro's bindings: every fluent matching that holds(F) in the
    state before is deleted. A macro instance is then one ground atom per state whatever
    the robot's spot, not one per spot it could stand at (24 in an 8-room home), which is
    most of the macro level's grounding.
    """
    used = " ".join([*method.pre, *method.subtasks, *method.effects])
    found = set()
    for helper in method.helpers:
        readers = [w for w in method.where if helper in variables(w)]
        if len(readers) == 1 and _name(readers[0]) == "holds" \
                and helper not in variables(used) \
                and any(helper in variables(d) for d in method.deletes):
            found.add(helper)
    return frozenset(found)


@functools.cache
def bound_helpers(method: Method) -> tuple[str, ...]:
    """The helpers a macro-level atom binds (in order): all but the projected ones.

    Cached per method: each macro step of each plan the macro level found reads them.
    """
    hidden = projected(method)
    return tuple(h for h in method.helpers if h not in hidden)


def _bindings(method: Method) -> str:
    kept = bound_helpers(method)
    return f"kejia_b({','.join(kept)})" if kept else "kejia_b"


@functools.cache
def state_predicates(substrate: Substrate) -> frozenset[str]:
    """Predicates the substrate defines in ``state(t)`` with t last (open_to, spot, …)."""
    found, part = set(), "base"
    for statement in substrate.statements():
        if statement.ast_type == ast.ASTType.Program:
            part = statement.name
        elif part == "state" and statement.ast_type == ast.ASTType.Rule \
                and statement.head.ast_type == ast.ASTType.Literal:
            atom = statement.head.atom
            if atom.ast_type == ast.ASTType.SymbolicAtom:
                symbol = atom.symbol
                arguments = getattr(symbol, "arguments", [])
                if arguments and str(arguments[-1]) == "t":
                    found.add(symbol.name)
    return frozenset(found - {"holds"})


def _name(literal: str) -> str:
    """The predicate of a literal ("" for a comparison such as N >= 2)."""
    found = re.match(r"\s*(?:not\s+)?([a-z_][A-Za-z0-9_]*)\s*(?:\(|$)", literal)
    return found.group(1) if found is not None else ""


def _timed(literal: str, states: frozenset[str], when: str = "t-1") -> str:
    """A `where` literal in the state `when`: holds(F) → holds(F,t-1), open_to(R) → …."""
    name = _name(literal)
    if name == "holds" or name in states:
        return re.sub(r"\)\s*$", f",{when})", literal)
    return literal


def _anonymous(literal: str, hidden: frozenset[str]) -> str:
    """`literal` with the variables in `hidden` written as `_` (outside quotes)."""
    if not hidden:
        return literal
    parts = re.split(r'("[^"]*")', literal)
    return "".join(part if part.startswith('"') else
                   re.sub(r"\b[A-Z][A-Za-z0-9_']*",
                          lambda m: "_" if m.group(0) in hidden else m.group(0), part)
                   for part in parts)


def _static(literal: str, states: frozenset[str]) -> bool:
    return _name(literal) not in states and _name(literal) != "holds"


def _pre(item: str) -> str:
    return f"not holds({item[4:].strip()},t-1)" if item.startswith("not ") \
        else f"holds({item},t-1)"


def offer(task: Task, method: Method, states: frozenset[str], relaxed: bool) -> str:
    """``action(task(params)) :- static where.`` (reach(F) for holds(F) where needed)."""
    static = [w for w in method.where if _static(w, states)]
    bound = set().union(*(variables(w) for w in static if not w.startswith("not ")
                          and not re.search(r"[<>=!]", w))) if static else set()
    if not set(task.parameters) <= bound and relaxed:
        static += [re.sub(r"^holds\((.*)\)$", r"reach(\1)", w) for w in method.where
                   if _name(w) == "holds"]
        bound |= set().union(*(variables(w) for w in method.where if _name(w) == "holds"))
    body = [w for w in static if variables(w) <= bound]
    return f"action({task.call()}) :- {', '.join(body)}." if body else f"action({task.call()})."


def _joined(task: Task, method: Method, number: int, states: frozenset[str]
            ) -> tuple[str, str] | tuple[()]:
    """The static part of `where` joined once, in base: its literal and its rule.

    ``kejia_s(k,V…) :- action(task(…)), static where.``: the variables its positive
    static literals bind, as one relation of facts after base. Put first in the step
    rule, it binds them all at once, so the grounder never enumerates the values of one
    variable before the static literals that determine it are joined (a learned trip
    over a PDDL export's routes reads 16 doors, each a function of its route; read one
    by one from `holds(door_open(D),t-1)`, they took minutes to ground). Its atoms are
    facts, gone from the ground step rules.
    """
    static = [w for w in method.where if _static(w, states)]
    positive = [w for w in static if not w.startswith("not ") and not re.search(r"[<>=!]", w)]
    bound = sorted(set().union(*(variables(w) for w in positive))) if positive else []
    if len(bound) < 2:
        return ()
    if any(not variables(w) <= set(bound) for w in static):
        return ()  # a static literal reads what only a state binds: all stay in the step
    body = static
    head = f"kejia_s({number},{','.join(bound)})"
    return head, f"{head} :- action({task.call()}), {', '.join(body)}."


def _checked(literal: str, joined: tuple[str, str] | tuple[()]) -> str:
    """A state literal whose variables the static join binds, as a check (``not not``).

    A check binds nothing, so the grounder looks it up once the join has bound its
    variables; as a plain literal it may be the first to bind them (16 door variables
    of a learned trip over a PDDL export's routes, each enumerated over every open door:
    minutes of grounding a step).
    """
    if not joined or literal.startswith("not ") or not literal.startswith("holds(") \
            or not variables(literal) <= variables(joined[0]):
        return literal
    return f"not not {literal}"


def _cost(task: Task, method: Method, number: int) -> list[str]:
    """The minimize elements of a method: a step per subtask, but no goto to here."""
    use = f"kejia_use({number},{task.call()},{_bindings(method)},t)"
    elements, last = [], None
    for i, subtask in enumerate(method.subtasks, 1):
        condition = use
        target = re.fullmatch(rf"{MOVE}\((.*)\)", subtask)
        if target is not None:
            spot = target.group(1)
            condition += (f", not holds({AGENT_AT.format(spot)},t-1)" if last is None
                          else f", {spot} != {last}")
            last = spot
        elements.append(f"1@{COST},t,{i} : {condition}")
    return elements


def route_rules(task: Task, method: Method, number: int, routes: Routes) -> list[str]:
    """The trips between rooms the gotos of a used method make (hier_routes).

    ``kejia_goes(RP,RX,t)``: a goto of the macro used at t goes from a spot in room RP
    to one in room RX (the first from where the robot stands). Which doors such a trip
    opens is one rule for all macros (route_doors), so the doors are grounded per pair
    of rooms, not per macro instance and spot.
    """
    use = f"kejia_use({number},{task.call()},{_bindings(method)},t)"
    rules: list[str] = []
    previous: str | None = None
    for subtask in method.subtasks:
        target = re.fullmatch(rf"{MOVE}\((.*)\)", subtask)
        if target is None:
            continue
        spot = target.group(1)
        start = "kejia_in(KejiaRP,t)" if previous is None \
            else f"{routes.room_of}({previous},KejiaRP)"
        rules.append(f"kejia_goes(KejiaRP,KejiaRX,t) :- {use}, {start}, "
                     f"{routes.room_of}({spot},KejiaRX), KejiaRP != KejiaRX.")
        previous = spot
    return rules


def route_doors(routes: Routes) -> list[str]:
    """``kejia_door(N,D,F,RP,t)``: a trip from room RP at t opens D, from room F.

    D is the N-th closed door (at time 0) on the route, still closed before the step;
    the robot goes into F to open it unless it is there already (the first door from
    RP). The door is open after the step.
    """
    return [f"kejia_in(R,t) :- holds({AGENT_AT.format('A')},t-1), {routes.room_of}(A,R).",
            f"{DOOR}(N,D,F,RP,t) :- kejia_goes(RP,RX,t), {ROUTE}(RP,RX,N,D,F), "
            f"not holds({routes.open}(D),t-1).",
            f"holds({routes.open}(D),t) :- {DOOR}(_,D,_,_,t)."]


def _heuristics(macros: Macros, latest: int) -> list[str]:
    """The macro level's decisions (clasp's Domain heuristic): macros first.

    A macro that achieves more of what the goal wants (its `where`'s `wanted` literals)
    is tried first: carrying two in one trip before fetching one (gripper, 12 balls: 35
    steps, the optimum, instead of 37 with two fetched alone). A macro that achieves
    nothing the goal wants (a learned ``pick, move``) is not preferred over a primitive.
    With primitives beside the macros, the steps are decided in time order too (the
    level falls with t): a primitive between two macros (a learned gripper's move back)
    fits only the state the macro before it left, which is built from the start. Both
    matter on PDDL gripper with learned macros (12 balls: more than 2,400 conflicts
    before a first plan, against 300 for the optimum). Macros alone, each a whole trip
    from wherever the robot stands, are not time-ordered: the household's plans found
    within the budget are as short or shorter so (16 rooms, 16 things, 2 hands: 65
    steps, against 68 time-ordered).
    """
    ordered = macros.primitives != ()
    span = 1 + max([_wanting(m) for task in macros.tasks for m in task.methods] or [0])
    time = f"{span}*({latest + 1}-t)" if ordered else "0"
    found = [f"#heuristic occurs(A,t) : action(A). [{time},level]"] if ordered else []
    for task in macros.tasks:
        level = max(_wanting(m) for m in task.methods)
        if level:
            found.append(f"#heuristic occurs({task.call()},t) : kejia_macro({task.call()}). "
                         f"[{time}+{level},true]")
    return found


def _wanting(method: Method) -> int:
    return sum(_name(w) == "wanted" for w in method.where)


def compile_macros(macros: Macros, substrate: Substrate, latest: int = 120) -> Compiled:
    """The macro level's rules for every method of every task (`latest`: the last step)."""
    states = state_predicates(substrate)
    relaxed = substrate.relaxed is not None
    base = [f"action({NOOP}).", f"kejia_macro({NOOP})."]
    if macros.primitives is not None:  # the primitives the macro level plans with
        for name, arity in macros.primitives:
            term = f"{name}({','.join(f'X{i}' for i in range(1, arity + 1))})" if arity else name
            base.append(f"kejia_primitive({term}) :- action({term}).")
    else:
        base.append("kejia_primitive(A) :- action(A), not kejia_macro(A).")
    # The macro level's own choice of one action a step (the substrate's is left out,
    # hier_check.flat_model's `given`): only macros and the listed primitives, so the
    # other primitives' preconditions and effects are not grounded at every step.
    step = [f":- occurs({NOOP},t-1), not occurs({NOOP},t), t > 1.",
            "1 { occurs(A,t) : kejia_macro(A) ; occurs(A,t) : kejia_primitive(A) } 1.",
            "1 { kejia_use(K,M,B,t) : kejia_app(K,M,B,t) } 1 :- occurs(M,t), kejia_macro(M), "
            f"M != {NOOP}."]
    costs = [f"1@{COST},t,0 : occurs(A,t), action(A), not kejia_macro(A)"]
    number = 0
    for task in macros.tasks:
        base.append(f"kejia_macro({task.call()}) :- action({task.call()}).")
        for method in task.methods:
            number += 1
            base.append(offer(task, method, states, relaxed))
            # a projected helper is read in one `where` literal only (the robot's spot
            # A): there `_`, so one instance is grounded for any A, not one per spot
            hidden = projected(method)
            # without routes (a PDDL view's learned trips read their doors themselves):
            # the static part joined once; with them, as written (the household's own
            # macros ground and search faster so: 47 steps in 0.9 s, not 10 s)
            joined = _joined(task, method, number, states) if macros.routes is None else ()
            if joined:
                base.append(joined[1])
            where = [w for w in method.where if not joined or not _static(w, states)]
            body = [*joined[:1], f"action({task.call()})",
                    *(_checked(_timed(_anonymous(w, hidden), states), joined)
                      for w in where),
                    *map(_pre, method.pre)]
            step.append(f"kejia_app({number},{task.call()},{_bindings(method)},t) :- "
                        f"{', '.join(body)}.")
            use = f"kejia_use({number},{task.call()},{_bindings(method)},t)"
            step += [f"holds({effect},t) :- {use}." for effect in method.effects]
            for delete in method.deletes:
                readers = [_timed(w, states) for w in method.where
                           if variables(w) & variables(delete) & hidden]
                step.append(f"ends({delete},t) :- {', '.join([use, *readers])}.")
            costs += _cost(task, method, number)
            if macros.routes is not None:
                step += route_rules(task, method, number, macros.routes)
    if macros.routes is not None:  # the doors a macro opens on its way, and their steps
        door = f"{DOOR}(N,D,F,RP,t)"
        step += route_doors(macros.routes)
        costs += [f"1@{COST},t,kejia_open,D : {door}",
                  f"1@{COST},t,kejia_go,D : {door}, F != RP"]
    step.append("#minimize { " + " ; ".join(costs) + " }.")
    step += _heuristics(macros, latest)
    text = "\n".join(base)
    return Compiled(text, "\n".join(step), "reach(" in text, macros.primitives != ())


def wanted_rules(translations: list[Translation], substrate: Substrate,
                 taught: Mapping[str, int] | None = None) -> list[str]:
    """``wanted(F)``: the fluents the task's goal names, and what makes them hold.

    What a goal names is found as its needs are (compose.goal_topics), with one need per
    fluent of the substrate and per fluent taught sentences introduce (`taught`, name →
    arity: hot(X), which a taught procedure achieves); a derived fluent the goal wants
    (delivered(O,P)) wants the fluents its substrate rules read at the same time (on(O,P),
    in(O,P)).
    """
    own = {f.name for f in substrate.fluents}
    fluents = [*((f.name, f.arity) for f in substrate.fluents),
               *sorted((n, a) for n, a in (taught or {}).items() if n not in own)]
    needs = tuple(GoalNeed(name, arity, f"kejia_wanted_{name}", tuple(range(1, arity + 1)),
                           negated=True) for name, arity in fluents if arity)
    wanting = replace(substrate, goals=needs)
    rules: list[str] = []
    for translation in translations:
        for emitted in translation.rules:
            rules += [r for r in goal_topics(emitted.rule, wanting, derived_now=True)
                      if r not in rules]
    for name, arity in fluents:
        if arity:
            args = ",".join(f"X{i}" for i in range(1, arity + 1))
            rules.append(f"wanted({name}({args})) :- kejia_wanted_{name}({args}).")
            rules.append(f"kejia_goal_wanted({name}({args})) :- kejia_wanted_{name}({args}).")
    return rules + list(_regressed(substrate))


@functools.cache
def _regressed(substrate: Substrate) -> tuple[str, ...]:
    """``wanted(F) :- wanted(G), …`` for each substrate rule deriving G from F at t."""
    derived = {f.name for f in substrate.fluents if not f.inertial}
    found, part = [], "base"
    for statement in substrate.statements():
        if statement.ast_type == ast.ASTType.Program:
            part = statement.name
            continue
        if part != "state" or statement.ast_type != ast.ASTType.Rule:
            continue
        head = str(statement.head)
        match = re.fullmatch(r"holds\((.*),t\)", head)
        if match is None or _name(match.group(1)) not in derived:
            continue
        body = [str(b) for b in statement.body]
        timed = [re.fullmatch(r"holds\((.*),t\)", b) for b in body]
        static = [b for b in body if not re.search(r"[(,]t\)", b)]
        wanting = f"wanted({match.group(1)})"
        for fluent in (m.group(1) for m in timed if m is not None):
            found.append(f"wanted({fluent}) :- {', '.join([wanting, *static])}.")
    return tuple(found)
