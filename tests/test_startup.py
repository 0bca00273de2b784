"""Start-up: each verb imports only what it needs (issue 14, point 5).

A user pays for every import at every call; `kejia --help` and `kejia transform` should
not load the planner, and `kejia plan` neither networkx nor the PDDL modules unless it
reads or writes PDDL. Checked with ``python -X importtime`` in a subprocess, whose report
covers the forked planning worker too (it writes to the same stderr).
"""

from __future__ import annotations

import gc
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from kejia.kb.world import WORLDS

_IMPORTED = re.compile(r"^import time:\s+\d+ \|\s+\d+ \|\s*(\S+)", re.M)


def imported(*argv: str) -> tuple[subprocess.CompletedProcess[str], set[str]]:
    """The modules a ``kejia`` process imports, and the process."""
    env = {key: value for key, value in os.environ.items() if key != "KEJIA_KB"}
    done = subprocess.run([sys.executable, "-X", "importtime", "-m", "kejia.workbench", *argv],
                          capture_output=True, text=True, timeout=120, env=env)
    return done, set(_IMPORTED.findall(done.stderr))


def _any(modules: set[str], *roots: str) -> list[str]:
    return sorted(m for m in modules if m.split(".")[0] in roots or m in roots
                  or any(m.startswith(f"{root}.") for root in roots))


def test_version_and_help_import_neither_the_engine_nor_importlib_metadata():
    done, modules = imported("--version")
    assert done.returncode == 0 and re.fullmatch(r"kejia \d+\.\d+\S*\n", done.stdout)
    assert not _any(modules, "importlib.metadata", "clingo", "lark", "rich", "kejia.transform")
    done, modules = imported("--help")
    assert done.returncode == 0 and "plan" in done.stdout
    assert not _any(modules, "importlib.metadata", "clingo", "lark", "rich", "kejia.planner")


def test_version_is_the_installed_distributions():
    from importlib.metadata import version

    from kejia.workbench.cli import _version

    assert _version() == version("kejia")


def test_transform_imports_no_planner_world_rich_or_networkx():
    done, modules = imported("transform", "The book is on the table.")
    assert done.returncode == 0 and "holds(samelocation(X,Y),0)" in done.stdout
    assert not _any(modules, "kejia.planner", "kejia.kb", "clorm", "rich", "networkx",
                    "importlib.metadata")


@pytest.mark.parametrize("planner", ["flat", "hierarchical"])
def test_plan_imports_neither_networkx_nor_the_pddl_modules_nor_zipfile(planner):
    # zipfile came with importlib.resources' readers, for files found beside the modules
    world = Path(WORLDS) / "balance.yaml"
    done, modules = imported("plan", "--world", str(world), "--planner", planner,
                             "Put the green can on the table.")
    assert done.returncode == 0, done.stderr[-2000:]
    assert "plan of" in done.stdout
    assert not _any(modules, "networkx", "unified_planning", "kejia.planner.pddl_export",
                    "kejia.planner.pddl_import", "kejia.workbench.pddl", "importlib.metadata",
                    "importlib.readers", "importlib.resources.readers", "zipfile")


def test_a_command_collects_young_objects_less_often_than_pythons_default():
    # each command allocates hundreds of thousands of objects it keeps (rules, ASTs,
    # facts); a young collection every 700 of them was 4 % of a long plan's CPU
    from kejia.workbench.cli import YOUNG_GENERATION, main

    before = gc.get_threshold()
    try:
        gc.set_threshold(700, *before[1:])
        with pytest.raises(SystemExit):
            main(["--version"])
        assert gc.get_threshold() == (YOUNG_GENERATION, *before[1:])
        assert YOUNG_GENERATION >= 10 * 700
    finally:
        gc.set_threshold(*before)
