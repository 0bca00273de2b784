"""PDDL in: STRIPS problems planned by the workbench's incremental ASP planner.

STRIPS with typing, negative preconditions and equality.

unified-planning's PDDLReader reads the files (no parser of our own); each action schema
becomes the substrate's encoding: ``action(a(X…))`` for the typed objects that meet its
static preconditions, an integrity constraint per fluent precondition, ``holds`` for its
add effects, ``ends`` for its delete effects, and inertia. PDDL's add-after-delete holds:
an atom both deleted and added by one action is added. Needs the ``[bench]`` extra.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from kejia.grammar.errors import KejiaError
from kejia.planner.incremental import IncrementalPlanner
from kejia.planner.outcomes import NoPlanWithin, Plan
from kejia.planner.solving import Limits, Solver
from kejia.planner.substrate import ACTIVE

# one action a step; a fluent no action ends goes on holding
STEP = """1 { occurs(A,t) : action(A) } 1.
holds(F,t) :- holds(F,t-1), not ends(F,t).
"""


class Names:
    """PDDL names as ASP constants (lower case, ``-`` as ``_``) and back."""

    def __init__(self) -> None:
        self.back: dict[str, str] = {}

    def __call__(self, name: str) -> str:
        """The ASP constant of a PDDL name."""
        text = re.sub(r"[^a-z0-9_]", "_", name.lower())
        text = text if re.match(r"[a-z]", text) else f"n_{text}"
        self.back.setdefault(text, name)
        return text

    def pddl(self, text: str) -> str:
        """The PDDL name of an ASP constant."""
        return self.back.get(text, text)


def read(domain: Path, problem: Path) -> Any:
    """The unified-planning problem of two PDDL files; a KejiaError when unreadable."""
    try:
        from unified_planning.io import PDDLReader
    except ImportError:
        raise KejiaError("reading PDDL needs unified-planning: pip install -e '.[bench]'") from None
    for path in (domain, problem):
        if not path.is_file():
            raise KejiaError(f"{path}: no such file")
    try:
        return PDDLReader().parse_problem(str(domain), str(problem))
    except Exception as error:  # noqa: BLE001 - the reader raises many kinds; all are bad input
        raise KejiaError(f"{problem}: not readable as PDDL: {error}") from None


class _Writer:
    """The ASP program of one unified-planning problem."""

    def __init__(self, problem: Any) -> None:
        self.problem, self.name = problem, Names()
        self.static = {f.name for f in problem.get_static_fluents()}
        self.lines: dict[str, list[str]] = {"base": [], "step": [], "check": []}

    def term(self, node: Any, variables: dict[str, str]) -> str:
        if node.is_parameter_exp():
            return variables[node.parameter().name]
        if node.is_object_exp():
            return self.name(node.object().name)
        raise KejiaError(f"not STRIPS: the term {node} (numbers and functions are not read)")

    def atom(self, node: Any, variables: dict[str, str]) -> str:
        name = self.name(node.fluent().name)
        arguments = [self.term(a, variables) for a in node.args]
        return f"{name}({','.join(arguments)})" if arguments else name

    def literals(self, node: Any) -> list[tuple[bool, Any]]:
        """A conjunction of literals as (positive, atom or equality) pairs."""
        if node.is_and():
            return [lit for arg in node.args for lit in self.literals(arg)]
        if node.is_true():
            return []
        if node.is_not():
            [(positive, inner)] = self.literals(node.arg(0))
            return [(not positive, inner)]
        if node.is_fluent_exp() or node.is_equals():
            return [(True, node)]
        raise KejiaError(f"not STRIPS: the condition {node} (only conjunctions of literals)")

    def condition(self, positive: bool, node: Any, variables: dict[str, str], when: str) -> str:
        if node.is_equals():
            left, right = (self.term(a, variables) for a in node.args)
            return f"{left} {'=' if positive else '!='} {right}"
        atom = self.atom(node, variables)
        if node.fluent().name in self.static:
            return atom if positive else f"not {atom}"
        held = f"holds({atom},{when})"
        return held if positive else f"not {held}"

    def types(self, kind: Any) -> str:
        return f"type_{self.name(kind.name)}"

    def base(self) -> None:
        out = self.lines["base"]
        for obj in self.problem.all_objects:
            kind = obj.type
            while kind is not None:
                out.append(f"{self.types(kind)}({self.name(obj.name)}).")
                kind = kind.father
        for fluent, value in self.problem.initial_values.items():
            if not value.is_true():
                continue
            atom = self.atom(fluent, {})
            out.append(f"{atom}." if fluent.fluent().name in self.static
                       else f"holds({atom},0).")

    def action(self, action: Any) -> None:
        variables = {p.name: f"X{i}" for i, p in enumerate(action.parameters)}
        name = self.name(action.name)
        head = f"{name}({','.join(variables.values())})" if variables else name
        typed = [f"{self.types(p.type)}({variables[p.name]})" for p in action.parameters]
        static: list[tuple[bool, Any]] = []
        dynamic: list[tuple[bool, Any]] = []
        for precondition in action.preconditions:
            for positive, node in self.literals(precondition):
                is_static = node.is_equals() or node.fluent().name in self.static
                (static if is_static else dynamic).append((positive, node))
        body = typed + [self.condition(p, n, variables, "0") for p, n in static]
        self.lines["base"].append(f"action({head}) :- {', '.join(body) or '#true'}.")
        step = self.lines["step"]
        for positive, node in dynamic:
            step.append(f":- occurs({head},t), {self._negate(positive, node, variables)}.")
        for effect in action.effects:
            if effect.is_conditional() or not effect.value.is_bool_constant():
                raise KejiaError(f"not STRIPS: the effect {effect} of {action.name}")
            atom = self.atom(effect.fluent, variables)
            kind = "holds" if effect.value.is_true() else "ends"
            step.append(f"{kind}({atom},t) :- occurs({head},t).")

    def _negate(self, positive: bool, node: Any, variables: dict[str, str]) -> str:
        """The body literal that violates a fluent precondition, at the state before."""
        return self.condition(not positive, node, variables, "t-1")

    def goal(self) -> None:
        body = [self.condition(p, n, {}, "t") for g in self.problem.goals
                for p, n in self.literals(g)]
        self.lines["check"] += [f"goal(t) :- {', '.join(body) or '#true'}.",
                                ":- query(t), not goal(t)."]


def program(problem: Any) -> tuple[dict[str, list[str]], Names]:
    """The parts (base, step, check) of a problem's ASP encoding, and its names."""
    writer = _Writer(problem)
    writer.base()
    for action in problem.actions:
        writer.action(action)
    writer.goal()
    return writer.lines, writer.name


