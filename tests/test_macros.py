"""Macro files: the written household macros load, and every mistake names file:line."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from kejia.planner.macros import MacroError, default_macros, load_macros
from kejia.planner.substrate import default_substrate

GOOD = """\
macros: 1
substrate: household
tasks:
  - task: fetch
    parameters: [O, P]
    methods:
      - method: carry_one
        where:
          - object(O)
          - surface(P)
          - holds(on(O,X))
          - spot_of(P,S)
        pre:
          - handempty
        subtasks:
          - goto(X)
          - pick_up(O)
          - goto(S)
          - put_on(O,P)
        effects:
          - on(O,P)
        deletes:
          - on(O,X)
"""


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "household.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_the_written_household_macros_load():
    macros = default_macros(default_substrate())
    assert macros is not None
    names = {task.name for task in macros.tasks}
    assert {"fetch", "stow", "carry_two"} <= names
    # doors are opened on the way by every goto, over the door graph
    assert macros.routes is not None and macros.routes.open == "open"
    assert all(task.origin == "written" for task in macros.tasks)


def test_a_good_file_loads_with_its_helper_variables(tmp_path):
    macros = load_macros(_write(tmp_path, GOOD), default_substrate())
    [method] = macros.tasks[0].methods
    assert method.helpers == ("S", "X")
    assert method.subtasks == ("goto(X)", "pick_up(O)", "goto(S)", "put_on(O,P)")


@pytest.mark.parametrize(("old", "new", "line", "says"), [
    ("macros: 1", "macros: 2", 1, "macros: 1"),
    ("    parameters: [O, P]\n", "    parameters: [O, P]\n    colour: red\n", 6,
     "unknown key 'colour'"),
    ("          - pick_up(O)", "          - grab(O)", 17, "no action of the substrate"),
    ("          - on(O,X)\n", "          - on(O,Y)\n", 23, "variable Y"),
    ("          - handempty", "          - 'handempty. #script (python) x #end'", 14,
     "a directive"),
    ("          - handempty", "          - '@evil(O)'", 14, "a script call"),
    ("          - handempty", "          - 'a :- b'", 14, "a rule"),
    ("          - surface(P)", "          - not surface(Z)", 10, "bound by no positive"),
])
def test_a_mistake_names_file_and_line(tmp_path, old, new, line, says):
    path = _write(tmp_path, GOOD.replace(old, new))
    with pytest.raises(MacroError) as error:
        load_macros(path, default_substrate())
    assert f"{path}:{line}:" in str(error.value)
    assert says in str(error.value)


def test_a_parameter_bound_nowhere_is_refused(tmp_path):
    path = _write(tmp_path, GOOD.replace("          - surface(P)\n", "")
                  .replace("          - spot_of(P,S)\n", "          - spot_of(X,S)\n"))
    unbound = r"household.yaml:18: variable P in 'put_on\(O,P\)' is unbound"
    with pytest.raises(MacroError, match=unbound):
        load_macros(path, default_substrate())


def test_a_bad_macro_file_exits_2_with_file_and_line(tmp_path):
    """Through the CLI's error path: a MacroError is a KejiaError (exit 2, no traceback)."""
    path = _write(tmp_path, GOOD.replace("pick_up(O)", "grab(O)"))
    code = ("import sys\nfrom kejia.planner.macros import load_macros\n"
            "from kejia.planner.substrate import default_substrate\n"
            "from kejia.grammar.errors import KejiaError\n"
            f"try:\n    load_macros({str(path)!r}, default_substrate())\n"
            "except KejiaError as e:\n    print(e, file=sys.stderr); sys.exit(2)\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=False)
    assert done.returncode == 2
    assert f"{path}:17:" in done.stderr and "Traceback" not in done.stderr
