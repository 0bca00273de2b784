"""Plans through taught procedures (issue 12): "Heat the milk." goes through "To heat food, …".

A procedure taught in a sentence is a macro task of the request (request.py calls
planner/macros.taught_macros); the macro level wants the taught fluent it achieves
(hot), `auto` tries it for one thing, and the refinement does the procedure's steps in
their order with what they leave out between them (a goto, a pick-up). A state that
starts a step after its conditions (hot while heating) is waited for, not filled with a
walk; the plan says which procedure it went through; before the manual, the reason for
"impossible" names the thing in words.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from kejia.kb.world import load_world
from kejia.planner import hierarchical
from kejia.planner.compose import DELAYED, compose
from kejia.planner.hier_compile import wanted_rules
from kejia.planner.outcomes import Plan
from kejia.planner.substrate import default_substrate
from kejia.transform.engine import Transformer
from kejia.transform.ruleset import load_rules
from kejia.workbench.cli import main
from kejia.workbench.dialogue import request
from kejia.workbench.dialogue.request import plan_request
from kejia.workbench.world_words import rules_for
from tests.microwave_case import EFFECT, HOT, ONLY_IF, PAUSE, PROCEDURE, WORLD

# the same procedure with a step nobody needs first: a plan through it presses pause
ODD = ("To heat food, press the pause button, open the door of the microwave, put the food "
       "in the microwave, close the door and press the start button.")
MANUAL = (EFFECT, PAUSE, ONLY_IF, HOT, PROCEDURE)
HEATED = ["goto(counter1)", "open(microwave_door)", "pick_up(milk1)",
          "put_in(milk1,microwave1)", "close(microwave_door)", "push(start_reheat_button)"]


def _plan(task: str, *taught: str, strategy: str = "auto"):  # noqa: ANN202 - an outcome
    world = load_world(WORLD)
    transformer = Transformer(rules_for(load_rules([]), world))
    return plan_request(transformer, world, task, taught, strategy=strategy)


def _actions(outcome: object) -> list[str]:
    assert isinstance(outcome, Plan), outcome
    return [s.action for s in outcome.steps]


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str]:
    with pytest.raises(SystemExit) as exited:
        main(list(argv))
    out, _ = capsys.readouterr()
    return int(exited.value.code), out


def test_the_request_plans_through_a_taught_procedure_and_says_so():
    found = _plan("Heat the milk.", *MANUAL)
    # the procedure's four steps in its order, the goto and the pick-up between them, and
    # a wait: the milk is hot a step after the heating starts
    assert _actions(found) == [*HEATED, "wait"]
    assert isinstance(found, Plan) and found.method == "hierarchical"
    (used,) = found.procedures
    assert used.task == "heat(milk1)" and used.sentence == PROCEDURE
    assert used.steps == (("open(microwave_door)", 2), ("put_in(milk1,microwave1)", 4),
                          ("close(microwave_door)", 5), ("push(start_reheat_button)", 6))


def test_without_the_taught_macros_hook_the_procedure_changes_nothing(monkeypatch):
    # request.py gives the planner the taught procedures (taught_macros): without it the
    # plan is flat and goes through no procedure
    monkeypatch.setattr(request, "taught_macros", lambda taught, substrate, macros: macros)
    found = _plan("Heat the milk.", *MANUAL)
    assert isinstance(found, Plan) and found.method == "flat" and found.procedures == ()


def test_a_plan_through_the_procedure_does_its_steps_even_one_flat_would_leave_out():
    taught = (EFFECT, HOT, ODD)
    through = _actions(_plan("Heat the milk.", *taught, strategy="hierarchical"))
    flat = _actions(_plan("Heat the milk.", *taught, strategy="flat"))
    assert "push(pause_cancel_button)" in through and "push(pause_cancel_button)" not in flat
    marks = ["push(pause_cancel_button)", "open(microwave_door)", "put_in(milk1,microwave1)",
             "close(microwave_door)", "push(start_reheat_button)"]
    assert [a for a in through if a in marks] == marks  # in the procedure's order
    assert len(flat) < len(through)  # the flat planner does what is shortest instead
    # auto, for a small goal: the procedure is one way, the shorter plan is kept
    assert _actions(_plan("Heat the milk.", *taught)) == flat


def test_two_foods_are_heated_together_when_that_is_shorter_than_the_procedure_twice():
    together = _plan("Heat the milk and the bread.", *MANUAL)
    assert isinstance(together, Plan) and together.method == "flat"
    assert len(together.steps) == 9 and together.procedures == ()
    assert _actions(together).count("push(start_reheat_button)") == 1  # both in at once
    each = _plan("Heat the milk and the bread.", *MANUAL, strategy="hierarchical")
    assert isinstance(each, Plan) and sorted(u.task for u in each.procedures) == [
        "heat(bread1)", "heat(milk1)"]
    assert len(each.steps) > 9


def test_a_procedure_taught_for_food_heats_the_bread_and_the_papers_breakfast():
    bread = _plan("Heat the bread.", *MANUAL)
    assert isinstance(bread, Plan) and [u.task for u in bread.procedures] == ["heat(bread1)"]
    assert _actions(bread)[-2:] == ["push(start_reheat_button)", "wait"]
    breakfast = _plan("Heat the milk and bring it to me.", *MANUAL)
    assert _actions(breakfast) == [*HEATED, "push(pause_cancel_button)", "open(microwave_door)",
                                   "pick_up(milk1)", "goto(living_room)",
                                   "hand_over(milk1,user)"]
    assert isinstance(breakfast, Plan) and breakfast.method == "hierarchical"


def test_the_macro_level_wants_the_taught_fluents_of_the_goal():
    world = load_world(WORLD)
    transformer = Transformer(rules_for(load_rules([]), world))
    goal = transformer.translate("Heat the milk.")
    substrate = default_substrate()
    assert not any(r.startswith("wanted(hot(") for r in wanted_rules(goal, substrate))
    rules = wanted_rules(goal, substrate, {"hot": 1})
    assert "wanted(hot(X1)) :- kejia_wanted_hot(X1)." in rules
    assert any(r.startswith("kejia_wanted_hot(") for r in rules)


def test_auto_tries_the_hierarchical_planner_only_when_a_procedure_achieves_the_goal():
    from kejia.planner.macros import taught_macros

    world = load_world(WORLD)
    transformer = Transformer(rules_for(load_rules([]), world))
    substrate = default_substrate()
    macros = taught_macros(transformer.translate(PROCEDURE), substrate)
    assert macros is not None
    assert hierarchical.achieves(macros, transformer.translate("Heat the milk."))
    assert not hierarchical.achieves(macros, transformer.translate("Bring me the milk."))
    written = replace(macros, tasks=tuple(t for t in macros.tasks if t.name != "heat"))
    assert not hierarchical.achieves(written, transformer.translate("Heat the milk."))
    # a task no procedure is for is planned as before: flat, for one thing
    brought = _plan("Bring me the milk.", *MANUAL)
    assert isinstance(brought, Plan) and brought.method == "flat"


def test_waiting_is_offered_only_when_a_taught_state_starts_a_step_later():
    transformer = Transformer(load_rules([]))
    delayed = compose(transformer.translate(HOT))
    assert DELAYED in delayed.base
    # an action's effect and its frame axiom are immediate: no wait
    assert DELAYED not in compose(transformer.translate(EFFECT)).base
    # without the rule of hot, no plan waits (the heating starts at once)
    found = _plan("Heat the milk and bring it to me.", EFFECT, PAUSE, ONLY_IF)
    assert not isinstance(found, Plan)  # nothing makes the milk hot
    world = Path(__file__).resolve().parent.parent / "examples" / "microwave" / "world.yaml"
    home = load_world(world)
    plain = plan_request(Transformer(rules_for(load_rules([]), home)), home, "Push the button.")
    assert _actions(plain) == ["goto(counter1)", "push(start_button)"]


def test_before_the_manual_the_reason_names_the_milk_in_words(capsys):
    code, out = run(capsys, "plan", "--json", "--world", str(WORLD),
                    "Heat the milk and bring it to me.")
    result = json.loads(out)
    assert code == 1 and result["status"] == "infeasible"
    assert result["reason"] == ("I cannot heat the milk and bring it to you: no action of "
                                "mine makes the milk hot.")


def test_the_text_and_why_cite_the_procedure_and_its_manual_line(capsys, tmp_path):
    manual = Path(__file__).resolve().parent.parent / "examples" / "microwave" / "manual.txt"
    kb = str(tmp_path / "kb")
    code, _ = run(capsys, "read", "--kb", kb, "--world", str(WORLD), str(manual))
    assert code == 0
    heading = 1 + manual.read_text(encoding="utf-8").splitlines().index("To heat food:")
    code, out = run(capsys, "ask", "--kb", kb, "Heat the milk.", "Why?")
    assert code == 0 and "  7. wait" in out
    assert (f"Planned by the procedure 'To heat food' (manual.txt:{heading}) for "
            "heat(milk1): steps 2, 4, 5 and 6.") in out
    assert (f"{PROCEDURE}  (manual.txt:{heading})\n      the plan follows it for heat(milk1): "
            "its steps 2, 4, 5 and 6") in out
    code, out = run(capsys, "plan", "--world", str(WORLD),
                    *(a for s in MANUAL for a in ("--teach", s)), "Heat the milk.")
    assert code == 0 and "hierarchical" in out
    assert "planned by the procedure 'To heat food' for heat(milk1): steps 2, 4, 5 and 6" in out


def test_in_physics_the_wait_is_a_step_that_moves_nothing(capsys):
    pytest.importorskip("pybullet")
    teach = [a for s in MANUAL for a in ("--teach", s)]
    code, out = run(capsys, "sim", "--world", str(WORLD), *teach, "Heat the milk.")
    assert code == 0 and "7. wait: ok" in out and "goal met in the observed state" in out
