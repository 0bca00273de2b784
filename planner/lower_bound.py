"""A lower bound on the length of the shortest plan: the delete relaxation, and the gotos.

The substrate's relaxed model (``reach/1``: what could ever hold if no effect were ever
undone) names each action it applies by the guard ``not forbidden(A)``. Here that guard
also asks for the action to be chosen (``kejia_use(A)``), and clingo finds the fewest
actions whose relaxed closure reaches the goal: h+, the optimal relaxed plan length.
Every real plan's actions reach the goal in the relaxation too, so h+ is never above
the optimum (rules the relaxation makes free, such as going between places of a room,
count nothing, which keeps it a lower bound). The goal is read from the composed
request: ``holds(F,t)`` of the goal becomes ``reach(F)``; a goal over an auxiliary
("every cup": ``not cup_not_on_table(t)``) keeps it where the auxiliary reads its
fluents only negated, and drops it otherwise; negated goal fluents are dropped. Each
dropped condition only weakens the goal, so the bound stays a lower bound.

The relaxation makes gotos free. A substrate may say which spots every plan's actions
need the robot at (``<substrate>_bound.lp`` beside its programs: household_bound.lp, a
put's furniture and a thing's first pick-up place): each needed spot but the start is a
goto more, minimised together with the relaxed plan's actions. The real plan's other
actions are a relaxed plan and its gotos reach those spots, so the sum of the two is
never above the optimum either.

None when it cannot tell: no relaxed model, the goal out of reach even relaxed, or no
proof of the optimum within the limits.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from pathlib import Path

import clingo
from clingo import ast
from clingo.ast import AST, ASTType

from kejia.kb.world import World
from kejia.planner.compose import PLANNING, Parts
from kejia.planner.solving import Limits, Solver, world_text
from kejia.planner.substrate import Substrate, default_substrate

__all__ = ["lower_bound"]

_USE = "kejia_use"  # an action of the relaxed plan
_GOAL = "kejia_lb_goal"
_FORBIDDEN = "forbidden"
_STEP = "t"  # the step constant of the composed parts
VISITS = "_bound.lp"  # beside the substrate's programs: the spots a plan must visit
# (level, conflicts): the gotos counted with the hands' capacity both ways, into spots
# only, then the spots needed alone (see household_bound.lp)
LEVELS = ((2, 20000), (1, 20000), (0, None))


def lower_bound(world: World, parts: Parts, substrate: Substrate | None = None,
                limits: Limits | None = None) -> int | None:
    """The fewest actions of any plan for `parts` in `world` (h+), or None if unknown."""
    substrate = substrate or default_substrate()
    if substrate.relaxed is None:
        return None
    goal = _relaxed_goal(parts)
    if goal is None:
        return None
    limits = limits or Limits.none()
    visits = _visits(substrate)
    # The strongest count of gotos first, each on a budget of conflicts (deterministic,
    # not a time): many things alike (gripper's balls) make its optimum slow to prove.
    # The last level is proven within the limits only; each proven optimum is a bound.
    levels = [(level, budget) for level, budget in LEVELS if visits] or [(0, None)]
    for number, (level, budget) in enumerate(levels):
        last = number == len(levels) - 1
        found = _solve(world, parts, substrate, limits, goal, visits, level,
                       None if last else budget)
        if found is not None or limits.expired():
            return found
    return None


def _solve(world: World, parts: Parts, substrate: Substrate, limits: Limits,
           goal: list[str], visits: tuple[AST, ...], level: int, budget: int | None
           ) -> int | None:
    """The optimum of the relaxed plan and its gotos at `level`, if proven."""
    solver = Solver(limits)
    solver.add_statements(substrate.statements())  # base and state(0): what holds now
    solver.add_statements(_chosen(substrate.relaxed_statements()))  # (once per model)
    solver.add_statements(visits)
    rules = [*parts.base, *_prohibitions(parts.step), *goal]
    # the world without the sorts no rule names (solving.world_text); the visits' rules
    # read world facts too (hands, located)
    solver.add("base", [], "\n".join([world_text(world, substrate,
                                                  [*rules, *map(str, visits)]),
                                       *rules, PLANNING]))
    solver.add("base", [], f"{{ {_USE}(A) : action(A) }}.\n:- not {_GOAL}.\n"
                           f"#minimize {{ 1,A : {_USE}(A) }}.\n#show {_USE}/1.\n"
                           f"kejia_level({level}).")
    solver.ground([("base", []), ("state", [clingo.Number(0)])])
    # Core-guided optimisation proves the optimum from below, which is what a bound needs
    # (model-guided descent finds good relaxed plans fast but proves the last step slowly)
    solver.set_option("solver", "opt_strategy", "usc")
    if budget is not None:
        solver.set_option("solve", "solve_limit", str(budget))
    costs: list[int] = []
    result = solver.solve(lambda model: costs.append(sum(model.cost) if model.cost else 0))
    if result is None or not result.exhausted or not costs:
        return None  # out of time (no proof of the optimum), or out of reach even relaxed
    return costs[-1]


def _visits(substrate: Substrate) -> tuple[AST, ...]:
    """The substrate's rules of the spots a relaxed plan needs visited (none without them)."""
    path = substrate.folder / f"{substrate.folder.name}{VISITS}"
    return _parsed_file(path) if path.is_file() else ()


@functools.cache
def _parsed_file(path: Path) -> tuple[AST, ...]:
    statements: list[AST] = []
    ast.parse_string(path.read_text(encoding="utf-8"), statements.append)
    return tuple(statements)


