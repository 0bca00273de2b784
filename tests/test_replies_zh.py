"""Issue 13 point 4: why a task is impossible, the procedure a plan follows, "no plan
within N steps" and "which one do you mean?" are said in the dialogue's language, from
the templates of rules/replies/ (the planner gives them as data); the English is as it was.
"""

from __future__ import annotations

from pathlib import Path

from kejia.planner.outcomes import Infeasible, NoPlanWithin
from kejia.workbench.dialogue.templates import reason_said, replies
from kejia.workbench.read_command import read_manual

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
MICROWAVE = EXAMPLES / "microwave"
BREAKFAST = MICROWAVE / "breakfast.yaml"
HEAT_ZH, HEAT_EN = "把牛奶加热，然后拿给我。", "Heat the milk and bring it to me."


def test_an_impossible_task_is_said_in_chinese_and_in_english_as_before(fresh_session):
    session = fresh_session(BREAKFAST)
    zh = session.say(HEAT_ZH)
    assert zh.kind == "infeasible"
    assert zh.text == "我做不到：我没有任何动作能让牛奶变热。"
    assert isinstance(zh.outcome, Infeasible)
    assert zh.outcome.unmade == (("milk", "hot"),)  # the reason as data
    # the plan JSON keeps the English reason
    assert zh.to_json()["outcome"]["reason"] == (
        "I cannot 把牛奶加热，然后拿给我。: no action of mine makes the milk hot.")
    en = session.say(HEAT_EN)
    assert en.text == ("I cannot heat the milk and bring it to you: no action of mine makes "
                       "the milk hot.")


def test_a_reason_worded_by_its_caller_is_kept_as_it_is():
    """sim_bridge puts "the first task: " before a reason: not said again from its data."""
    said = Infeasible("I cannot heat the milk: no action of mine makes the milk hot.",
                      doing="heat the milk", unmade=(("milk", "hot"),))
    zh = replies("zh")
    assert reason_said(zh, said) == "我做不到：我没有任何动作能让牛奶变热。"
    reworded = Infeasible(f"the first task: {said.reason}", doing=said.doing,
                          unmade=said.unmade)
    assert reason_said(zh, reworded) == reworded.reason
    assert reason_said(zh, NoPlanWithin("no plan within 7 steps", 7, 10.0, 1.0)) == \
        "在 7 步之内没有计划"
    timed = NoPlanWithin("no plan found within the time limit of 2.5 s (9 steps tried)",
                         9, 2.5, 2.5)
    assert reason_said(replies("en"), timed) == timed.reason
    assert reason_said(zh, timed) == "在 2.5 秒的时间限制内没有找到计划（试到了 9 步）"


def test_the_procedure_a_plan_follows_is_said_in_chinese(fresh_session):
    session = fresh_session(BREAKFAST)
    assert not read_manual(session, MICROWAVE / "manual.zh.txt").refused
    plan = session.say(HEAT_ZH)
    assert plan.kind == "plan"
    assert plan.text.split("\n")[-1] == (
        "按照步骤“要加热食物，打开微波炉的门，把食物放进微波炉，关上门，然后按开始键。”"
        "（manual.zh.txt:44）为加热牛奶做的计划：第2、4、5和6步。")
    why = session.say("为什么？").text
    assert "计划按照它来加热牛奶：第2、4、5和6步" in why
    assert "没有它，我做不到：我没有任何动作能让牛奶变热。" in why  # one colon
    # without the door's precondition, another plan: said in words, not as its terms
    assert "\n      没有它：我会去厨房，拿牛奶，按开始键，打开微波炉的门，" in why
    assert "没有它：在 30 步之内没有计划" in why
    assert not any(w in why for w in ("I cannot", "no plan within", "the plan follows"))


def test_the_procedure_a_plan_follows_is_said_in_english_as_before(fresh_session):
    session = fresh_session(BREAKFAST)
    assert not read_manual(session, MICROWAVE / "manual.txt").refused
    plan = session.say(HEAT_EN)
    assert plan.text.split("\n")[-1] == (
        "Planned by the procedure 'To heat food' (manual.txt:44) for heat(milk1): "
        "steps 2, 4, 5 and 6.")
    why = session.say("Why?").text
    assert "the plan follows it for heat(milk1): its steps 2, 4, 5 and 6" in why
    assert "without it: no plan within 30 steps" in why
    # without the effect rule the task is impossible: its reason after "without it," (one colon)
    assert ("\n      without it, I cannot heat the milk and bring it to you: no action of "
            "mine makes the milk hot.\n") in why


def test_which_one_is_asked_in_chinese_and_in_english_as_before(fresh_session):
    session = fresh_session(EXAMPLES / "balance" / "world.yaml")
    zh = session.say("把罐子给我。")
    assert zh.kind == "clarify"
    assert zh.text.split("\n")[0] == (
        "你说的“罐子”是指哪一个：绿色的罐子还是红色的罐子？")
    en = session.say("Give me the can.")
    assert en.text.split("\n")[0] == (
        "Which one do you mean by 'the can': green_can (green) or red_can (red)?")


def test_no_plan_within_the_steps_is_said_in_chinese_and_why_says_it_too(fresh_session):
    session = fresh_session(EXAMPLES / "gpsr_arena" / "world.yaml")
    session.max_steps = 2  # the chips need four steps
    none = session.say("把薯片拿给我。")
    assert none.kind == "unknown" and none.text == "在 2 步之内没有计划。"
    why = session.say("为什么？").text
    assert "（在 2 步之内没有计划）" in why and "no plan" not in why
    assert session.say("Bring me the potato chips.").text == "No plan within 2 steps."
