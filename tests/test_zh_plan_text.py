"""`kejia plan`'s text in the task's language (the cli_* templates of rules/replies/).

A Chinese task gets its heading, its changes, the question back and why there is no plan
in Chinese, as the dialogue says them; an English task's text is as it always was.
"""

from __future__ import annotations

import re
from pathlib import Path

from tests.microwave_case import WORLD as BREAKFAST

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
TWO_BEERS = str(EXAMPLES / "two_beers")
BALANCE = str(EXAMPLES / "balance")
SERVICE = str(EXAMPLES / "general_service")

STEPS = ("   1. goto(table1)\n   2. pick_up(beer2)\n   3. pick_up(beer1)\n"
         "   4. goto(living_room)\n   5. hand_over(beer1,user)\n   6. hand_over(beer2,user)\n")
CHANGES = ("+holds(with(beer1,user)) +holds(with(beer2,user)) -holds(on(beer1,table1)) "
           "-holds(on(beer2,table1))")
# the microwave's manual (examples/microwave/manual.zh.txt), a sentence each
MANUAL_ZH = ("如果微波炉的门关着，你按开始键，微波炉就会加热。", "按暂停键会停止加热。",
             "只有微波炉不在加热的时候，你才能打开微波炉的门。",
             "微波炉加热的时候，微波炉里的食物会变热。",
             "要加热食物，打开微波炉的门，把食物放进微波炉，关上门，然后按开始键。")


def _timeless(text: str) -> str:
    """The text with the solving time as N (it differs from run to run)."""
    return re.sub(r"\((\d+) ms\)|（(\d+) 毫秒）",
                  lambda m: "(N ms)" if m.group(1) else "（N 毫秒）", text)


def test_a_chinese_plan_has_its_heading_and_changes_in_chinese(cli):
    ran = cli("plan", "--say", "--world", TWO_BEERS, "从餐厅拿两罐啤酒给我。")
    assert ran.returncode == 0
    assert _timeless(ran.stdout) == (f"计划共6步（N 毫秒）：\n{STEPS}变化：{CHANGES}\n"
                                     "我会去餐厅，拿两罐啤酒，回来，把它们给你。\n")


def test_an_english_plan_is_printed_as_before(cli):
    ran = cli("plan", "--say", "--world", TWO_BEERS, "Fetch two beers from the dining room.")
    assert ran.returncode == 0
    assert _timeless(ran.stdout) == (
        f"plan of 6 steps (N ms):\n{STEPS}changes: {CHANGES}\n"
        "I will go to the dining room, take both beers, come back and give them to you.\n")


def test_the_question_back_is_asked_in_the_task_s_language(cli):
    ran = cli("plan", "--world", BALANCE, "把罐子放在桌子上。")
    assert ran.returncode == 1
    assert ran.stdout == ("你说的“罐子”是指哪一个：绿色的罐子还是红色的罐子？\n"
                          "用 --answer \"红色的那个\" 或一个编号回答：green_can、red_can\n")
    ran = cli("plan", "--world", BALANCE, "Put the can on the table.")
    assert ran.stdout == ("Which one do you mean by 'the can': green_can (green) or red_can "
                          "(red)?\nanswer with --answer \"the red one\" or an id: green_can, "
                          "red_can\n")


def test_why_there_is_no_plan_is_said_in_the_task_s_language(cli):
    source = f"{SERVICE}/world.yaml:16"  # the fridge's size: large
    ran = cli("plan", "--world", SERVICE, "把冰箱给吉姆。")
    assert ran.returncode == 1
    assert ran.stdout == ("我做不到：只有小物体才能拿起来，而冰箱是大的。\n"
                          f"  原因：size(fridge1,large)  （{source}）\n")
    ran = cli("plan", "--world", SERVICE, "Give Jim the fridge.")
    assert ran.stdout == ("infeasible: I cannot give Jim the fridge: only small objects can "
                          "be picked up, and the fridge is large.\n"
                          f"  because of size(fridge1,large)  ({source})\n")
    assert cli("plan", "--max-steps", "2", "--world", TWO_BEERS,
               "从餐厅拿两罐啤酒给我。").stdout == "在 2 步之内没有计划。\n"
    assert cli("plan", "--max-steps", "2", "--world", TWO_BEERS,
               "Fetch two beers from the dining room.").stdout == \
        "unknown: no plan within 2 steps\n"
    assert cli("plan", "--world", BALANCE, "把冰箱给我。").stdout == "这里没有冰箱。\n"
    assert cli("plan", "--world", BALANCE, "Give me the fridge.").stdout == \
        "unknown referent: there is no fridge here\n"


def test_a_plan_through_a_chinese_procedure_says_so_in_chinese(cli):
    teach = [a for s in MANUAL_ZH for a in ("--teach", s)]
    ran = cli("plan", "--world", str(BREAKFAST), *teach, "加热牛奶。")
    assert ran.returncode == 0
    lines = _timeless(ran.stdout).splitlines()
    assert lines[0] == "计划共7步；至少7步，分层（N 毫秒）："
    assert lines[8] == (f"按照步骤“{MANUAL_ZH[-1]}”为加热牛奶做的计划：第2、4、5和6步。")
    assert lines[9].startswith("变化：+holds(at(agent,counter1)) ")
    assert not any(w in ran.stdout for w in ("plan of", "changes:", "planned by"))


def test_a_plan_of_one_step_says_one_step_in_both_languages(cli):
    ran = cli("plan", "--world", str(EXAMPLES / "gpsr_arena"), "Go to the kitchen.")
    assert ran.returncode == 0
    assert _timeless(ran.stdout).splitlines()[:2] == ["plan of 1 step (N ms):",
                                                      "   1. goto(kitchen)"]
    ran = cli("plan", "--world", str(EXAMPLES / "gpsr_arena"), "去厨房。")
    assert _timeless(ran.stdout).splitlines()[0] == "计划共1步（N 毫秒）："
