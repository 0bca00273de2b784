"""Every examples/ folder with a scenario runs, and gives what its scenario expects."""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.planner.scenarios import differences, load_scenario, run_case

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
SCENARIOS = [(folder, case) for folder in sorted(EXAMPLES.iterdir())
             if (folder / "scenario.yaml").is_file()
             for case in load_scenario(folder)[1]]


@pytest.mark.parametrize(("folder", "case"), SCENARIOS,
                         ids=[f"{f.name}: {c.task} {len(c.teach)}" for f, c in SCENARIOS])
def test_example_scenario(transformer, folder, case):
    world_file, _ = load_scenario(folder)
    outcome = run_case(transformer, world_file, case)
    assert differences(case, outcome) == []


def test_every_example_folder_has_a_readme():
    for folder in EXAMPLES.iterdir():
        if folder.is_dir():
            assert (folder / "README.md").is_file(), folder
