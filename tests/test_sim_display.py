"""The microwave's display observed (issue 12): a press that does not take is seen there.

The simulated oven runs its own state machine (rules/sim ``appliance.controls``: which
control starts or stops heating); its display is lit from that state and read back by
colour as ``displays(display1,heating)``, which the planner predicts from ``heating``
(the world's ``shows/3`` facts). ``kejia sim --kb`` plans with the knowledge read from the
manual; ``--fault ignore:start_reheat_button`` swallows the first press.
"""

from __future__ import annotations

import contextlib
import io
import json
from collections.abc import Iterator
from pathlib import Path

import pytest

pytest.importorskip("pybullet", reason="the simulation tests need the [sim] extra: "
                    "pip install -e '.[sim]'")

from kejia.kb.predicates import Holds  # noqa: E402
from kejia.kb.world import load_world  # noqa: E402
from kejia.sim_bridge import routines  # noqa: E402
from kejia.sim_bridge.dimensions import SimError, load_dimensions  # noqa: E402
from kejia.sim_bridge.faults import FaultError, parse_fault  # noqa: E402
from kejia.sim_bridge.observe import observe  # noqa: E402
from kejia.sim_bridge.planning import observed_world  # noqa: E402
from kejia.sim_bridge.scene import Scene, build_scene  # noqa: E402
from kejia.workbench.cli import main  # noqa: E402

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "microwave"
BREAKFAST = EXAMPLE / "breakfast.yaml"
TASK = "Heat the milk and bring it to me."
LIT = "holds(displays(display1,heating))"
OBSERVED = load_dimensions().get("observe", "observed")


