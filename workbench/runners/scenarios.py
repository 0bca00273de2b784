"""Example scenarios: a world, tasks with taught sentences, and the outcome to expect.

    world: world.yaml
    cases:
      - task: Put the green can on the table.
        teach: [Nothing may fall.]
        answer: the red one                 # to a question back (optional)
        expect: {status: plan, actions: [...], actions_include: [...], length: 4,
                 reason: "a part of the explanation", question: "a part of it"}

`kejia run examples/NAME` runs one; tests/test_examples.py runs every one in CI.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from kejia.grammar._yaml import Checker, load_yaml_file
from kejia.grammar.errors import KejiaError
from kejia.kb.world import load_world
from kejia.planner.outcomes import Plan
from kejia.planner.substrate import Substrate
from kejia.transform.engine import Transformer
from kejia.workbench.dialogue.outcomes import RequestOutcome
from kejia.workbench.dialogue.request import plan_request

_EXPECT = ("status", "actions", "actions_include", "length", "reason", "question")
_CASE = ("task", "teach", "answer", "expect", "note")


@dataclass(frozen=True)
class Case:
    """One task of a scenario and what it should give."""

    source: str
    task: str
    teach: tuple[str, ...]
    answer: str | None
    expect: dict[str, Any]
    note: str = ""


def load_scenario(folder: Path) -> tuple[Path, list[Case]]:
    """The world file and the cases of an example folder's scenario.yaml."""
    path = folder / "scenario.yaml"
    check = Checker(str(path), KejiaError)
    document = check.mapping(load_yaml_file(path), 1, "a scenario", ("world", "cases"),
                             ("cases",), example="{world: world.yaml, cases: [...]}")
    cases = []
    for spec, line in check.items(document["cases"], document.line_of("cases"), "'cases'"):
        spec = check.mapping(spec, line, "a case", _CASE, ("task",),
                             example="{task: …, expect: {status: plan}}")
        teach = [check.text(sentence, at, "a taught sentence") for sentence, at in
                 check.items(spec.get("teach"), spec.line_of("teach"), "'teach'")]
        if spec.get("answer") is not None:
            check.text(spec["answer"], spec.line_of("answer"), "'answer'")
        expect = spec.get("expect") or {}
        if expect:
            check.mapping(expect, spec.line_of("expect"), "'expect'", _EXPECT,
                          noun="expectation")
        cases.append(Case(f"{path}:{line}", check.text(spec["task"], spec.line_of("task"),
                                                       "'task'"),
                          tuple(teach), spec.get("answer"), dict(expect),
                          str(spec.get("note", ""))))
    world = check.text(document.get("world", "world.yaml"), document.line_of("world"), "'world'")
    return folder / world, cases


def differences(case: Case, outcome: RequestOutcome) -> list[str]:
    """What the outcome gets wrong against the case's expectations (empty: all met)."""
    expect = case.expect
    actions = [s.action for s in outcome.steps] if isinstance(outcome, Plan) else []
    found = []
    if "status" in expect and outcome.status.value != expect["status"]:
        found.append(f"status {outcome.status.value} ({_said(outcome)}), "
                     f"expected {expect['status']}")
    if "actions" in expect and actions != list(expect["actions"]):
        found.append(f"actions {actions}, expected {list(expect['actions'])}")
    missing = [a for a in expect.get("actions_include", []) if a not in actions]
    if missing:
        found.append(f"actions {actions} lack {missing}")
    if "length" in expect and len(actions) != expect["length"]:
        found.append(f"length {len(actions)}, expected {expect['length']}")
    for key in ("reason", "question"):
        said = getattr(outcome, key, "")  # only some outcomes have a reason or a question
        if key in expect and expect[key] not in (said or ""):
            found.append(f"{key} {said!r} lacks {expect[key]!r}")
    return found


def _said(outcome: RequestOutcome) -> str | None:
    """The reason first (a question back's missing role), else the question."""
    return getattr(outcome, "reason", None) or getattr(outcome, "question", None)


def run_case(transformer: Transformer, world_file: Path, case: Case,
             substrate: Substrate | None = None) -> RequestOutcome:
    """The outcome of one case (in the household substrate unless another is given)."""
    return plan_request(transformer, load_world(world_file), case.task, case.teach,
                        case.answer, max_steps=20, substrate=substrate)
