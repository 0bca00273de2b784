"""A new request arriving during execution (issue 11, point 5: ``request:"TASK"@STEP``).

Execution stops before the step, what is left of the first task is planned together with
the new request from the observed state (both goals at once), and both are judged on the
observed final state; a request that makes the joint task impossible ends infeasible
with the reason, naming the request.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from kejia.transform.engine import Transformer
from kejia.transform.ruleset import load_rules
from kejia.workbench.cli import main
from kejia.workbench.dialogue.joint_request import conjoined

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def _sim(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, dict[str, Any], str]:
    with pytest.raises(SystemExit) as exited:
        main(["sim", *args])
    out, err = capsys.readouterr()
    assert "Traceback" not in err
    code = int(exited.value.code or 0)
    return code, json.loads(out) if "--json" in args and out else {}, out + err


def test_two_tasks_goals_are_conjoined_not_either_one() -> None:
    transformer = Transformer(load_rules([]))
    one = transformer.translate("Bring me the book.")
    other = transformer.translate("Put the cup on the table.")
    (joined, rest) = conjoined([*one, *other])
    goals = [r.text for r in joined.rules if r.text.startswith("goal :-")]
    # one goal rule, with both tasks' conditions and their variables kept apart
    assert goals == ["goal :- holds(with(X_0,user),lasttime), book(X_0), "
                     "holds(on(X_1,Y_1),lasttime), cup(X_1), table(Y_1)."]
    assert [r.text for r in joined.rules].count(":- not goal.") == 1
    assert not any("goal" in r.text for r in rest.rules)


def test_knowledge_and_a_single_task_are_left_as_they_are() -> None:
    transformer = Transformer(load_rules([]))
    task = transformer.translate("Bring me the book.")
    rule = transformer.translate("Nothing may fall.")
    assert conjoined([*rule, *task]) == [*rule, *task]


pybullet = pytest.importorskip("pybullet", reason="the simulation tests need the [sim] "
                               "extra: pip install -e '.[sim]'")


def test_a_new_request_is_planned_with_what_is_left_and_both_goals_are_met(
        capsys: pytest.CaptureFixture[str]) -> None:
    code, run, _ = _sim(capsys, "--json", "--world", str(EXAMPLES / "gpsr_arena"),
                        "--fault", 'request:"Put the apple on the desk."@3',
                        "Bring me the sponge.")
    first = [s["action"] for s in run["plan"]["steps"]]
    executed = [s["action"] for s in run["steps"]]
    assert executed[:2] == first[:2]  # the first plan until the request came
    (divergence,) = run["divergences"]
    assert divergence["step"] == 3 and divergence["before_step"]
    assert divergence["requests"] == ["Put the apple on the desk."]
    assert run["requests"] == ["Put the apple on the desk."]
    (replanned,) = run["replans"]
    assert replanned["after_step"] == 2
    new = [s["action"] for s in replanned["outcome"]["steps"]]
    assert new == executed[2:]
    assert "hand_over(sponge,user)" in new and "put_on(apple,desk)" in new
    assert "pick_up(sponge)" not in new  # still in the hand: planned from what was observed
    assert code == 0 and run["goal_met"]
    final = set(run["final_state"])
    assert {"holds(with(sponge,user))", "holds(on(apple,desk))"} <= final


def test_the_run_says_the_request_and_judges_both_goals(
        capsys: pytest.CaptureFixture[str]) -> None:
    code, _, out = _sim(capsys, "--world", str(EXAMPLES / "balance"),
                        "--teach", "An object will fall if it is on the sticking-out end of "
                        "a board and there is nothing on the other end of the board.",
                        "--teach", "Nothing may fall.",
                        "--fault", 'request:"Bring me the red can."@3',
                        "Put the green can on the table.")
    assert code == 0
    assert "new request before step 3: Bring me the red can." in out
    assert "goals of both tasks met in the observed state" in out


def test_a_request_that_makes_the_joint_task_impossible_ends_infeasible_naming_it(
        capsys: pytest.CaptureFixture[str]) -> None:
    code, run, _ = _sim(capsys, "--json", "--world", str(EXAMPLES / "two_beers"),
                        "--teach", "Do not open the kitchen door.",
                        "--fault", 'request:"Go to the kitchen."@2', "Bring me a beer.")
    assert code == 1 and run["status"] == "infeasible" and not run["goal_met"]
    assert run["reason"].startswith("the new request 'Go to the kitchen.'")
    assert "kitchen door" in run["reason"]
    assert len(run["steps"]) == 1  # stopped where the request came


def test_a_request_past_the_end_never_happens(capsys: pytest.CaptureFixture[str]) -> None:
    code, run, _ = _sim(capsys, "--json", "--world", str(EXAMPLES / "balance"),
                        "--fault", 'request:"Bring me the red can."@9',
                        "Put the red can on the table.")
    assert code == 0 and run["faults"]["never_happened"] == ['request:"Bring me the red can."@9']
    assert not run["requests"]


@pytest.mark.parametrize(("fault", "said"), [
    ('request:"The can is red."@2', "is not a task"),
    ("request:@2", "say the request"),
    ('request:"Bring me the can."@0', "steps count from 1"),
    ('request:"Bring me the zorkle."@2', "is no sentence"),
])
def test_a_bad_request_exits_2_saying_what_is_wrong(capsys: pytest.CaptureFixture[str],
                                                    fault: str, said: str) -> None:
    code, _, out = _sim(capsys, "--world", str(EXAMPLES / "balance"), "--fault", fault,
                        "Put the green can on the table.")
    assert code == 2 and said in out
