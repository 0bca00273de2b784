"""Issue 13 point 4: Chinese replies name things by their words, not their ids; the JSON
and kejia sim say what the reply says, in its language. English is as it was, except
where a test below says otherwise.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kejia.grammar.errors import KejiaError
from kejia.planner.outcomes import Plan, Step
from kejia.sim_bridge.execute import StepReport
from kejia.sim_bridge.monitor import Divergence, Monitored, Replan
from kejia.sim_bridge.report import closing_lines, event_lines
from kejia.workbench.dialogue import templates

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
BALANCE = EXAMPLES / "balance" / "world.yaml"
BREAKFAST = EXAMPLES / "microwave" / "breakfast.yaml"


def test_which_one_names_the_candidates_by_their_words_in_chinese(fresh_session):
    session = fresh_session(BALANCE)
    asked = session.say("把罐子给我。")
    assert asked.text == ("你说的“罐子”是指哪一个：绿色的罐子还是红色的罐子？\n"
                          "（请用“红色的那个”这样的词回答，或给出一个编号：green_can、red_can）")
    unsure = session.say("随便哪个")  # no word of it tells them apart
    assert unsure.text.split("\n")[0] == (
        "你说的“罐子”是指哪一个：绿色的罐子还是红色的罐子？（“随便哪个”仍然可以是绿色的罐子或红色的罐子）")
    # English keeps the ids: they are what an answer may give
    assert session.say("Give me the can.").text.split("\n")[0] == (
        "Which one do you mean by 'the can': green_can (green) or red_can (red)?")


def test_which_one_of_things_alike_is_asked_by_their_ids_alone(fresh_session):
    """Two beers: no words tell them apart, and "(beer)" after each would say nothing."""
    session = fresh_session(EXAMPLES / "two_beers" / "world.yaml")
    asked = session.say("把啤酒给我。")
    assert asked.text.split("\n")[0] == "你说的“啤酒”是指哪一个：beer1还是beer2？"
    assert session.say("第一个").text.split("\n")[0] == (
        "你说的“啤酒”是指哪一个：beer1还是beer2？（“第一个”仍然可以是beer1或beer2）")
    assert session.say("Give me the beer.").text.split("\n")[0] == (
        "Which one do you mean by 'the beer': beer1 or beer2?")  # was "beer1 (beer) or …"


def test_a_chinese_answer_to_which_one_picks_by_its_words(fresh_session):
    session = fresh_session(BALANCE)
    session.say("把罐子给我。")
    plan = session.say("红色的那个")  # what the question back asks for
    assert plan.kind == "plan"
    assert isinstance(plan.outcome, Plan)
    assert [s.action for s in plan.outcome.steps][0] == "pick_up(red_can)"


def test_why_names_the_world_facts_by_their_words_in_chinese(fresh_session):
    session = fresh_session(BALANCE)
    session.say("把绿色的罐子放在桌子上。")
    world = session.say("为什么？").text.split("\n")[-1]
    assert world.startswith("  绿色的罐子在木板的一端上  （") and world.endswith("world.yaml:16）")
    session.say("Put the green can on the table.")
    assert session.say("Why?").text.split("\n")[-1].startswith("  green_can is on end2  (")


def test_answers_and_what_teaching_placed_are_said_in_words(fresh_session):
    session = fresh_session(BALANCE)
    taught = session.say("桌子上有一个蓝色的罐子。")
    assert taught.text.split("\n")[-1] == "  蓝色的罐子（blue_can_1）是新的，在桌子上"
    assert session.say("红色的罐子在哪里？").text == "红色的罐子在木板伸出的一端上。"
    assert session.say("桌子上有什么？").text == "在桌子上：蓝色的罐子。"
    assert session.say("为什么？").text.startswith("在桌子上：蓝色的罐子。我是从你教我的知道的")
    english = session.say("There is a blue can on the table.")
    assert english.text.split("\n")[-1] == "  blue_can_2 is new, on table1"
    assert session.say("Where is the red can?").text == (
        "The red can is on end1, the sticking-out end of board1.")


def test_a_description_nothing_fits_is_said_in_chinese(fresh_session):
    session = fresh_session(BALANCE)
    assert session.say("把冰箱给我。").text == "这里没有冰箱。"
    assert session.say("把三个罐子给我。").text == (
        "“三个罐子”要3个，但这里只有2个：绿色的罐子、红色的罐子。")
    assert session.say("Give me the fridge.").text == "There is no fridge here."
    assert session.say("Give me three cans.").text == (
        "'three cans' asks for 3, but there are only 2: green_can, red_can.")


def test_ask_json_has_the_replys_language_and_words(fresh_session):
    session = fresh_session(BALANCE)
    data = session.say("把罐子给我。").to_json()
    assert data["lang"] == "zh"
    assert data["reply"] == "你说的“罐子”是指哪一个：绿色的罐子还是红色的罐子？"
    # the outcome is schema 1's as it was, for its consumers
    assert data["outcome"]["question"] == (
        "Which one do you mean by '罐子': green_can (green) or red_can (red)?")
    assert "lang" not in data["outcome"] and data["outcome"]["candidates"] == [
        "green_can", "red_can"]
    english = session.say("Give me the fridge.").to_json()
    assert english["lang"] == "en" and english["reply"] == "there is no fridge here"
    impossible = fresh_session(BREAKFAST).say("把牛奶加热，然后拿给我。").to_json()
    assert impossible["reply"] == "我做不到：我没有任何动作能让牛奶变热。"
    assert impossible["reason_parts"] == {"doing": "把牛奶加热，然后拿给我。",
                                          "unmade": [["milk", "hot"]], "substrate": []}
    assert session.say("桌子上有什么？").to_json()["reply"] is None  # no outcome


def test_plan_json_says_why_in_chinese_beside_the_english_reason_and_its_parts(cli):
    ran = cli("plan", "--json", "--world", str(EXAMPLES / "general_service"), "把冰箱给吉姆。")
    assert ran.returncode == 1
    data = json.loads(ran.stdout)
    assert data["lang"] == "zh"
    assert data["reply"] == "我做不到：只有小物体才能拿起来，而冰箱是大的。"
    assert data["reason"] == ("I cannot 把冰箱给吉姆: only small objects can be picked up, and "
                              "the fridge is large.")
    assert data["reason_parts"] == {"doing": "把冰箱给吉姆", "unmade": [], "substrate": [
        [{"key": "too_large", "values": ["fridge", "large"]}]]}
    english = json.loads(cli("plan", "--json", "--world", str(EXAMPLES / "general_service"),
                             "Give Jim the fridge.").stdout)
    assert english["lang"] == "en" and english["reply"] == english["reason"]


def test_the_json_of_a_plan_says_its_language_and_no_reason(cli):
    data = json.loads(cli("plan", "--json", "--world", str(EXAMPLES / "two_beers"),
                          "从餐厅拿两罐啤酒给我。").stdout)
    assert data["status"] == "plan" and data["lang"] == "zh" and data["reply"] is None
    assert data["reason"] is None and "reason_parts" not in data


# --- kejia sim's lines, from rules/replies/sim.*.yaml --------------------------------------

def _run() -> Monitored:
    """A run of the breakfast whose start press did not take (as kejia sim --fault gives it)."""
    run = Monitored()
    run.add(StepReport(1, "goto(counter1)", True, "at counter1", frozenset(), frozenset(), 0.0))
    run.add(StepReport(6, "push(start_reheat_button)", True,
                       "start_reheat_button pressed; display1 shows nothing",
                       frozenset(), frozenset(), 0.0))
    run.add(Divergence(6, "push(start_reheat_button)", False,
                       ["holds(displays(display1,heating))"], [],
                       faults=("ignore:start_reheat_button",),
                       displays=(("display1", ("heating",), ()),)))
    again = Plan((Step(1, "push(start_reheat_button)", ()),), (), 0.0)
    run.add(Replan(6, (), again, 0.1, ("push(start_reheat_button)",)))
    run.goal_met = True
    return run


def _lines(lang: str) -> list[str]:
    from kejia.kb.world import load_world

    world = load_world(BREAKFAST)
    run = _run()
    timings = {"build_cpu_s": 0.2, "execute_cpu_s": 0.05}
    return [line for event in run.events for line in event_lines(event, lang, world)] + \
        closing_lines(run, [], timings, lang, world)


def test_a_run_in_physics_is_said_in_chinese():
    assert _lines("zh") == [
        "   1. goto(counter1)：成功（到了台面）",
        "   6. push(start_reheat_button)：成功（开始键按下了；显示屏什么都没显示）",
        "      第6步与预测不符（故障 ignore:start_reheat_button）：",
        "      预测到了，但没有观察到：holds(displays(display1,heating))",
        "      看到：显示屏显示空白，而预测的是加热",
        "      根据观察到的状态重新计划：push(start_reheat_button)",
        "      重做：push(start_reheat_button)（按键没有生效）",
        "在观察到的状态中达到了目标，没有完全按计划进行：与预测不符1处，重新计划1次；场景用了200毫秒建成，"
        "执行步骤用了50毫秒 CPU 时间"]


def test_a_run_in_physics_is_said_in_english_as_before():
    assert _lines("en") == [
        "   1. goto(counter1): ok (at counter1)",
        "   6. push(start_reheat_button): ok (start_reheat_button pressed; display1 shows nothing)",
        "      divergence at step 6 (fault ignore:start_reheat_button):",
        "      predicted, not observed: holds(displays(display1,heating))",
        "      seen: display1 showed nothing, where heating was predicted",
        "      replanned from the observed state: push(start_reheat_button)",
        "      repeated: push(start_reheat_button) (the press did not take)",
        "goal met in the observed state, not as planned: 1 divergence, 1 replan; scene built in "
        "200 ms, steps executed in 50 ms of CPU"]


def test_a_run_that_gave_up_says_why_in_chinese():
    run = _run()
    run.status, run.goal_met = "gave_up", False
    run.reason = ("still diverging after 1 replans; at the last, step 6 "
                  "push(start_reheat_button): display1 showed nothing, where heating was predicted")
    timings = {"build_cpu_s": 0.2, "execute_cpu_s": 0.05}
    assert closing_lines(run, [], timings, "zh")[0] == (
        "放弃了：重新计划1次之后仍然与预测不符；最后一次是第6步 push(start_reheat_button)："
        "display1显示空白，而预测的是加热")
    assert closing_lines(run, [], timings, "en")[0] == f"gave up: {run.reason}"


def test_a_routines_detail_it_cannot_read_back_is_kept():
    said = templates.sim_replies("zh").detail("the arm wobbled; display1 shows heating",
                                              lambda thing: "显示屏")
    assert said == "the arm wobbled；显示屏显示加热"


def test_a_wrong_sim_template_is_refused_with_its_line(tmp_path):
    source = (templates.folder() / "sim.zh.yaml").read_text(encoding="utf-8")
    old = '  seen: "      看到：{what}"'
    assert old in source
    path = tmp_path / "sim.zh.yaml"
    path.write_text(source.replace(old, '  seen: "      看到：{display}"'), encoding="utf-8")
    line = source[:source.index(old)].count("\n") + 1
    with pytest.raises(KejiaError) as refused:
        templates.load_sim(path, "zh")
    assert str(refused.value).startswith(f"{path}:{line}: ")
    assert "unknown placeholder {display} in 'seen'" in str(refused.value)


def test_do_it_in_chinese_says_the_run_in_chinese(fresh_session):
    pytest.importorskip("pybullet")
    session = fresh_session(EXAMPLES / "two_beers" / "world.yaml")
    assert session.say("从餐厅拿两罐啤酒给我。").kind == "plan"
    done = session.say("做吧。")
    assert done.kind == "executed"
    lines = done.text.split("\n")
    assert lines[0] == "在 pybullet 中执行“从餐厅拿两罐啤酒给我。”的计划（6步）："
    assert lines[1] == "   1. goto(table1)：成功（到了桌子）"
    assert lines[-1].startswith("在观察到的状态中达到了目标，一切按计划进行；场景用了")
    session.say("Fetch two beers from the dining room.")
    english = session.say("Do it.").text.split("\n")
    assert english[0] == ("Carrying out the plan for 'Fetch two beers from the dining room.' "
                          "in pybullet (6 steps):")
    assert english[1] == "   1. goto(table1): ok (at table1)"


def test_what_a_task_was_taken_to_say_is_said_in_chinese(fresh_session):
    session = fresh_session(EXAMPLES / "gpsr_arena" / "world.yaml")
    assert session.say("从边桌拿雪碧给我。").text.split("\n")[0] == "按你说的，我认为雪碧在边桌上。"
    found = session.say("在厨房里找到一个人。")
    assert found.text.split("\n")[0] == "按你说的，我认为有人在厨房里。"
    assert session.say("Bring me the sprite from the side table.").text.split("\n")[0] == (
        "Taking it, as you said, that the sprite is on the side table.")


def test_a_role_filled_by_the_wrong_kind_of_thing_is_refused_in_chinese(fresh_session):
    session = fresh_session(EXAMPLES / "two_beers" / "world.yaml")
    refused = session.say("拿起厨房。")
    assert refused.kind == "error"
    assert refused.text == "“厨房”是一个地方，但“拿起”的对象要一个东西。"
    assert session.say("Grasp the kitchen.").text == (
        "'the kitchen' is a place, but 'grasp' needs a thing as its theme.")
