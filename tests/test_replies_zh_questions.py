"""Issue 13 point 4: the questions back about where ("Where is Mary?", "Where should I look
for …?", "Where in the living room should I put it …?") and the substrate's reasons ("only
small objects can be picked up …", "the kitchen cannot be reached …") are said in the
dialogue's language from their data; the English is as it was, and the plan JSON keeps it.
"""

from __future__ import annotations

from pathlib import Path

from kejia.planner.outcomes import Infeasible
from kejia.workbench.dialogue.request import AskedWhere

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
ARENA = EXAMPLES / "gpsr_arena" / "world.yaml"


def test_where_someone_is_is_asked_in_chinese_and_in_english_as_before(fresh_session):
    session = fresh_session(ARENA)
    zh = session.say("找玛丽。")
    assert zh.kind == "clarify" and zh.text == "玛丽在哪里？"
    assert isinstance(zh.outcome, AskedWhere) and zh.outcome.question == "Where is 玛丽?"
    assert session.say("Find Mary").text == "Where is Mary?"


def test_where_to_look_is_asked_in_chinese_and_in_english_as_before(fresh_session):
    session = fresh_session(ARENA)
    assert session.say("找一个人。").text == "我应该去哪里找一个人？"
    assert session.say("Find a person and answer a question").text == (
        "Where should I look for a person?")


def test_where_in_a_room_is_asked_in_chinese_and_in_english_as_before(fresh_session):
    session = fresh_session(ARENA)
    zh = session.say("从餐桌拿橙子，然后把它拿到客厅。")
    assert zh.text.split("\n")[0] == "我应该把它放在客厅的哪里：书架还是茶几？"
    assert zh.outcome.candidates == ("bookcase", "end_table")
    en = session.say("Get the orange from the dining table and take it to the living room")
    assert en.text.split("\n")[0] == ("Where in the living room should I put it: on the "
                                      "bookcase or the end table?")


def test_a_thing_too_large_is_said_in_chinese_and_in_english_as_before(fresh_session):
    session = fresh_session(EXAMPLES / "general_service" / "world.yaml")
    zh = session.say("把冰箱给吉姆。")
    assert zh.kind == "infeasible"
    assert zh.text.split("\n")[0] == "我做不到：只有小物体才能拿起来，而冰箱是大的。"
    assert isinstance(zh.outcome, Infeasible)
    assert zh.outcome.substrate_parts == ((("too_large", ("fridge", "large")),),)
    assert zh.to_json()["outcome"]["reason"].endswith(  # the plan JSON keeps the English
        ": only small objects can be picked up, and the fridge is large.")
    assert session.say("Give Jim the fridge.").text.split("\n")[0] == (
        "I cannot give Jim the fridge: only small objects can be picked up, and the fridge "
        "is large.")


def test_a_room_behind_a_closed_door_is_said_in_chinese_and_in_english_as_before(fresh_session):
    session = fresh_session(EXAMPLES / "two_beers" / "world.yaml")
    session.say("Do not open the kitchen door.")
    zh = session.say("去厨房。")
    assert zh.text.split("\n")[0] == (
        "我做不到：到不了厨房，因为厨房门关着，而且“Do not open the kitchen door.”不允许这样做。")
    assert session.say("Go to the kitchen.").text.split("\n")[0] == (
        "I cannot go to the kitchen: the kitchen cannot be reached: the kitchen door is closed "
        "and 'Do not open the kitchen door.' forbids opening it.")


def test_a_reason_reworded_by_its_caller_is_kept_as_it_is():
    from dataclasses import replace

    from kejia.workbench.dialogue.templates import reason_said, replies

    said = Infeasible("I cannot go to the kitchen: the kitchen cannot be reached.",
                      doing="go to the kitchen",
                      substrate_reasons=("the kitchen cannot be reached",),
                      substrate_parts=((("unreachable", ("kitchen",)),),))
    assert reason_said(replies("zh"), said) == "我做不到：到不了厨房。"
    reworded = replace(said, reason=f"the first task: {said.reason}")
    assert reason_said(replies("zh"), reworded) == reworded.reason
