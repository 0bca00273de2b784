"""``kejia sim``: plan, execute in pybullet, predicted against observed, per step."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from kejia.sim_bridge.dimensions import SimError
from kejia.workbench.cli import main

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
FALLING = ("An object will fall if it is on the sticking-out end of a board and there is "
           "nothing on the other end of the board.")


def _sim(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as exited:
        main(["sim", *args])
    out, err = capsys.readouterr()
    return int(exited.value.code or 0), out, err


def test_without_pybullet_the_message_says_how_to_install_it(
        monkeypatch: pytest.MonkeyPatch) -> None:
    from kejia.sim_bridge._pybullet import bullet_client

    monkeypatch.setitem(sys.modules, "pybullet", None)
    monkeypatch.setitem(sys.modules, "pybullet_utils.bullet_client", None)
    with pytest.raises(SimError, match=r"pip install -e '\.\[sim\]'"):
        bullet_client()


def test_the_balance_board_run_reports_the_fall_at_the_first_step(
        capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("pybullet", reason="the simulation tests need the [sim] extra: "
                        "pip install -e '.[sim]'")
    code, out, err = _sim(capsys, "--json", "--world", str(EXAMPLES / "balance"),
                          "Put the green can on the table.")
    run = json.loads(out)  # nothing of pybullet's own printing in the JSON
    assert run["schema"] == 1 and not run["as_planned"]
    assert run["divergences"][0]["step"] == 1
    assert "holds(fallen(red_can))" in run["steps"][0]["observed_not_predicted"]
    # replanned from the fallen can: the green can still goes on the table (the task)
    assert code == 0 and run["goal_met"] and len(run["replans"]) == 1
    assert "pybullet build time" not in err
    code, out, _ = _sim(capsys, "--world", str(EXAMPLES / "balance"), "--teach", FALLING,
                        "--teach", "Nothing may fall.", "Put the green can on the table.")
    assert code == 0 and "as planned" in out and "not observed" not in out


def test_bad_input_exits_2_with_the_file_named(capsys: pytest.CaptureFixture[str],
                                              tmp_path: Path) -> None:
    code, _, err = _sim(capsys, "--world", str(tmp_path / "nope.yaml"), "Go to the kitchen.")
    assert code == 2 and "nope.yaml" in err and "Traceback" not in err
    bad = tmp_path / "dims.yaml"
    bad.write_text("sim: 2\n")
    code, _, err = _sim(capsys, "--world", str(EXAMPLES / "balance"), "--dimensions", str(bad),
                        "Put the green can on the table.")
    assert code == 2 and "dims.yaml" in err