class PddlPlanner(IncrementalPlanner):
    """The incremental planner (its horizon loop, limits and results) on a PDDL problem."""

    def __init__(self, problem: Any, max_steps: int = 30, time_limit: float = 10.0,
                 limits: Limits | None = None) -> None:
        # Not IncrementalPlanner's __init__: there is no world file nor substrate here,
        # only the program of the problem; plan() is the same.
        self.max_steps, self.limits = max_steps, limits
        self.time_limit = limits.seconds if limits is not None else time_limit
        self.solver = Solver(limits or Limits.within(time_limit))
        parts, self.names = program(problem)
        self._grounded = -1  # plan() grounds several steps a call, each off until tried
        self.solver.add("base", [], "\n".join(parts["base"]) + "\n#show occurs/2. #show holds/2."
                        + f"\n{ACTIVE}(0).")
        self.solver.add("state", ["t"], f"#external {ACTIVE}(t) : t > 0.")
        self.solver.add_guarded("step", ["t"], STEP + "\n".join(parts["step"]))
        self.solver.add("check", ["t"], "#external query(t).\n" + "\n".join(parts["check"]))


def ipc_plan(plan: Plan | NoPlanWithin, names: Names) -> str:
    """A plan in the IPC format: ``(pick ball1 rooma left)`` a line, then ``; cost = N``."""
    if not isinstance(plan, Plan):
        return ""
    lines = []
    for step in plan.steps:
        name, _, rest = step.action.partition("(")
        arguments = [names.pddl(a) for a in rest.rstrip(")").split(",") if a]
        lines.append("(" + " ".join([names.pddl(name), *arguments]) + ")")
    return "\n".join([*lines, f"; cost = {len(plan.steps)}"]) + "\n"