@functools.cache
def _chosen(statements: tuple[AST, ...]) -> tuple[AST, ...]:
    """The relaxed model with each action's rule also asking for the action to be chosen."""
    found = []
    for statement in statements:
        if statement.ast_type == ASTType.Rule:
            used = [_use(item) for item in statement.body if _guard(item)]
            statement = statement.update(body=[*statement.body, *used])
        found.append(statement)
    return tuple(found)


def _guard(item: AST) -> bool:
    """``not forbidden(A)``: the relaxed model's mark of a rule that applies action A."""
    return item.ast_type == ASTType.Literal and item.sign == ast.Sign.Negation \
        and item.atom.ast_type == ASTType.SymbolicAtom \
        and item.atom.symbol.ast_type == ASTType.Function \
        and item.atom.symbol.name == _FORBIDDEN and len(item.atom.symbol.arguments) == 1


def _use(item: AST) -> AST:
    symbol = item.atom.symbol.update(name=_USE)
    return item.update(sign=ast.Sign.NoSign, atom=item.atom.update(symbol=symbol))


def _parsed(part: str, rules: Sequence[str]) -> list[AST]:
    statements: list[AST] = []
    ast.parse_string(f"#program {part}({_STEP}).\n" + "\n".join(rules), statements.append)
    return [s for s in statements if s.ast_type == ASTType.Rule]


def _name(item: AST) -> str | None:
    """The predicate of a body literal over an atom, else None."""
    if item.ast_type != ASTType.Literal or item.atom.ast_type != ASTType.SymbolicAtom:
        return None
    symbol = item.atom.symbol
    return str(symbol.name) if symbol.ast_type == ASTType.Function else None


def _at_step(item: AST) -> AST | None:
    """F of ``holds(F,t)`` (a fluent at the step), else None."""
    if _name(item) != "holds" or len(item.atom.symbol.arguments) != 2:
        return None
    fluent, when = item.atom.symbol.arguments
    return fluent if str(when) == _STEP else None


def _reach(item: AST, fluent: AST) -> AST:
    atom = item.atom.update(symbol=item.atom.symbol.update(name="reach", arguments=[fluent]))
    return item.update(atom=atom)


def _relaxed_goal(parts: Parts) -> list[str] | None:
    """The goal over reach/1, and the auxiliaries it keeps; None without a goal."""
    aux: dict[str, list[AST]] = {}
    for rule in _parsed("state", parts.state):
        name = _name(rule.head) if rule.head.ast_type == ASTType.Literal else None
        if name is not None:
            aux.setdefault(name, []).append(rule)
    rules: list[str] = []
    goals = 0
    for rule in _parsed("check", parts.check):
        if rule.head.ast_type != ASTType.Literal or _name(rule.head) != "goal":
            continue  # ":- query(t), not goal(t)." and the like
        body = _relaxed_body(rule.body, lambda n: _keep_aux(n, aux, rules))
        rules.append(str(rule.update(head=_atom(_GOAL), body=body)))
        goals += 1
    return rules if goals else None


def _relaxed_body(body: Sequence[AST], keep_negated: Callable[[str], bool]) -> list[AST]:
    relaxed = []
    for item in body:
        fluent = _at_step(item)
        name = _name(item)
        if fluent is not None:
            if item.sign == ast.Sign.NoSign:
                relaxed.append(_reach(item, fluent))  # a negated goal fluent: left out
        elif name == "time":
            continue  # time(t) of an auxiliary: the end
        elif item.ast_type == ASTType.Literal and item.sign == ast.Sign.Negation \
                and name is not None and not keep_negated(name):
            continue
        else:
            relaxed.append(item)
    return relaxed


def _keep_aux(name: str, aux: dict[str, list[AST]], rules: list[str]) -> bool:
    """Whether ``not name(…)`` can stay in the relaxed goal (its rules are added once).

    It can when each of its rules reads fluents only negated: then ``not holds(F,t)``
    becomes ``not reach(F)``, and what the real goal needs the relaxed one needs too.
    """
    defined = aux.get(name)
    if not defined:
        return name not in ("query",)  # a static predicate of the world: as it is
    if any(_at_step(i) is not None and i.sign == ast.Sign.NoSign
           for r in defined for i in r.body):
        return False
    for rule in defined:
        body = [_reach(i, f).update(sign=ast.Sign.Negation)
                if (f := _at_step(i)) is not None else i
                for i in rule.body if _name(i) != "time"]
        text = str(rule.update(body=body))
        if text not in rules:
            rules.append(text)
    return True


def _atom(name: str) -> AST:
    statements: list[AST] = []
    ast.parse_string(f"{name}.", statements.append)
    head: AST = statements[-1].head
    return head


def _prohibitions(step: Sequence[str]) -> list[str]:
    """``forbidden(A) :- …`` for each taught ``:- occurs(A,t), …`` that reads no state."""
    found = []
    for rule in _parsed("step", step):
        if rule.head.ast_type != ASTType.BooleanConstant:
            continue
        actions = [i for i in rule.body if _name(i) == "occurs" and i.sign == ast.Sign.NoSign]
        if len(actions) != 1 or any(_name(i) == "holds" for i in rule.body):
            continue
        action = actions[0].atom.symbol.arguments[0]
        rest = [str(i) for i in rule.body if i is not actions[0]]
        found.append(f"{_FORBIDDEN}({action})" + (f" :- {'; '.join(rest)}." if rest else "."))
    return found
