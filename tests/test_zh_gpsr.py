"""The Chinese GPSR commands plan as their English ones in the GPSR arena (issue 13).

The golden pairs (tests/golden/zh/gpsr.yaml, coordination.yaml) compare the ASP; here the
whole request runs in examples/gpsr_arena: the same steps, the same question back, and the
same refusal of a relation the world cannot decide (behind, under, above; a Chinese
sentence is refused in Chinese, with its words: 盘子后面).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.kb.world import load_world
from kejia.planner.outcomes import Plan
from kejia.workbench.dialogue.outcomes import Clarification, UnknownReferent
from kejia.workbench.dialogue.request import plan_request

ARENA = Path(__file__).resolve().parent.parent / "examples" / "gpsr_arena"

PLANNED = [
    ("从书架上拿薯片左边的物体给我。",
     "Bring me the object at the left of the potato chips from the bookcase"),
    ("把可乐倒进杯子里。", "Pour the coke into the cup"),
    ("跟着斯凯勒从床到厨房。", "Follow Skyler from the bed to the kitchen"),
    ("护送亚历克斯到出口，你可以在书桌找到她。",
     "Escort Alex to the exit, you can find her at the desk"),
    ("拿起可乐和雪碧。", "Pick up the coke and the sprite."),
    ("告诉我出口的人的名字。", "Tell me the name of the person at the exit"),
    ("给在餐桌的斯凯勒边桌上的饼干。",
     "Give to Skyler at the dining table the crackers from the side table"),
    ("说时间。", "Say the time"),
]


@pytest.fixture(scope="module")
def arena():
    return load_world(ARENA)


def request(transformer, world, sentence):
    return plan_request(transformer, world, sentence, max_steps=10)


@pytest.mark.parametrize(("chinese", "english"), PLANNED)
def test_a_chinese_gpsr_command_plans_the_english_ones_steps(transformer, arena, chinese,
                                                             english):
    said, meant = request(transformer, arena, chinese), request(transformer, arena, english)
    assert isinstance(said, Plan) and isinstance(meant, Plan), (said, meant)
    assert [s.action for s in said.steps] == [s.action for s in meant.steps]


def test_a_person_by_pose_is_asked_for_where_to_look_as_in_english(transformer, arena):
    said = request(transformer, arena, "找到一个站着的人。")
    meant = request(transformer, arena, "Find a person standing")
    assert isinstance(said, Clarification) and isinstance(meant, Clarification)
    assert said.question == meant.question.replace("a person standing", "一个站着的人")


@pytest.mark.parametrize(("chinese", "english", "relation", "landmark", "word"), [
    ("从储物桌上拿盘子后面的物体给我。",
     "Bring me the object behind the dish from the storage table", "behind", "盘子", "后面"),
    ("从书架上拿碗下面的东西给我。", "Bring me the thing under the bowl from the bookcase",
     "under", "碗", "下面"),
    ("从书架上拿碗下方的东西给我。", "Bring me the thing under the bowl from the bookcase",
     "under", "碗", "下方"),
    ("从书架上拿碗上方的物体给我。", "Bring me the object above the bowl from the bookcase",
     "above", "碗", "上方"),
])
def test_a_relation_the_world_cannot_tell_is_refused_as_in_english_in_the_users_words(
        transformer, arena, chinese, english, relation, landmark, word):
    said, meant = request(transformer, arena, chinese), request(transformer, arena, english)
    assert isinstance(said, UnknownReferent) and isinstance(meant, UnknownReferent)
    assert meant.reason.startswith(f"I cannot tell what is {relation} the ")
    assert said.reason.startswith(f"我看不出“{landmark}{word}”的是什么：")
    assert said.reason.endswith(f"不记录什么在什么{word}")


def test_the_english_refusal_of_a_relation_is_said_as_before(transformer, arena):
    meant = request(transformer, arena,
                    "Bring me the object behind the dish from the storage table")
    assert isinstance(meant, UnknownReferent)
    assert meant.reason == (
        "I cannot tell what is behind the dish: the world records where things are (on, in, "
        "at a place, and left or right of each other where it gives positions), not what is "
        "behind what")
