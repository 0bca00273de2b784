"""``Do it.``: the session carries out its last plan in the pybullet bridge (issue 11).

Through ``kejia ask`` with a KB: a task, then "Do it." prints each executed step and the
goal as observed; with no plan yet it says so; without pybullet it says how to install
it and exits 2.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from kejia.workbench.cli import main
from kejia.workbench.dialogue.dialogue_acts import read_act
from tests.balance_case import FALL, NORM, PAPER_PLAN, TASK

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def _cli(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as exited:
        main(list(args))
    out, err = capsys.readouterr()
    assert "Traceback" not in err
    return int(exited.value.code or 0), out, err


def _taught(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> str:
    kb = str(tmp_path / "kb")
    code, _, _ = _cli(capsys, "teach", "--kb", kb, "--world", str(EXAMPLES / "balance"),
                      FALL, NORM)
    assert code == 0
    return kb


@pytest.mark.parametrize("said", ["Do it.", "do it", "Go ahead!", "Carry out the plan."])
def test_do_it_is_an_act_of_the_dialogue(said: str) -> None:
    assert read_act(said).kind == "do"


def test_do_it_with_no_plan_yet_says_to_ask_a_task_first(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    pytest.importorskip("pybullet", reason="the simulation tests need the [sim] extra: "
                        "pip install -e '.[sim]'")
    kb = _taught(capsys, tmp_path)
    code, out, _ = _cli(capsys, "ask", "--kb", kb, "Do it.")
    assert code == 1
    assert "There is no plan to carry out yet: ask me a task first." in out


def test_without_pybullet_do_it_says_how_to_install_it_and_exits_2(
        capsys: pytest.CaptureFixture[str], tmp_path: Path,
        monkeypatch: pytest.MonkeyPatch) -> None:
    kb = _taught(capsys, tmp_path)
    monkeypatch.setitem(sys.modules, "pybullet", None)  # as if it were not installed
    code, out, err = _cli(capsys, "ask", "--kb", kb, TASK, "Do it.")
    assert code == 2
    assert "pip install -e '.[sim]'" in err and "pick_up(red_can)" in out


def test_a_task_then_do_it_prints_the_executed_steps_and_the_goal_met(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    pytest.importorskip("pybullet", reason="the simulation tests need the [sim] extra: "
                        "pip install -e '.[sim]'")
    kb = _taught(capsys, tmp_path)
    code, out, _ = _cli(capsys, "ask", "--kb", kb, TASK, "Do it.")
    assert code == 0
    done = out[out.index("Carrying out"):].splitlines()
    assert [line.split(". ", 1)[1].split(":")[0] for line in done[1:5]] == PAPER_PLAN
    assert all(": ok (" in line for line in done[1:5])
    assert done[5].startswith("goal met in the observed state, as planned")
    # a new process: the last turn's task is the plan carried out
    code, out, _ = _cli(capsys, "ask", "--kb", kb, "--json", "Do it.")
    reply = json.loads(out)
    assert code == 0 and reply["kind"] == "executed"
    run = reply["execution"]
    assert [s["action"] for s in run["steps"]] == PAPER_PLAN and run["goal_met"]
    assert {"holds(on(green_can,table1))", "holds(on(red_can,table1))"} <= \
        set(run["final_state"])


def test_without_the_rule_do_it_shows_the_fall_and_the_replan(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    pytest.importorskip("pybullet", reason="the simulation tests need the [sim] extra: "
                        "pip install -e '.[sim]'")
    kb = str(tmp_path / "kb")
    code, out, _ = _cli(capsys, "ask", "--kb", kb, "--world", str(EXAMPLES / "balance"),
                        "Put every can on the table.", "Do it.")
    assert code == 0
    assert "divergence at step 1:" in out and "holds(fallen(red_can))" in out
    assert "replanned from the observed state:" in out
    assert "goal met in the observed state, not as planned" in out


def test_do_it_after_teaching_carries_out_the_plan_that_follows_from_it(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    pytest.importorskip("pybullet", reason="the simulation tests need the [sim] extra: "
                        "pip install -e '.[sim]'")
    kb = str(tmp_path / "kb")
    code, out, _ = _cli(capsys, "ask", "--kb", kb, "--world", str(EXAMPLES / "balance"), TASK)
    assert code == 0 and "Plan of 2 steps" in out
    assert _cli(capsys, "teach", "--kb", kb, FALL, NORM)[0] == 0
    code, out, _ = _cli(capsys, "ask", "--kb", kb, "--json", "Where is the red can?", "Do it.")
    reply = json.loads(out.splitlines()[-1])
    assert code == 0 and reply["kind"] == "executed"
    # the task planned again with the rule and the norm: both cans kept up
    assert [s["action"] for s in reply["execution"]["steps"]] == PAPER_PLAN
