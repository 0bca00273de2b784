"""Action descriptions taught as sentences, and planning with them (issue 12).

The world is examples/microwave/breakfast.yaml: the KeJia paper's microwave oven, whose
buttons the robot knows nothing about until it is told what they do.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kejia.workbench.cli import main

WORLD = str(Path(__file__).resolve().parent.parent / "examples" / "microwave" / "breakfast.yaml")
START = ("If you press the start button when the door of the microwave is closed, the "
         "microwave will heat.")
PAUSE = "Pressing the pause button stops the heating."
ONLY_IF = "You can open the door of the microwave only if the microwave is not heating."
HOT = "Food in the microwave becomes hot while the microwave is heating."
MANUAL = (START, PAUSE, ONLY_IF, HOT)


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str]:
    with pytest.raises(SystemExit) as exited:
        main(list(argv))
    out, _ = capsys.readouterr()
    return int(exited.value.code), out


def plan(capsys: pytest.CaptureFixture[str], task: str, *taught: str) -> tuple[int, dict]:
    teach = [arg for sentence in taught for arg in ("--teach", sentence)]
    code, out = run(capsys, "plan", "--json", "--world", WORLD, *teach, task)
    return code, json.loads(out)


def actions(result: dict) -> list[str]:
    return [step["action"] for step in result["steps"]]


def test_before_the_manual_heating_the_milk_is_impossible_and_says_why(capsys):
    code, result = plan(capsys, "Heat the milk and bring it to me.")
    assert code == 1 and result["status"] == "infeasible"
    assert "no action of mine makes the milk hot" in result["reason"]


def test_after_the_manual_the_plan_is_the_papers(capsys):
    # the paper: open the door, put the food in, close the door, press Start/Re-heat, press
    # Pause/Cancel to stop, open the oven, bring the heated food to the user
    code, result = plan(capsys, "Heat the milk and bring it to me.", *MANUAL)
    assert code == 0 and result["status"] == "plan"
    assert actions(result) == [
        "goto(counter1)", "open(microwave_door)", "pick_up(milk1)", "put_in(milk1,microwave1)",
        "close(microwave_door)", "push(start_reheat_button)", "push(pause_cancel_button)",
        "open(microwave_door)", "pick_up(milk1)", "goto(living_room)", "hand_over(milk1,user)"]
    assert {"holds(hot(milk1))", "holds(with(milk1,user))"} <= set(result["final_state"])
    assert "holds(heating(microwave1))" not in result["final_state"]  # paused


def test_without_the_precondition_the_door_is_opened_while_it_heats(capsys):
    _, result = plan(capsys, "Heat the milk and bring it to me.", START, PAUSE, HOT)
    assert "push(pause_cancel_button)" not in actions(result)


def test_the_prohibition_form_of_the_precondition_forbids_the_same(capsys):
    while_ = "Do not open the door of the microwave while the microwave is heating."
    _, result = plan(capsys, "Heat the milk and bring it to me.", START, PAUSE, HOT, while_)
    assert "push(pause_cancel_button)" in actions(result)


def test_heating_goes_on_after_the_press_until_something_ends_it(capsys):
    # the frame axiom the effect rule brings: heating holds after the step that started it
    _, result = plan(capsys, "Heat the milk.", START, HOT)
    steps = result["steps"]
    pressed = actions(result).index("push(start_reheat_button)")
    assert pressed < len(steps) - 1  # a step after the press, for the milk to get hot
    assert "holds(heating(microwave1))" in result["final_state"]
    assert "holds(hot(milk1))" in result["final_state"]


def test_a_rule_taught_for_food_applies_to_the_bread(capsys):
    code, result = plan(capsys, "Heat the bread.", START, HOT)
    assert code == 0 and "put_in(bread1,microwave1)" in actions(result)
    assert "holds(hot(bread1))" in result["final_state"]


def test_an_appliance_door_is_opened_before_something_goes_in(capsys):
    code, result = plan(capsys, "Put the milk in the microwave.")
    assert code == 0
    assert actions(result).index("open(microwave_door)") < actions(result).index(
        "put_in(milk1,microwave1)")


def test_the_kb_shows_the_frame_axiom_and_forgetting_removes_it(capsys, tmp_path):
    kb = str(tmp_path / "kb")
    code, _ = run(capsys, "teach", "--kb", kb, "--world", WORLD, START)
    assert code == 0
    frame = "holds(heating(X),T) :- holds(heating(X),T-1), not ends(heating(X),T)."
    _, shown = run(capsys, "kb", "show", "--kb", kb)
    assert frame in shown
    _, exported = run(capsys, "kb", "export", "--kb", kb)
    assert frame in exported
    run(capsys, "kb", "forget", "--kb", kb, "1")
    _, exported = run(capsys, "kb", "export", "--kb", kb)
    # no rule of heating is left (the world's shows/3 fact still names it as a display's state)
    assert frame not in exported and "holds(heating(" not in exported


# --- the other wordings of a manual (issue 12, the manual side) ---------------------------
PAPER = ["goto(counter1)", "open(microwave_door)", "pick_up(milk1)",
         "put_in(milk1,microwave1)", "close(microwave_door)", "push(start_reheat_button)",
         "push(pause_cancel_button)", "open(microwave_door)", "pick_up(milk1)",
         "goto(living_room)", "hand_over(milk1,user)"]


def test_make_the_milk_hot_is_the_heating_task(capsys):
    # before the manual, as impossible as "Heat the milk." and for the same reason
    code, result = plan(capsys, "Make the milk hot and bring it to me.")
    assert code == 1 and "no action of mine makes the milk hot" in result["reason"]
    code, result = plan(capsys, "Make the milk hot and bring it to me.", *MANUAL)
    assert code == 0 and actions(result) == PAPER


@pytest.mark.parametrize("wording", [
    # the start button: 'when' first; the purpose; the button's appliance (control_of)
    ("When you press the start button when the door of the microwave is closed, the "
     "microwave will heat.", PAUSE),
    ("The microwave starts heating when you press the start button when the door of the "
     "microwave is closed.",
     "The microwave stops heating when you press the pause button."),
    (START, "Press the pause button to stop heating."),
])
def test_a_manuals_other_wordings_give_the_papers_plan(capsys, wording):
    code, result = plan(capsys, "Heat the milk and bring it to me.", *wording, ONLY_IF, HOT)
    assert code == 0 and actions(result) == PAPER


def test_only_if_and_forbids_opening_while_either_state_fails(capsys):
    # "only if A and B": the door stays shut while the microwave heats (A fails), and the
    # robot cannot open it at all while it is locked (B fails; nothing unlocks it here)
    both = ("You can open the door of the microwave only if the microwave is not heating "
            "and the door is not locked.")
    code, result = plan(capsys, "Heat the milk and bring it to me.", START, PAUSE, both, HOT)
    assert code == 0 and actions(result) == PAPER
    closed = ("You can open the door of the microwave only if the microwave is not heating "
              "and the door is closed.")  # it is closed before it is opened: as ONLY_IF
    code, result = plan(capsys, "Heat the milk and bring it to me.", START, PAUSE, closed, HOT)
    assert code == 0 and actions(result) == PAPER
    never = ("You can open the door of the microwave only if the microwave is not heating "
             "and the door is open.")  # opening needs it open first: never possible
    teach = [a for sentence in (START, PAUSE, never, HOT) for a in ("--teach", sentence)]
    code, out = run(capsys, "plan", "--json", "--max-steps", "10", "--world", WORLD, *teach,
                    "Heat the milk.")
    assert code == 1 and json.loads(out)["status"] in ("infeasible", "unknown")

def test_press_the_start_button_to_start_heating_heats_the_buttons_appliance(capsys):
    # what heats is what the button is a control of (control_of in the world); the
    # sentence sets no condition on the door, so the robot leaves it open
    code, result = plan(capsys, "Heat the milk and bring it to me.",
                        "Press the start button to start heating.",
                        "Press the pause button to stop heating.", ONLY_IF, HOT)
    assert code == 0 and "close(microwave_door)" not in actions(result)
    assert actions(result)[4] == "push(start_reheat_button)"
    assert "holds(heating(microwave1))" in result["final_state"]
