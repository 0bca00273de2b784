"""Every examples/ folder with a scenario or a dialogue runs, and gives what it expects."""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.workbench.runners.scenarios import differences, load_scenario, run_case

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


DIALOGUES = [folder for folder in sorted(EXAMPLES.iterdir())
             if (folder / "dialogue.yaml").is_file()]


@pytest.mark.parametrize("folder", DIALOGUES, ids=[f.name for f in DIALOGUES])
def test_example_dialogue(transformer, folder):
    from kejia.workbench.runners.dialogues import differences, load_dialogue, run_dialogue

    world_file, turns = load_dialogue(folder)
    problems = [f"{turn.source}: {problem}" for turn, reply in
                run_dialogue(transformer, world_file, turns) if reply is not None
                for problem in differences(turn, reply)]
    assert problems == []
