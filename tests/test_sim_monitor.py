"""Execution monitoring and replanning in physics (issue 11, points 4 and 5).

``kejia sim`` stops at the step where the observed state leaves the predicted one,
replans from what it observed, and judges the goal on the observed final state; the
injected faults (a grasp that slips, a thing moved by someone else, a stuck door) are
each detected where they happen.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from kejia.workbench.cli import main

pytest.importorskip("pybullet", reason="the simulation tests need the [sim] extra: "
                    "pip install -e '.[sim]'")

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
# Two rooms; the cans are in the kitchen behind its closed door, the table is not.
KITCHEN = """\
schema: 1
rooms: [living_room, kitchen]
doors:
  - {id: kitchen_door, between: [living_room, kitchen], closed: true}
robot: {at: living_room, hands: 1}
user: {at: living_room}
furniture:
  - {id: table1, sort: table, at: living_room}
  - {id: counter1, sort: counter, at: kitchen}
objects:
  - {id: can1, sort: can, color: red, size: small, on: counter1}
  - {id: can2, sort: can, color: green, size: small, on: counter1}
"""
# The same, with a second way into the kitchen: through the hall and the pantry's door.
AROUND = KITCHEN.replace(
    "rooms: [living_room, kitchen]", "rooms: [living_room, kitchen, hall, pantry]").replace(
    "closed: true}\n", "closed: true}\n  - {between: [living_room, hall]}\n"
    "  - {between: [hall, pantry]}\n"
    "  - {id: pantry_door, between: [pantry, kitchen], closed: true}\n", 1)


def _world(tmp_path: Path, text: str = KITCHEN) -> str:
    path = tmp_path / "world.yaml"
    path.write_text(text)
    return str(path)


def _sim(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, dict[str, Any]]:
    with pytest.raises(SystemExit) as exited:
        main(["sim", "--json", *args])
    out, err = capsys.readouterr()
    assert "Traceback" not in err
    return int(exited.value.code or 0), json.loads(out)


def _actions(outcome: dict[str, Any]) -> list[str]:
    return [s["action"] for s in outcome["steps"]]


def test_a_slipped_grasp_is_seen_at_its_step_and_tried_again(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, run = _sim(capsys, "--world", _world(tmp_path), "--fault", "slip:pick_up(can1)",
                     "Put the red can on the table.")
    first = [s["action"] for s in run["plan"]["steps"]]
    slipped = first.index("pick_up(can1)") + 1
    (divergence,) = run["divergences"]
    assert divergence["step"] == slipped and divergence["faults"] == ["slip:pick_up(can1)"]
    assert "holds(holding(can1))" in divergence["predicted_not_observed"]
    assert "holds(on(can1,counter1))" in divergence["observed_not_predicted"]  # still there
    assert not run["steps"][slipped - 1]["ok"]  # the routine saw it did not hold the can
    (replanned,) = run["replans"]
    assert _actions(replanned["outcome"]) == first[slipped - 1:]  # the rest, grasp again
    assert code == 0 and run["goal_met"]
    assert "holds(on(can1,table1))" in run["final_state"]
    assert [s["action"] for s in run["steps"]].count("pick_up(can1)") == 2


def test_a_thing_moved_by_someone_else_is_seen_before_the_step_and_not_fetched(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, run = _sim(capsys, "--world", _world(tmp_path), "--fault", "move:can2:table1@3",
                     "Put every can on the table.")
    first = [s["action"] for s in run["plan"]["steps"]]
    assert any("can2" in a for a in first)
    (divergence,) = run["divergences"]
    assert divergence["step"] == 3 and divergence["before_step"]
    assert divergence["observed_not_predicted"] == ["holds(on(can2,table1))"]
    assert divergence["predicted_not_observed"] == ["holds(on(can2,counter1))"]
    (replanned,) = run["replans"]
    new = _actions(replanned["outcome"])
    assert not any("can2" in a for a in new)  # already where the task wants it
    assert len(new) < len(first) - 2
    assert len(run["steps"]) == 2 + len(new)  # steps 1-2 of the first plan, then the new one
    assert code == 0 and run["goal_met"]
    assert {"holds(on(can1,table1))", "holds(on(can2,table1))"} <= set(run["final_state"])
    assert run["faults"]["happened"] == [{"step": 3, "fault": "move:can2:table1@3"}]


def test_a_stuck_door_with_no_other_way_ends_infeasible_naming_the_door(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, run = _sim(capsys, "--world", _world(tmp_path), "--fault", "stuck:kitchen_door",
                     "Put the red can on the table.")
    (divergence,) = run["divergences"]
    assert divergence["action"] == "open(kitchen_door)" and divergence["failed"]
    assert divergence["predicted_not_observed"] == ["holds(open(kitchen_door))"]
    (replanned,) = run["replans"]
    assert replanned["learned"] == ["Do not open the kitchen door."]
    assert code == 1 and run["status"] == "infeasible" and not run["goal_met"]
    assert "kitchen door is closed" in run["reason"] and "kitchen cannot be reached" \
        in run["reason"]
    assert len(run["steps"]) == 1  # nothing is tried after it


def test_a_stuck_door_with_another_way_is_gone_around(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, run = _sim(capsys, "--world", _world(tmp_path, AROUND), "--fault",
                     "stuck:kitchen_door", "Put the red can on the table.")
    assert [s["action"] for s in run["plan"]["steps"]][0] == "open(kitchen_door)"
    (replanned,) = run["replans"]
    new = _actions(replanned["outcome"])
    assert "open(pantry_door)" in new and "open(kitchen_door)" not in new
    assert code == 0 and run["goal_met"]
    assert {"holds(on(can1,table1))", "holds(open(pantry_door))"} <= set(run["final_state"])
    assert "holds(open(kitchen_door))" not in run["final_state"]


def test_the_fallen_can_is_picked_up_from_the_floor_after_a_replan(
        capsys: pytest.CaptureFixture[str]) -> None:
    # without the taught rule the green can is taken first and the red can falls (step 1)
    code, run = _sim(capsys, "--world", str(EXAMPLES / "balance"),
                     "Put every can on the table.")
    (divergence,) = run["divergences"]
    assert divergence["step"] == 1 and "holds(fallen(red_can))" in \
        divergence["observed_not_predicted"]
    (replanned,) = run["replans"]
    assert "pick_up(red_can)" in _actions(replanned["outcome"])
    assert code == 0 and run["goal_met"]
    assert {"holds(on(red_can,table1))", "holds(on(green_can,table1))"} <= \
        set(run["final_state"])


def test_no_replans_allowed_gives_up_and_the_goal_is_judged_as_observed(
        capsys: pytest.CaptureFixture[str]) -> None:
    code, run = _sim(capsys, "--world", str(EXAMPLES / "balance"), "--max-replans", "0",
                     "Put the green can on the table.")
    assert run["status"] == "gave_up" and run["replans"] == [] and len(run["steps"]) == 1
    assert code == 1 and not run["goal_met"]  # the green can is still in the hand


def test_a_fault_that_never_comes_is_reported(capsys: pytest.CaptureFixture[str],
                                              tmp_path: Path) -> None:
    code, run = _sim(capsys, "--world", _world(tmp_path), "--fault", "move:can2:table1@99",
                     "Put the red can on the table.")
    assert code == 0 and run["divergences"] == []
    assert run["faults"]["never_happened"] == ["move:can2:table1@99"]


@pytest.mark.parametrize(("fault", "wrong"), [
    ("wobble", "is not a fault"),
    ("stuck:table1", "'table1' is no door"),
    ("slip:pick_up(ghost)", "'ghost' is no object"),
    ("move:can2:nowhere@3", "'nowhere' is no room"),
    ("move:can2:table1@0", "steps count from 1"),
    ("move:can2:table1", "is not a fault"),
    ("ignore:can1", "'can1' is no button"),
])
def test_a_bad_fault_exits_2_with_what_is_wrong_and_the_forms(
        capsys: pytest.CaptureFixture[str], tmp_path: Path, fault: str, wrong: str) -> None:
    with pytest.raises(SystemExit) as exited:
        main(["sim", "--world", _world(tmp_path), "--fault", fault, "Go to the kitchen."])
    _, err = capsys.readouterr()
    assert exited.value.code == 2 and wrong in err and "Traceback" not in err
    assert "slip:pick_up(THING)" in err and "move:THING:PLACE@STEP" in err \
        and "stuck:DOOR" in err and "ignore:BUTTON" in err


def test_the_scene_takes_the_commands_word_over_the_world_files_defaults(
        capsys: pytest.CaptureFixture[str]) -> None:
    # the arena's file puts the sponge on the side table; the command says the desk
    code, run = _sim(capsys, "--world", str(EXAMPLES / "gpsr_arena"),
                     "Bring me the sponge from the desk.")
    assert [s["action"] for s in run["steps"]][:2] == ["goto(desk)", "pick_up(sponge)"]
    assert run["divergences"] == [] and code == 0 and run["goal_met"]
    assert "holds(with(sponge,user))" in run["final_state"]


def test_a_can_made_to_fall_by_someone_else_is_seen_and_picked_up_from_the_floor(
        capsys: pytest.CaptureFixture[str]) -> None:
    falling = ("An object will fall if it is on the sticking-out end of a board and there "
               "is nothing on the other end of the board.")
    # the taught plan keeps both cans up, but someone takes the counterweight first
    code, run = _sim(capsys, "--world", str(EXAMPLES / "balance"), "--teach", falling,
                     "--teach", "Nothing may fall.", "--fault", "move:green_can:table1@1",
                     "Put every can on the table.")
    (divergence,) = run["divergences"]
    assert divergence["step"] == 1 and divergence["before_step"]
    assert "holds(fallen(red_can))" in divergence["observed_not_predicted"]
    (replanned,) = run["replans"]
    assert _actions(replanned["outcome"]) == ["pick_up(red_can)", "put_on(red_can,table1)"]
    assert code == 0 and run["goal_met"]
    assert {"holds(on(red_can,table1))", "holds(on(green_can,table1))"} <= \
        set(run["final_state"])


def test_a_thing_taken_from_the_hand_is_fetched_again_where_it_was_put(
        capsys: pytest.CaptureFixture[str]) -> None:
    # in the arena, someone takes the sponge out of the robot's hand to the dining table
    code, run = _sim(capsys, "--world", str(EXAMPLES / "gpsr_arena"), "--fault",
                     "move:sponge:dining_table@3", "Bring me the sponge.")
    (divergence,) = run["divergences"]
    assert divergence["step"] == 3 and divergence["before_step"]
    assert divergence["predicted_not_observed"] == ["holds(holding(sponge))"]
    (replanned,) = run["replans"]
    assert _actions(replanned["outcome"])[:2] == ["goto(dining_table)", "pick_up(sponge)"]
    assert all(s["ok"] for s in run["steps"])  # put where the robot can reach it
    assert code == 0 and run["goal_met"] and "holds(with(sponge,user))" in run["final_state"]


def test_a_press_that_does_not_take_is_seen_at_its_step_and_pressed_again(
        capsys: pytest.CaptureFixture[str]) -> None:
    code, run = _sim(capsys, "--world", str(EXAMPLES / "microwave"), "--fault",
                     "ignore:start_button", "Put the cup on the counter and push the button.")
    first = [s["action"] for s in run["plan"]["steps"]]
    pressed = first.index("push(start_button)") + 1
    (divergence,) = run["divergences"]
    assert divergence["step"] == pressed and divergence["faults"] == ["ignore:start_button"]
    assert divergence["predicted_not_observed"] == ["holds(pushed(start_button))"]
    assert not run["steps"][pressed - 1]["ok"]  # the routine saw the cap spring back
    (replanned,) = run["replans"]
    assert _actions(replanned["outcome"]) == ["push(start_button)"]
    assert code == 0 and run["goal_met"]
    assert {"holds(pushed(start_button))", "holds(on(cup1,counter1))"} <= set(run["final_state"])
    assert run["faults"]["happened"] == [{"step": pressed, "fault": "ignore:start_button"}]


def test_a_thing_the_command_puts_among_bigger_ones_and_a_person_at_a_beacon_go_as_planned(
        capsys: pytest.CaptureFixture[str]) -> None:
    # The chips, said to be on the end table, stand in its row beside the tray, the basket
    # and the bag (before, a row by count overlapped them and the basket landed on the
    # chips); the exit's marker lies clear of the wall (before, the base touched it there).
    code, run = _sim(capsys, "--world", str(EXAMPLES / "gpsr_arena"),
                     "Bring to Robin at the exit the potato chips from the end table")
    assert _actions(run) == ["goto(end_table)", "pick_up(potato_chips)", "goto(exit)",
                             "hand_over(potato_chips,robin)"]
    assert run["divergences"] == [] and all(s["ok"] for s in run["steps"])
    assert code == 0 and run["goal_met"]


def test_a_person_the_command_places_is_observed_where_the_command_said(
        capsys: pytest.CaptureFixture[str]) -> None:
    # Francis at the sink: before, a later crowd spot of the desk (people that many apart)
    # lay on the sink's first one, and Francis was observed at the desk.
    code, run = _sim(capsys, "--world", str(EXAMPLES / "gpsr_arena"),
                     "Give to Francis at the sink the cereal from the side table")
    assert run["divergences"] == [] and code == 0 and run["goal_met"]
    assert "holds(with(cereal,francis))" in run["final_state"]


def test_a_thing_named_by_where_it_was_is_fetched_from_where_someone_moved_it(
        capsys: pytest.CaptureFixture[str]) -> None:
    # "from the desk" says which sponge at time 0 of the world first planned in; before,
    # the replan read it at the observed time 0, where no sponge is on the desk: no plan.
    code, run = _sim(capsys, "--world", str(EXAMPLES / "gpsr_arena"), "--fault",
                     "move:sponge:side_table@2", "Bring me the sponge from the desk.")
    (divergence,) = run["divergences"]
    assert divergence["step"] == 2 and divergence["before_step"]
    (replanned,) = run["replans"]
    assert _actions(replanned["outcome"])[:2] == ["goto(side_table)", "pick_up(sponge)"]
    assert code == 0 and run["goal_met"]
    assert "holds(with(sponge,user))" in run["final_state"]


def test_every_can_behind_a_stuck_door_is_infeasible_naming_the_door(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    # Before, the "every" goal (a negated auxiliary) had no relaxed reading, and the replan
    # ended as "no plan within 30 steps".
    code, run = _sim(capsys, "--world", _world(tmp_path), "--fault", "stuck:kitchen_door",
                     "Put every can on the table.")
    (divergence,) = run["divergences"]
    assert divergence["action"] == "open(kitchen_door)" and divergence["failed"]
    assert code == 1 and run["status"] == "infeasible" and not run["goal_met"]
    assert "kitchen door is closed" in run["reason"] and "kitchen cannot be reached" \
        in run["reason"]


def test_every_can_behind_a_stuck_door_with_another_way_is_fetched_around(
        capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    code, run = _sim(capsys, "--world", _world(tmp_path, AROUND), "--fault",
                     "stuck:kitchen_door", "Put every can on the table.")
    assert code == 0 and run["goal_met"]
    assert {"holds(on(can1,table1))", "holds(on(can2,table1))"} <= set(run["final_state"])


def test_a_person_at_furniture_by_a_corner_stands_clear_of_its_neighbour(
        capsys: pytest.CaptureFixture[str]) -> None:
    # Francis beside the dishwasher stood in the storage table by the kitchen's corner: the
    # noodles and the fork were read as on Francis.
    code, run = _sim(capsys, "--world", str(EXAMPLES / "gpsr_arena"),
                     "Take the noodles from the storage table and deliver it to Francis at "
                     "the dishwasher")
    assert run["divergences"] == [] and code == 0 and run["goal_met"]
    assert "holds(with(noodles,francis))" in run["final_state"]