def _main(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), \
            pytest.raises(SystemExit) as exited:
        main(list(argv))
    return int(exited.value.code or 0), out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def kb(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A KB of the breakfast world that has read the manual (what the buttons do)."""
    folder = tmp_path_factory.mktemp("display") / "kb"
    code, out, err = _main("ask", "--kb", str(folder), "--world", str(BREAKFAST), "Heat the milk.")
    assert code == 1 and "cannot heat the milk" in out, out + err  # nothing known yet
    code, out, err = _main("read", "--kb", str(folder), str(EXAMPLE / "manual.txt"))
    assert code == 0, out + err
    return folder


@pytest.fixture
def scene() -> Iterator[Scene]:
    built = build_scene(load_world(BREAKFAST))
    yield built
    built.close()


def _at_the_counter(scene: Scene) -> None:
    assert routines.run_action(scene, "goto(counter1)").ok


def test_the_display_is_dark_until_start_is_pressed_and_dark_again_after_pause(
        scene: Scene) -> None:
    assert LIT not in observe(scene)
    _at_the_counter(scene)
    started = routines.run_action(scene, "push(start_reheat_button)")
    assert started.ok and "display1 shows heating" in started.detail
    assert LIT in observe(scene)
    assert routines.run_action(scene, "goto(living_room)").ok
    assert LIT in observe(scene)  # it keeps heating while the robot is away
    _at_the_counter(scene)
    paused = routines.run_action(scene, "push(pause_cancel_button)")
    assert paused.ok and "display1 shows nothing" in paused.detail
    assert LIT not in observe(scene)


def test_start_does_not_heat_with_the_door_open_and_opening_the_door_stops_it(
        scene: Scene) -> None:
    _at_the_counter(scene)
    assert routines.run_action(scene, "open(microwave_door)").ok
    assert routines.run_action(scene, "push(start_reheat_button)").ok
    assert LIT not in observe(scene)  # when_closed: the oven does not start open
    assert routines.run_action(scene, "close(microwave_door)").ok
    assert routines.run_action(scene, "push(start_reheat_button)").ok  # pressed again
    assert LIT in observe(scene)
    assert routines.run_action(scene, "open(microwave_door)").ok
    assert LIT not in observe(scene)  # door_stops: opening the door stops the heating


def test_a_press_the_oven_does_not_take_shows_only_on_the_display(scene: Scene) -> None:
    _at_the_counter(scene)
    scene.ignoring["start_reheat_button"] = 1
    ignored = routines.run_action(scene, "push(start_reheat_button)")
    seen = observe(scene)
    # the cap went down as for any press: only the display tells the press did not take
    assert ignored.ok and "holds(pushed(start_reheat_button))" in seen
    assert LIT not in seen and "display1 shows nothing" in ignored.detail
    assert scene.ignored == {"start_reheat_button": 1}
    assert routines.run_action(scene, "push(start_reheat_button)").ok
    assert LIT in observe(scene)


def test_the_machine_is_data_a_control_of_another_sort_does_nothing(scene: Scene) -> None:
    _at_the_counter(scene)
    scene.sorts["start_reheat_button"] = "light_button"  # a sort appliance.controls lacks
    assert routines.run_action(scene, "push(start_reheat_button)").ok
    assert LIT not in observe(scene)


def test_a_state_the_world_says_holds_at_the_start_is_shown_from_the_start(
        scene: Scene) -> None:
    seen = observe(scene)
    heating = observed_world(scene.world, [*seen, LIT], (), OBSERVED)
    built = build_scene(heating)
    try:
        assert observe(built) == seen | {LIT}
    finally:
        built.close()


def test_a_replan_takes_the_heating_from_what_the_display_shows() -> None:
    world = load_world(BREAKFAST)

    def heating(observed: list[str]) -> bool:
        now = observed_world(world, observed, (), OBSERVED)
        return any(isinstance(f, Holds) and f.time == 0 and str(f.fluent) ==
                   "heating(microwave1)" for f in now.facts)
    assert heating([LIT])
    assert not heating([])
    # believed heating (the plan said the press would start it) is not taken over what is seen
    now = observed_world(observed_world(world, [LIT], (), OBSERVED), [], [
        "holds(heating(microwave1))"], OBSERVED)
    assert not any(isinstance(f, Holds) and str(f.fluent) == "heating(microwave1)"
                   for f in now.facts)


@pytest.mark.parametrize(("text", "count"), [
    ("ignore:start_reheat_button", 1), ("ignore:start_reheat_button:2", 2),
    ("ignore:pause_cancel_button:all", 0)])
def test_an_ignore_fault_names_a_control_and_how_many_presses(text: str, count: int) -> None:
    fault = parse_fault(text, load_world(BREAKFAST))
    assert (fault.kind, fault.count) == ("ignore", count)


@pytest.mark.parametrize(("text", "said"), [
    ("ignore:start_reheat_button:0", "presses count from 1"),
    ("ignore:display1", "'display1' is no button"),
    ("ignore:start_reheat_button:some", "is not a fault")])
def test_a_bad_ignore_fault_says_what_is_wrong(text: str, said: str) -> None:
    with pytest.raises(FaultError, match=said) as refused:
        parse_fault(text, load_world(BREAKFAST))
    assert "ignore:BUTTON[:N|:all]" in str(refused.value)


def test_a_bad_state_machine_in_the_dimensions_file_names_its_line(tmp_path: Path) -> None:
    source = Path(load_dimensions().source).read_text()
    for wrong, said in [("start_button: {starts: heating, when_closed: true}",
                         "needs one of 'starts' and 'stops'"),
                        ("heating: [0.15, 0.9, 0.3, 1]", "four numbers from 0 to 1")]:
        bad = tmp_path / f"dims{len(said)}.yaml"
        mangled = source.replace(wrong, {"needs one of 'starts' and 'stops'":
                                         "start_button: {starts: heating, stops: heating}",
                                         "four numbers from 0 to 1":
                                         "heating: [0.15, 1.9, 0.3, 1]"}[said])
        assert mangled != source
        bad.write_text(mangled)
        line = next(n for n, text in enumerate(mangled.splitlines(), 1)
                    if text.strip().startswith(wrong.split(":")[0] + ":")
                    and "heating" in text)
        with pytest.raises(SimError, match=rf"dims\d+\.yaml:{line}: .*{said}"):
            load_dimensions(bad)


def test_the_plan_read_from_the_manual_is_seen_on_the_display_as_planned(kb: Path) -> None:
    code, out, err = _main("sim", "--kb", str(kb), "--json", TASK)
    run = json.loads(out)
    assert code == 0 and run["goal_met"] and run["as_planned"], out + err
    pushed = [s["action"] for s in run["steps"]].index("push(start_reheat_button)")
    assert "display1 shows heating" in run["steps"][pushed]["detail"]
    assert run["divergences"] == []


def test_a_press_that_does_not_take_is_seen_on_the_display_and_repeated(kb: Path) -> None:
    code, out, err = _main("sim", "--kb", str(kb), "--json", "--fault",
                           "ignore:start_reheat_button", TASK)
    run = json.loads(out)
    actions = [s["action"] for s in run["steps"]]
    pressed = actions.index("push(start_reheat_button)") + 1
    (divergence,) = run["divergences"]
    assert divergence["step"] == pressed and divergence["faults"] == [
        "ignore:start_reheat_button"]
    assert divergence["predicted_not_observed"] == [LIT]
    assert divergence["displays"] == [{"display": "display1", "predicted": ["heating"],
                                       "observed": []}]
    assert run["steps"][pressed - 1]["ok"]  # the cap went down: only the display saw it
    (replanned,) = run["replans"]
    assert replanned["repeats"] == ["push(start_reheat_button)"]
    assert replanned["outcome"]["steps"][0]["action"] == "push(start_reheat_button)"
    assert actions[pressed] == "push(start_reheat_button)"  # pressed again at once
    assert "display1 shows heating" in run["steps"][pressed]["detail"]
    assert code == 0 and run["goal_met"], out + err
    assert "holds(with(milk1,user))" in run["final_state"]
    assert run["faults"]["happened"] == [{"step": pressed, "fault": "ignore:start_reheat_button"}]
    code, out, _ = _main("sim", "--kb", str(kb), "--fault", "ignore:start_reheat_button", TASK)
    assert code == 0
    assert "seen: display1 showed nothing, where heating was predicted" in out
    assert "repeated: push(start_reheat_button) (the press did not take)" in out
    assert out.rstrip().splitlines()[-1].startswith("goal met in the observed state, not as "
                                                    "planned: 1 divergence, 1 replan")


def test_a_pause_that_does_not_take_is_seen_lit_and_pressed_again(kb: Path) -> None:
    code, out, err = _main("sim", "--kb", str(kb), "--json", "--fault",
                           "ignore:pause_cancel_button", TASK)
    run = json.loads(out)
    (divergence,) = run["divergences"]
    assert divergence["observed_not_predicted"] == [LIT]
    (replanned,) = run["replans"]
    assert replanned["repeats"] == ["push(pause_cancel_button)"]
    # the display says the oven still heats (the replan's start, not the plan's belief):
    # the pause is pressed again at once, the door opened after it, start not pressed again
    assert [s["action"] for s in replanned["outcome"]["steps"]][:2] == [
        "push(pause_cancel_button)", "open(microwave_door)"]
    actions = [s["action"] for s in run["steps"]]
    assert actions.count("push(pause_cancel_button)") == 2
    assert actions.count("push(start_reheat_button)") == 1
    assert code == 0 and run["goal_met"], out + err


def test_a_press_that_never_takes_ends_not_met_with_the_reason(kb: Path) -> None:
    code, out, _ = _main("sim", "--kb", str(kb), "--json", "--max-replans", "2", "--fault",
                         "ignore:start_reheat_button:all", TASK)
    run = json.loads(out)
    assert code == 1 and not run["goal_met"] and run["status"] == "gave_up"
    assert [s["action"] for s in run["steps"]].count("push(start_reheat_button)") == 3
    assert "display1 showed nothing, where heating was predicted" in run["reason"]
    assert len(run["faults"]["happened"]) == 3  # each press that did not take
    code, out, _ = _main("sim", "--kb", str(kb), "--max-replans", "2", "--fault",
                         "ignore:start_reheat_button:all", TASK)
    assert code == 1 and "gave up: still diverging after 2 replans" in out
    assert out.rstrip().splitlines()[-1].startswith("goal NOT met")


def test_the_snapshot_after_the_press_shows_the_display_lit(kb: Path, tmp_path: Path) -> None:
    image = pytest.importorskip("PIL.Image", reason="--snapshots needs Pillow (the [sim] extra)")
    code, out, err = _main("sim", "--kb", str(kb), "--snapshots", str(tmp_path), "--fault",
                           "ignore:start_reheat_button", TASK)
    assert code == 0, out + err

    def green(name: str) -> int:  # pixels of the lit display's colour
        with image.open(tmp_path / name) as picture:
            data = picture.convert("RGB").tobytes()
        return sum(1 for i in range(0, len(data), 3)
                   if data[i + 1] > 140 and data[i] < 110 and data[i + 2] < 130)
    assert green("06-push-start_reheat_button.png") == 0  # the press did not take: dark
    assert green("07-push-start_reheat_button.png") > 20  # pressed again: lit


def test_sim_without_a_world_or_with_no_kb_there_is_bad_input(tmp_path: Path) -> None:
    code, _, err = _main("sim", TASK)
    assert code == 2 and "--world" in err and "--kb" in err and "Traceback" not in err
    code, _, err = _main("sim", "--kb", str(tmp_path / "none"), TASK)
    assert code == 2 and "no knowledge base there" in err and "Traceback" not in err
    assert not (tmp_path / "none").exists()  # kejia sim starts no KB
