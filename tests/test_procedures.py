"""Procedures (issue 12): a task taught as the known actions it is done with, in order.

"To heat food, open the door of the microwave, put the food in the microwave, close the door
and press the start button." (rules/transform/procedures.yaml) is kept in the KB as one
fact, procedure(heat(X),steps(open(Y),…),achieves(hot(X))): shown, exported and forgotten
like any sentence; a step the robot cannot do is refused with its word and position; the
fact is a macro task for the planner (planner/macros.py, taught_macros).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kejia.workbench.cli import main

WORLD = str(Path(__file__).resolve().parent.parent / "examples" / "microwave" / "breakfast.yaml")
PROCEDURE = ("To heat food, open the door of the microwave, put the food in the microwave, "
             "close the door and press the start button.")
MANUAL = ("If you press the start button when the door of the microwave is closed, the "
          "microwave will heat.", "Pressing the pause button stops the heating.",
          "You can open the door of the microwave only if the microwave is not heating.",
          "Food in the microwave becomes hot while the microwave is heating.")
PAPER = ["goto(counter1)", "open(microwave_door)", "pick_up(milk1)", "put_in(milk1,microwave1)",
         "close(microwave_door)", "push(start_reheat_button)", "push(pause_cancel_button)",
         "open(microwave_door)", "pick_up(milk1)", "goto(living_room)", "hand_over(milk1,user)"]


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as exited:
        main(list(argv))
    out, err = capsys.readouterr()
    return int(exited.value.code), out, err


def test_a_taught_procedure_is_shown_exported_and_forgotten(capsys, tmp_path):
    kb = str(tmp_path / "kb")
    code, out, _ = run(capsys, "teach", "--kb", kb, "--world", WORLD, PROCEDURE)
    fact = "procedure(heat(X),steps(open(Y),put_in(X,Z),close(Y),push(U)),achieves(hot(X)))"
    assert code == 0 and fact in out
    _, shown, _ = run(capsys, "kb", "show", "--kb", kb)
    assert f"{fact} :- microwave(Z), door(Y), door_of(Y,Z), start_button(U), food(X)." in shown
    _, exported, _ = run(capsys, "kb", "export", "--kb", kb)
    assert fact in exported
    run(capsys, "kb", "forget", "--kb", kb, "1")
    _, exported, _ = run(capsys, "kb", "export", "--kb", kb)
    assert "procedure(" not in exported


def test_a_step_the_robot_cannot_do_is_refused_with_its_word_and_position(capsys, tmp_path):
    kb = str(tmp_path / "kb")
    code, out, err = run(capsys, "teach", "--kb", kb, "--world", WORLD,
                         PROCEDURE.replace("close the door", "find the food"))
    said = out + err
    assert code != 0 and "step 3 of the procedure, 'find', is no action" in said
    assert "1:78:" in said  # line and column of 'find' in the sentence
    _, exported, _ = run(capsys, "kb", "export", "--kb", kb)
    assert "procedure(" not in exported


def test_after_the_manual_and_the_procedure_the_breakfast_is_the_papers_order(capsys):
    teach = [arg for s in (*MANUAL, PROCEDURE) for arg in ("--teach", s)]
    code, out, _ = run(capsys, "plan", "--json", "--world", WORLD, *teach,
                       "Heat the milk and bring it to me.")
    result = json.loads(out)
    assert code == 0 and [s["action"] for s in result["steps"]] == PAPER
    # the JSON says how it was found: through the procedure, by the hierarchical planner;
    # its four steps are steps 2, 4, 5 and 6 of the plan, the rest the planner's
    assert result["method"] == "hierarchical"
    (used,) = result["procedures"]
    assert used["task"] == "heat(milk1)" and used["sentence"] == PROCEDURE
    assert used["steps"] == [{"action": "open(microwave_door)", "t": 2},
                             {"action": "put_in(milk1,microwave1)", "t": 4},
                             {"action": "close(microwave_door)", "t": 5},
                             {"action": "push(start_reheat_button)", "t": 6}]


def _translation(text: str):  # noqa: ANN202 - a Translation of one procedure fact
    from clingo import ast

    from kejia.transform.engine import EmittedRule, Provenance, Transformer, Translation
    from kejia.transform.ruleset import load_rules
    from kejia.transform.terms import rule_from_ast

    drs = Transformer(load_rules([])).drs(PROCEDURE)[0]
    parsed: list = []
    ast.parse_string(text, parsed.append)
    rule = rule_from_ast(parsed[1])
    return Translation(drs, (EmittedRule(rule, text, Provenance(PROCEDURE, "t", "t")),))


def test_a_taught_procedure_is_a_macro_task_for_the_planner():
    from kejia.planner.macros import taught_macros
    from kejia.planner.substrate import default_substrate
    from kejia.transform.engine import Transformer
    from kejia.transform.ruleset import load_rules

    substrate = default_substrate()
    taught = Transformer(load_rules([])).translate(PROCEDURE)
    macros = taught_macros(taught, substrate)
    assert macros is not None and macros.task("fetch") is not None  # the written ones too
    heat = macros.task("heat")
    assert heat is not None and heat.parameters == ("X",) and heat.origin == "taught"
    (method,) = heat.methods
    assert method.subtasks == ("open(Y)", "put_in(X,Z)", "close(Y)", "push(U)")
    assert method.effects == ("hot(X)",)
    assert method.where[0] == "wanted(hot(X))" and "food(X)" in method.where
    assert "door_of(Y,Z)" in method.where and "start_button(U)" in method.where
    assert taught_macros([], substrate) is None  # nothing taught: the planner reads its own


def test_a_procedure_step_the_substrate_does_not_know_is_refused_with_the_sentence():
    from kejia.planner.macros import MacroError, taught_macros
    from kejia.planner.substrate import default_substrate

    wrong = _translation("procedure(heat(X),steps(open(Y),dance(X)),achieves(hot(X))) :- "
                         "food(X), door(Y).")
    with pytest.raises(MacroError) as refused:
        taught_macros([wrong], default_substrate())
    said = str(refused.value)
    assert "To heat food" in said and "'dance(X)'" in said and "no action of the substrate" in said
