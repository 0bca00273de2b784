"""``kejia plan --macros FILE``: the hierarchical planner plans with the macros given.

A file decides what the macro level can do: with the fetch macro of the README a tidy-up
is planned hierarchically; with a file whose only macro never applies and no primitive
to move things, the macro level finds nothing and the flat planner plans instead.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kejia.workbench.bench.families import TIDY, household

FETCH = """macros: 1
substrate: household
primitives: [goto, open]
tasks:
  - task: carry
    parameters: [O, P]
    methods:
      - method: from_surface
        where: ["wanted(on(O,P))", "size(O,small)", "holds(on(O,X))", "spot_of(X,S)",
                "spot_of(P,Q)", "room_of(S,R1)", "room_of(Q,R2)", open_to(R1), open_to(R2),
                "holds(at(agent,A))"]
        pre: [handempty, "not on(O,P)"]
        subtasks: [goto(S), pick_up(O), goto(Q), "put_on(O,P)"]
        effects: ["on(O,P)", "at(agent,Q)"]
        deletes: ["on(O,X)", "at(agent,A)"]
"""
NEVER = """macros: 1
substrate: household
primitives: [open]
tasks:
  - task: nothing
    parameters: [O]
    methods:
      - method: never
        where: [object(O), "size(O,huge)"]
        subtasks: [pick_up(O)]
        effects: [holding(O)]
"""


@pytest.fixture()
def home(tmp_path) -> Path:
    return household(3, 2).write(tmp_path)  # small: the flat planner is quick too


def _plan(cli, home: Path, folder: Path, text: str, name: str) -> dict:
    path = folder / f"{name}.yaml"  # load_macros caches by path: a file a name
    path.write_text(text, encoding="utf-8")
    done = cli("plan", "--world", str(home), "--planner", "hierarchical", "--macros",
               str(path), "--json", "--time-limit", "60", TIDY)
    assert done.returncode == 0, done.stderr
    return dict(json.loads(done.stdout))


def test_the_given_file_is_what_the_macro_level_plans_with(cli, home, tmp_path):
    assert _plan(cli, home, tmp_path, FETCH, "fetch")["method"] == "hierarchical"
    assert _plan(cli, home, tmp_path, NEVER, "never")["method"] == "flat"  # nothing it can do


def test_a_mistake_in_the_file_is_named_by_line_with_exit_2(cli, home, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(FETCH.replace('"put_on(O,P)"]', '"fly(O,P)"]'), encoding="utf-8")
    done = cli("plan", "--world", str(home), "--macros", str(bad), TIDY)
    line = 1 + next(i for i, text in enumerate(FETCH.splitlines()) if "subtasks:" in text)
    assert done.returncode == 2 and f"{bad}:{line}:" in done.stderr and "fly" in done.stderr
    done = cli("plan", "--world", str(home), "--macros", str(tmp_path / "none.yaml"), TIDY)
    assert done.returncode == 2 and "no such file" in done.stderr


def test_two_files_are_one_set_of_macros_but_not_the_same_task_twice(cli, home, tmp_path):
    (tmp_path / "a.yaml").write_text(FETCH, encoding="utf-8")
    (tmp_path / "b.yaml").write_text(NEVER, encoding="utf-8")
    (tmp_path / "c.yaml").write_text(FETCH, encoding="utf-8")
    both = cli("plan", "--world", str(home), "--planner", "hierarchical", "--json",
               "--macros", str(tmp_path / "b.yaml"), "--macros", str(tmp_path / "a.yaml"), TIDY)
    assert both.returncode == 0 and json.loads(both.stdout)["method"] == "hierarchical"
    twice = cli("plan", "--world", str(home), "--macros", str(tmp_path / "a.yaml"),
                "--macros", str(tmp_path / "c.yaml"), TIDY)
    assert twice.returncode == 2 and "'carry' is also in" in twice.stderr
