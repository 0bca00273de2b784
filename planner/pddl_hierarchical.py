"""Hierarchical planning of a PDDL problem: its ASP program seen as a substrate.

The hierarchical planner (planner/hierarchical.py) plans over a `Substrate` (the
programs of the robot's actions), a `World` (the facts of now) and the composed `Parts`
(the goal). A PDDL problem's program (planner/pddl_import.py) has the same shape: its
``action(a(X…)) :-`` rules and step rules are the domain, written into a substrate folder
named after the domain (so that macros for it, `substrate:` the domain's name, load); its
objects and initial state are the world's facts; its goal is the check. The goal's
atoms are said as ``kejia_wanted_<fluent>(…)`` facts, which the macro level reads as the
goal things (hier_compile.wanted_rules, with no sentences to read them from).

The hierarchical planner checks the whole primitive plan against this same flat program
before it returns it; when it finds none, the flat PddlPlanner plans.
"""

from __future__ import annotations

import re
import tempfile
import time
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from clorm import FactBase

from kejia.kb.world import World
from kejia.planner.compose import Parts
from kejia.planner.hierarchical import HierarchicalPlanner
from kejia.planner.macros import load_macros
from kejia.planner.outcomes import NoPlanWithin, Plan
from kejia.planner.pddl_import import STEP, Names, PddlPlanner, program
from kejia.planner.solving import Limits
from kejia.planner.substrate import Action, Fluent, Substrate

__all__ = ["PddlView", "domain_name", "plan_pddl"]


def domain_name(domain: Path) -> str:
    """The substrate name of a PDDL domain file (``gripper-typed``: gripper_typed)."""
    found = re.search(r"\(\s*domain\s+([^\s)]+)", domain.read_text(encoding="utf-8"), re.I)
    return re.sub(r"[^a-z0-9_]", "_", found.group(1).lower()) if found else "pddl"


class PddlView:
    """A PDDL problem as a substrate, a world and composed parts (in a folder of its own)."""

    def __init__(self, problem: Any, name: str, folder: Path) -> None:
        parts, self.names = program(problem)
        domain = [line for line in parts["base"] if line.startswith("action(")]
        facts = [line for line in parts["base"] if not line.startswith("action(")]
        home = folder / name
        home.mkdir(parents=True, exist_ok=True)
        lp = home / "domain.lp"
        lp.write_text("#program base.\n" + "\n".join(domain) + "\n#program step(t).\n"
                      + STEP + "\n".join(parts["step"]) + "\n", encoding="utf-8")
        static = {f.name for f in problem.get_static_fluents()}
        self.substrate = Substrate(
            home, (lp,), None,
            tuple(Fluent(self.names(f.name), f.arity, True, True)
                  for f in problem.fluents if f.name not in static),
            tuple(Action(self.names(a.name), tuple(self.names(p.type.name)
                                                   for p in a.parameters), a.name)
                  for a in problem.actions))
        # the facts as the file's own (extra): kept whatever names a program reads
        self.world = World(f"{home.name}.pddl", FactBase(), extra=(*facts, *_closed(facts)))
        self.parts = Parts(base=_wanted(problem, self.names), check=parts["check"])


def _closed(facts: list[str]) -> list[str]:
    """``door(D).`` for each door closed at the start (a `door` type, a `door-open` fluent).

    The macro level counts the closed doors as steps beyond one a thing (opening one is
    a step of its own, and maybe a move to it), from the substrate's `door/1`: the
    household export's doors are objects of the type `door`, open when `door-open` holds.
    """
    opened = {f[len("holds(door_open("):-len("),0).")] for f in facts
              if f.startswith("holds(door_open(") and f.endswith("),0).")}
    return [f"door({f[len('type_door('):-2]})." for f in facts
            if f.startswith("type_door(") and f[len("type_door("):-2] not in opened]


def _wanted(problem: Any, names: Names) -> list[str]:
    """``kejia_wanted_at(ball1,roomb).`` for each positive atom of the goal."""
    found = []
    for goal in problem.goals:
        for node in (goal.args if goal.is_and() else [goal]):
            if node.is_fluent_exp():
                args = ",".join(names(a.object().name) for a in node.args)
                found.append(f"kejia_wanted_{names(node.fluent().name)}({args})."
                             if args else "")
    return [f for f in found if f]


def plan_pddl(problem: Any, domain: Path, macro_files: Sequence[Path], max_steps: int,
              limits: Limits) -> tuple[Plan | NoPlanWithin, Names]:
    """A hierarchical plan with the macros, checked against the flat program; else flat.

    Returns the outcome and the names to write it in PDDL's words (ipc_plan).
    """
    with tempfile.TemporaryDirectory(prefix="kejia-pddl-") as folder:
        view = PddlView(problem, domain_name(domain), Path(folder))
        # the files' tasks together, as one macro file (each checked against the domain)
        loaded = [load_macros(path, view.substrate) for path in macro_files]
        macros = replace(loaded[0], tasks=tuple(t for m in loaded for t in m.tasks))
        # the primitives a learned file lists first (the macro level's choices are few),
        # then every primitive, before the flat planner. A file's listed primitives are
        # those its plans took beside the macros: the macros alone did not plan those
        # small instances, so they are not tried alone on a larger one (gripper, 20
        # balls: 3.4 s of search for no plan, before 1 s for the optimum with them).
        tries = [macros] if macros.primitives is None else [macros, replace(macros,
                                                                            primitives=None)]
        # at most half the time: the flat planner plans with the rest when no macro plan
        # is found (the household export's learned fetch grounds slowly on a larger home)
        half = Limits.within(max(limits.deadline - time.monotonic(), 0.0) / 2)
        for trying in tries:
            found = HierarchicalPlanner(view.world, view.parts, [], trying, view.substrate,
                                        half, max(max_steps, 120),
                                        alone=macros.primitives is None).plan()
            if isinstance(found, Plan):
                return found, view.names
            if half.expired():
                break
    flat = PddlPlanner(problem, max_steps, limits.seconds, limits)
    return flat.plan(), flat.names
