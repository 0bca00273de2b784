"""The balance-board teaching session and the two-beers task, played in Chinese (issue 13).

Each examples/*/dialogue.zh.yaml is the English dialogue.yaml's turns said in Chinese: it
meets its own expectations, and turn by turn it gives what the English dialogue gives —
the same kind of reply, the same plan, the same sentences named.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.planner.outcomes import Plan
from kejia.workbench.runners.dialogues import (
    dialogue_files,
    differences,
    load_dialogue,
    run_dialogue,
)

EXAMPLES = Path(__file__).parent.parent / "examples"
CHINESE = ["balance", "two_beers"]


def _played(transformer, folder: Path, name: str) -> list[tuple[str | None, str, list, list]]:
    world, turns = load_dialogue(folder, name)
    played = []
    for turn, reply in run_dialogue(transformer, world, turns):
        if reply is None:
            played.append((None, "restart", [], []))
            continue
        actions = [s.action for s in reply.outcome.steps] \
            if isinstance(reply.outcome, Plan) else []
        named = [c.get("id") for c in reply.conflicts if c.get("sentence")]
        played.append((turn.say, reply.kind, actions, named))
        assert not differences(turn, reply), (name, turn.say, differences(turn, reply))
    return played


@pytest.mark.parametrize("example", CHINESE)
def test_the_chinese_dialogue_ends_with_the_plans_of_the_english_one(transformer, example):
    folder = EXAMPLES / example
    english = _played(transformer, folder, "dialogue.yaml")
    chinese = _played(transformer, folder, "dialogue.zh.yaml")
    assert len(chinese) == len(english)
    for (en_said, *en), (zh_said, *zh) in zip(english, chinese, strict=True):
        assert zh == en, (en_said, zh_said)
    assert all(said is None or any("\u4e00" <= c <= "\u9fff" for c in said)
               for said, *_ in chinese)  # every turn is said in Chinese


def test_kejia_run_finds_the_chinese_dialogue(cli):
    assert [p.name for p in dialogue_files(EXAMPLES / "balance")] == \
        ["dialogue.yaml", "dialogue.zh.yaml"]
    result = cli("run", str(EXAMPLES / "two_beers"))
    assert result.returncode == 0, result.stdout
    assert "dialogue.zh.yaml" in result.stdout
    assert "ok   > 从餐厅拿两罐啤酒。  [plan]" in result.stdout
