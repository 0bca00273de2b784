"""A whole primitive plan checked against the flat model with everything taught, in one solve.

The plan's actions are given as ``occurs(A,t)`` facts; the substrate, the world, the taught
rules and the goal are those the flat planner grounds. A model is a valid plan that
reaches the goal at its last step; its states are read back as the flat planner's are.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from pathlib import Path

import clingo
from clingo import ast

from kejia.kb.predicates import Holds, Occurs
from kejia.kb.world import World
from kejia.planner.compose import PLANNING, Parts
from kejia.planner.incremental import with_unmoved
from kejia.planner.outcomes import Plan, Step
from kejia.planner.solving import Limits, Solver, world_text
from kejia.planner.substrate import Fluent, Substrate, _parsed


def show(fluent: Fluent) -> str:
    """``#show holds(on(X1,X2),t) : holds(on(X1,X2),t).``: a fluent of a plan's states."""
    args = ",".join(f"X{i}" for i in range(1, fluent.arity + 1))
    atom = f"holds({fluent.name}({args}),t)" if args else f"holds({fluent.name},t)"
    return f"#show {atom} : {atom}."


def shown(parts: Parts, substrate: Substrate) -> str:
    """The show statements of a plan's states: the substrate's and the taught fluents."""
    own = {f.name for f in substrate.fluents}
    taught = [Fluent(n, a, False, True) for n, a in sorted(parts.fluents.items())
              if n not in own]
    return "\n".join(show(f) for f in (*substrate.shown, *taught))


def _chooses_action(statement: ast.AST) -> bool:
    """Whether `statement` is a choice of occurs/2 atoms (the substrate's one action a step)."""
    if statement.ast_type != ast.ASTType.Rule:
        return False
    head = statement.head
    if head.ast_type != ast.ASTType.Aggregate:
        return False
    return any(e.literal.atom.ast_type == ast.ASTType.SymbolicAtom
               and getattr(e.literal.atom.symbol, "name", "") == Occurs.meta.name
               for e in head.elements)


@functools.cache
def _statements(programs: tuple[Path, ...], preferences: bool, given: bool
                ) -> tuple[ast.AST, ...]:
    """The substrate's statements a flat model takes (programs are parsed once, by path)."""
    return tuple(s for path in programs for s in _parsed(path)
                 if (preferences or s.ast_type != ast.ASTType.Minimize)
                 and not (given and _chooses_action(s)))


def flat_model(world: World, parts: Parts, substrate: Substrate, limits: Limits,
               base: Sequence[str] = (), preferences: bool = True,
               given: bool = False, reads: Sequence[str] | None = None) -> Solver:
    """A Solver holding the flat model (not grounded): substrate, world, taught, goal.

    Without `preferences`, the substrate's own #minimize (which of equally short plans
    it prefers) is left out: the macro level minimises its own cost only. With `given`,
    the actions are given as occurs facts: the substrate's choice of an action per step
    is left out, so only the given actions' preconditions and effects are grounded (not
    those of every action at every step, most of a long plan's check), and an action
    the substrate does not offer is refused. With `reads`, the rules (as text) the caller
    adds after: the world's sorts that no program names are left out (solving.world_text:
    a thousand unrelated things' sorts are not grounded); None: the whole world.
    """
    solver = Solver(limits)
    solver.add_statements(_statements(substrate.programs, preferences, given))
    if given:
        solver.add("step", ["t"], ":- occurs(A,t), not action(A).")
    programs = [*parts.base, *parts.state, *parts.step, *parts.check, *base, *(reads or ())]
    solver.add("base", [], world.asp() if reads is None
               else world_text(world, substrate, programs))
    solver.add("base", [], "\n".join([*parts.base, PLANNING, *base]))
    solver.add("state", ["t"], "\n".join(parts.state))
    solver.add("step", ["t"], "\n".join(parts.step))
    solver.add("check", ["t"], "#external query(t).\n" + "\n".join(parts.check))
    return solver


def check(world: World, parts: Parts, substrate: Substrate, actions: Sequence[str],
          limits: Limits) -> Plan | None:
    """The plan of `actions` when it is valid and reaches the goal; else None."""
    facts = [f"occurs({action},{t})." for t, action in enumerate(actions, 1)]
    showing = shown(parts, substrate)
    solver = flat_model(world, parts, substrate, limits, facts, preferences=False,
                        given=True, reads=[showing])
    solver.add("base", [], "#show occurs/2.")
    solver.add("state", ["t"], showing)
    n = len(actions)
    # Base first, on its own: what time 0 decides (the unmoved things, fixed/1) is then
    # facts, as in the flat planner, and the steps ground nothing of those things.
    solver.ground([("base", [])])
    solver.ground([*(("state", [clingo.Number(t)]) for t in range(n + 1)),
                   *(("step", [clingo.Number(t)]) for t in range(1, n + 1)),
                   ("check", [clingo.Number(n)])])
    solver.control.assign_external(clingo.Function("query", [clingo.Number(n)]), True)
    # Every action is given: nothing to search, and clasp's equivalence preprocessing of
    # the whole program would cost more than the solve (half the check's time).
    solver.set_option("asp", "eq", "0")
    symbols = solver.first_model(shown=True)
    # the things no step grounds are where they were (as the flat planner shows them)
    return None if symbols is None else with_unmoved(read_plan(list(symbols), n, 0.0),
                                                     solver, substrate)


def read_plan(symbols: Sequence[clingo.Symbol], length: int, elapsed: float) -> Plan:
    """The plan of a model's occurs/2 and holds/2 atoms (read from their text)."""
    actions: dict[int, str] = {}
    states: dict[int, list[str]] = {t: [] for t in range(length + 1)}
    for symbol in symbols:
        head, _, when = str(symbol)[:-1].rpartition(",")
        name, _, what = head.partition("(")
        if name == Occurs.meta.name and int(when) <= length:
            actions[int(when)] = what
        elif name == Holds.meta.name and int(when) in states:
            states[int(when)].append(f"holds({what})")
    steps = [Step(t, actions[t], tuple(sorted(states[t]))) for t in sorted(actions)]
    return Plan(tuple(steps), tuple(sorted(states[0])), elapsed)
