"""``kejia bench sim``: gpsr-plan's Category I manipulation plans executed in the bridge."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kejia.sim_bridge.execute import StepReport
from kejia.sim_bridge.monitor import Divergence, Monitored
from kejia.workbench.bench import sim
from kejia.workbench.bench.suites import find_gpsr
from kejia.workbench.cli import main

pytest.importorskip("pybullet", reason="the simulation tests need the [sim] extra: "
                    "pip install -e '.[sim]'")

ROOT = Path(__file__).resolve().parent.parent
GPSR = find_gpsr(None) or ROOT.parent / "shared" / "gpsr"


def _step(action: str, ok: bool, detail: str) -> StepReport:
    return StepReport(1, action, ok, detail, frozenset(), frozenset(), 0.0)


@pytest.mark.parametrize(("detail", "group"), [
    ("sponge is out of reach", "reach"),
    ("crate is too big to grasp", "reach"),
    ("blocked by a wall", "reach"),
    ("robin is not in the scene", "layout"),
    ("no free room on shelf", "layout"),
])
def test_a_failed_routine_is_grouped_by_what_it_said(detail: str, group: str) -> None:
    run = Monitored(steps=[_step("goto(desk)", True, "at desk"),
                           _step("pick_up(sponge)", False, detail)])
    found, why = sim.why_failed(run)
    assert found == group and detail in why and "pick_up(sponge)" in why


def test_a_goal_missed_with_every_routine_done_is_physics() -> None:
    run = Monitored(steps=[_step("pick_up(green_can)", True, "observed")],
                    divergences=[Divergence(1, "pick_up(green_can)", False,
                                            ["holds(on(red_can,end1))"], [])])
    assert sim.why_failed(run) == ("physics", "predicted, not observed: "
                                              "holds(on(red_can,end1))")


@pytest.mark.skipif(not (GPSR / "gpsr_gen.py").is_file(), reason="../shared/gpsr not present")
def test_the_bench_executes_the_manipulation_plans_and_times_each_step(
        capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exited:
        main(["bench", "sim", "--per-seed", "2", "--json", "--gpsr", str(GPSR)])
    result = json.loads(capsys.readouterr().out)
    assert result["commands"] == 10 and 0 < result["executed"] <= 10
    assert result["share"] == result["goal_met"] / result["executed"]
    assert result["step_time"]["steps"] >= 2 * result["executed"]  # each moves a thing
    assert 0 < result["step_time"]["cpu_median_s"] <= result["step_time"]["cpu_worst_s"]
    assert exited.value.code == (0 if result["share"] >= 0.95 else 1)
