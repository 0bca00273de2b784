"""A KB keeps its --substrate like its world and rules, and every turn plans with it (issue 14)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from kejia.planner.substrate import default_folder
from kejia.workbench.cli import main
from kejia.workbench.dialogue.session import open_session

TASK = "Put the green can on the table."


def _code(arguments: list[str]) -> int:
    with pytest.raises(SystemExit) as exited:
        main(arguments)
    return int(exited.value.code or 0)


def _without_pick_up(tmp_path: Path) -> Path:
    """The household substrate with no pick_up action: nothing can be carried."""
    folder = tmp_path / "no_hands"
    shutil.copytree(default_folder(), folder)
    program = folder / "household.lp"
    lines = program.read_text("utf-8").splitlines()
    kept = [line for line in lines if not line.startswith("action(pick_up(O))")]
    assert len(kept) == len(lines) - 1
    program.write_text("\n".join(kept) + "\n", "utf-8")
    return folder


def test_a_session_plans_with_the_kbs_substrate(tmp_path) -> None:
    household = open_session(tmp_path / "plain", time_limit=60)
    try:
        assert household.say(TASK).kind == "plan"
    finally:
        household.close()
    session = open_session(tmp_path / "kb", time_limit=60, substrate=_without_pick_up(tmp_path))
    try:
        assert session.say(TASK).kind != "plan"
    finally:
        session.close()
    again = open_session(tmp_path / "kb", time_limit=60)  # the KB remembers it
    try:
        assert again.substrate is not None and again.say(TASK).kind != "plan"
    finally:
        again.close()


def test_ask_and_teach_take_substrate_and_a_kb_refuses_another(tmp_path, capsys) -> None:
    folder = _without_pick_up(tmp_path)
    kb = str(tmp_path / "kb")
    assert _code(["ask", "--kb", kb, "--substrate", str(folder), TASK]) == 1
    assert _code(["teach", "--kb", kb, "--substrate", str(folder), "Nothing may fall."]) == 0
    capsys.readouterr()
    assert _code(["ask", "--kb", kb, "--substrate", str(default_folder()), TASK]) == 2
    assert "keeps its substrate" in capsys.readouterr().err


@pytest.mark.parametrize("verb", ["ask", "teach"])
def test_a_bad_substrate_folder_is_refused_before_a_kb_is_made(tmp_path, capsys, verb) -> None:
    assert _code([verb, "--kb", str(tmp_path / "kb"), "--substrate", str(tmp_path / "none"),
                 "Nothing may fall."]) == 2
    assert not (tmp_path / "kb").exists()
