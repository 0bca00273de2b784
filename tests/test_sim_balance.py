"""The balance board in physics (issue 11's first measured target): the plan made without
the taught falling rule makes the red can fall at the step that takes the green can; the
plan made after teaching it and "Nothing may fall." keeps both cans where planned."""

from __future__ import annotations

from pathlib import Path

import pytest

pytest.importorskip("pybullet", reason="the simulation tests need the [sim] extra: "
                    "pip install -e '.[sim]'")

from kejia.kb.world import load_world  # noqa: E402
from kejia.planner.outcomes import Plan  # noqa: E402
from kejia.sim_bridge.execute import execute  # noqa: E402
from kejia.sim_bridge.planning import plan_task  # noqa: E402
from kejia.sim_bridge.scene import build_scene  # noqa: E402

BALANCE = Path(__file__).resolve().parent.parent / "examples" / "balance"
TASK = "Put the green can on the table."
FALLING = ("An object will fall if it is on the sticking-out end of a board and there is "
           "nothing on the other end of the board.")


def _plan(*teach: str) -> Plan:
    plan = plan_task(load_world(BALANCE), TASK, teach)
    assert isinstance(plan, Plan), plan
    return plan


def _run(plan: Plan):  # type: ignore[no-untyped-def]
    scene = build_scene(load_world(BALANCE))
    try:
        reports = execute(scene, plan)
        positions = {n: scene.position(n) for n in ("red_can", "green_can", "board1")}
        return reports, positions
    finally:
        scene.close()


def test_without_the_rule_the_red_can_falls_when_the_green_can_is_taken() -> None:
    plan = _plan()
    assert [s.action for s in plan.steps][0] == "pick_up(green_can)"
    reports, positions = _run(plan)
    first = reports[0]
    assert first.ok  # the green can is in the hand, as intended …
    assert first.diverged  # … but the world did not do what was predicted
    assert "holds(on(red_can,end1))" in first.missing
    assert "holds(fallen(red_can))" in first.unexpected
    assert positions["red_can"][2] < 0.2  # on the floor, far below the table top
    assert "holds(fallen(red_can))" in reports[-1].observed
    assert "holds(on(green_can,table1))" in reports[-1].observed  # the task itself was done


def test_with_the_rule_and_the_norm_both_cans_end_where_planned() -> None:
    plan = _plan(FALLING, "Nothing may fall.")
    assert len(plan.steps) == 4
    reports, positions = _run(plan)
    assert all(r.ok and not r.diverged for r in reports), [r.to_json() for r in reports]
    final = reports[-1].observed
    assert {"holds(on(red_can,table1))", "holds(on(green_can,table1))"} <= final
    assert not any("fallen" in atom for atom in final)
    assert min(p[2] for p in positions.values()) > 0.7  # everything still up on the table


def _alike(count: int) -> None:
    plans = [_plan(), _plan(FALLING, "Nothing may fall.")]
    for plan in plans:
        runs = [_run(plan) for _ in range(count)]
        first_reports, first_positions = runs[0]
        for reports, positions in runs[1:]:
            assert [(r.observed, r.ok) for r in reports] == \
                [(r.observed, r.ok) for r in first_reports]
            assert positions == first_positions  # bitwise: fixed step and solver iterations


def test_three_runs_are_alike() -> None:
    _alike(3)


@pytest.mark.slow
def test_ten_runs_are_alike() -> None:  # the 10 of 10 (about 4 s on a busy machine)
    _alike(10)
