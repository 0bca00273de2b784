"""A plan said in words, in English and in Chinese (workbench/dialogue/verbalise.py)."""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.kb.world import load_world
from kejia.planner.outcomes import Plan, Step
from kejia.transform.engine import Transformer
from kejia.workbench.dialogue.request import plan_request
from kejia.workbench.dialogue.verbalise import outcome_words, plan_words
from kejia.workbench.world_words import rules_for
from tests.balance_case import FALL, NORM, TASK

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def planned(rules, example: str, task: str, teach: tuple[str, ...] = ()) -> tuple[Plan, object]:
    world = load_world(EXAMPLES / example / "world.yaml")
    plan = plan_request(Transformer(rules_for(rules, world)), world, task, teach)
    assert isinstance(plan, Plan)
    return plan, world


def steps(*actions: str) -> Plan:
    return Plan(tuple(Step(t, a, ()) for t, a in enumerate(actions, 1)), (), 0.0)


def test_the_two_beers_plan_in_words(rules):
    plan, world = planned(rules, "two_beers", "Fetch two beers from the dining room.")
    assert plan_words(plan, world, "en") == ("I will go to the dining room, take both beers, "
                                             "come back and give them to you.")
    assert plan_words(plan, world, "zh") == "我会去餐厅，拿两罐啤酒，回来，把它们给你。"


def test_the_balance_board_plan_in_words(rules):
    plan, world = planned(rules, "balance", TASK, (FALL, NORM))
    assert plan_words(plan, world, "en") == ("I will take the red can, put it on the table, take "
                                             "the green can and put it on the table.")
    assert plan_words(plan, world, "zh") == ("我会拿红色的罐子，把它放在桌子上，拿绿色的罐子，"
                                             "把它放在桌子上。")


def test_a_door_on_the_way_is_opened_in_words(rules):
    plan, world = planned(rules, "two_beers", "Go to the kitchen.")
    assert plan_words(plan, world, "en") == ("I will go to the dining room, open the kitchen door "
                                             "and go to the kitchen.")
    assert plan_words(plan, world, "zh") == "我会去餐厅，打开厨房门，去厨房。"


def test_things_of_different_sorts_are_listed_and_a_person_named(rules):
    world = load_world(EXAMPLES / "two_beers" / "world.yaml")
    plan = steps("goto(table1)", "pick_up(beer1)", "goto(living_room)", "hand_over(beer1,jim)",
                 "goto(kitchen)")
    assert plan_words(plan, world, "en") == ("I will go to the dining room, take the beer, come "
                                             "back, give it to Jim and go to the kitchen.")
    assert plan_words(plan, world, "zh") == "我会去餐厅，拿啤酒，回来，把它给吉姆，去厨房。"


def test_the_same_room_is_gone_to_by_its_furniture(rules):
    world = load_world(EXAMPLES / "two_beers" / "world.yaml")
    plan = steps("goto(dining_room)", "goto(table1)", "pick_up(beer1)")
    assert plan_words(plan, world, "en") == ("I will go to the dining room, go to the table and "
                                             "take the beer.")


def test_an_action_without_words_is_said_as_it_is(rules, tmp_path):
    world = load_world(EXAMPLES / "two_beers" / "world.yaml")
    assert plan_words(steps("dance(jim)"), world, "en") == "I will do dance(jim)."
    assert plan_words(steps("pick_up(beer1)", "wait"), world, "en") == (
        "I will take the beer and wait.")
    assert plan_words(steps("pick_up(beer1)", "wait"), world, "zh") == "我会拿啤酒，等一下。"


@pytest.mark.parametrize("lang, said", [("en", "I need not do anything: that holds already."),
                                        ("zh", "我什么都不用做：那已经成立了。")])
def test_an_empty_plan(lang, said):
    world = load_world(EXAMPLES / "two_beers" / "world.yaml")
    assert plan_words(steps(), world, lang) == said


def test_the_language_of_the_task_chooses_the_words(rules):
    plan, world = planned(rules, "two_beers", "Go to the kitchen.")
    assert outcome_words(plan, world, "去厨房。") == "我会去餐厅，打开厨房门，去厨房。"
    assert outcome_words(plan, world, "去厨房。", "en").startswith("I will go")
    assert outcome_words(None, world, "Go.") == ""


def test_the_oven_plan_in_words_names_its_parts_and_presses_each_button():
    """Two presses one after the other are two steps, not "push A and B"; the oven's door
    and buttons have Chinese words (rules/replies/zh_words.yaml), not their ids."""
    world = load_world(EXAMPLES / "microwave" / "breakfast.yaml")
    plan = steps("goto(counter1)", "close(microwave_door)", "push(start_reheat_button)",
                 "push(pause_cancel_button)", "open(microwave_door)")
    assert plan_words(plan, world, "en") == (
        "I will go to the kitchen, close the microwave door, push the start reheat button, "
        "push the pause cancel button and open the microwave door.")
    assert plan_words(plan, world, "zh") == ("我会去厨房，关上微波炉的门，按开始键，按暂停键，"
                                             "打开微波炉的门。")
