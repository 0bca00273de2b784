"""An appliance in the scene: a container with a door of its own (door_of/2 in the world's
facts), its controls and display fixed against it (examples/microwave/breakfast.yaml)."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import cast

import clingo
import pytest

pytest.importorskip("pybullet", reason="the simulation tests need the [sim] extra: "
                    "pip install -e '.[sim]'")

from kejia.kb.predicates import Holds  # noqa: E402
from kejia.kb.world import load_world  # noqa: E402
from kejia.sim_bridge import routines  # noqa: E402
from kejia.sim_bridge.observe import observe  # noqa: E402
from kejia.sim_bridge.scene import Scene, build_scene  # noqa: E402
from kejia.workbench.cli import main  # noqa: E402

BREAKFAST = Path(__file__).resolve().parent.parent / "examples" / "microwave" / "breakfast.yaml"


@pytest.fixture
def scene() -> Iterator[Scene]:
    built = build_scene(load_world(BREAKFAST))
    yield built
    built.close()


def test_the_door_controls_and_display_stay_on_the_microwave(scene: Scene) -> None:
    world = scene.world
    said = {f"holds({f.fluent})" for f in world.facts if isinstance(f, Holds) and f.time == 0
            and cast(clingo.Symbol, f.fluent).name in ("at", "on", "in", "open")}
    seen = observe(scene)
    for part in ("microwave_door", "start_reheat_button", "pause_cancel_button", "display1"):
        assert f"holds(on({part},microwave1))" in seen
    assert set(seen) == said
    assert not any(atom.startswith("holds(fallen(") for atom in seen)


def test_a_closed_door_keeps_out_what_is_put_in_and_an_open_one_lets_it_in(
        scene: Scene) -> None:
    for action in ("goto(counter1)", "pick_up(milk1)"):
        assert routines.run_action(scene, action).ok, action
    refused = routines.run_action(scene, "put_in(milk1,microwave1)")
    assert not refused.ok
    seen = observe(scene)
    assert "holds(in(milk1,microwave1))" not in seen
    assert "holds(on(milk1,microwave_door))" in seen  # it lies on the closed door
    assert routines.run_action(scene, "pick_up(milk1)").ok
    opening = routines.run_action(scene, "open(microwave_door)")
    assert opening.ok, opening.detail
    assert "holds(open(microwave_door))" in observe(scene)
    assert routines.run_action(scene, "put_in(milk1,microwave1)").ok
    closing = routines.run_action(scene, "close(microwave_door)")
    assert closing.ok, closing.detail
    seen = observe(scene)
    assert "holds(open(microwave_door))" not in seen
    # the microwave still stands on the counter with the milk in it (not "on the milk")
    assert {"holds(in(milk1,microwave1))", "holds(on(microwave1,counter1))",
            "holds(on(microwave_door,microwave1))"} <= seen


def test_a_stuck_appliance_door_does_not_open(scene: Scene) -> None:
    assert routines.run_action(scene, "goto(counter1)").ok
    scene.stuck.add("microwave_door")
    stuck = routines.run_action(scene, "open(microwave_door)")
    assert not stuck.ok and "closed" in stuck.detail
    assert "holds(open(microwave_door))" not in observe(scene)


def test_a_door_out_of_reach_is_not_opened(scene: Scene) -> None:
    refused = routines.run_action(scene, "open(microwave_door)")  # from the living room
    assert not refused.ok and "out of reach" in refused.detail


def test_a_control_pressed_stays_down_on_the_microwave(scene: Scene) -> None:
    assert routines.run_action(scene, "goto(counter1)").ok
    assert routines.run_action(scene, "push(start_reheat_button)").ok
    seen = observe(scene)
    assert {"holds(pushed(start_reheat_button))",
            "holds(on(start_reheat_button,microwave1))"} <= seen
    assert "holds(pushed(pause_cancel_button))" not in seen


def test_kejia_sim_puts_the_milk_in_the_microwave_as_planned(
        capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exited:
        main(["sim", "--world", str(BREAKFAST), "Put the milk in the microwave."])
    out, _ = capsys.readouterr()
    assert exited.value.code in (0, None)
    assert "open(microwave_door): ok" in out
    assert "put_in(milk1,microwave1): ok" in out
    assert out.rstrip().splitlines()[-1].startswith("goal met in the observed state, as planned")


def test_a_stuck_fault_names_an_appliance_door(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exited:
        main(["sim", "--world", str(BREAKFAST), "--fault", "stuck:microwave_door",
              "Put the milk in the microwave."])
    out, err = capsys.readouterr()
    assert "open(microwave_door): FAILED (microwave_door is closed)" in out, out + err
    assert "learned: Do not open the microwave door." in out
    assert "goal NOT met" in out.splitlines()[-1]
    del exited
