"""A second Chinese manual of the same oven, written the way another vendor writes it.

examples/microwave/manual_b.zh.txt puts the heating procedure first under a heading that
names the steps (加热步骤：, the thing taken from the steps), says the buttons in a bulleted
list with their labels in quotes (按“开始/再加热”键), uses 时 and 当…时 for 的时候, an effect
without 如果 (…时，按…键，微波炉就会加热), 即可, 请勿 and 将 (as 把), and has more lines about other
things (safety, specifications, troubleshooting, warranty). It reads to the rules of
manual.zh.txt (as sets, up to variable names) and to the same breakfast plan.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kejia.transform.canonical import difference
from kejia.workbench.read_command import pieces, procedure_sentence
from tests.test_zh_manual import (
    CHINESE,
    TASKS,
    assert_every_line_with_words_accounted,
    knowledge,
    plan,
    read,
    run,
)

OTHER = CHINESE.with_name("manual_b.zh.txt")


def test_the_other_chinese_manual_reads_to_the_knowledge_of_the_first(capsys, tmp_path):
    first = read(capsys, tmp_path / "first", CHINESE)
    other = read(capsys, tmp_path / "other", OTHER)
    missing, unexpected = difference(knowledge(capsys, tmp_path / "first"),
                                     knowledge(capsys, tmp_path / "other"))
    assert (missing, unexpected) == ([], [])
    assert other["counts"] == {"learned": 6, "review": 41, "refused": 0}
    assert first["counts"]["learned"] == 6
    lines = OTHER.read_text(encoding="utf-8").splitlines()
    assert len(lines) > len(CHINESE.read_text(encoding="utf-8").splitlines())
    assert_every_line_with_words_accounted(other, lines)
    # the lines learned are the ones in the new wordings, found by their words
    about = {n for n, line in enumerate(lines, 1) if any(w in line for w in (
        "加热步骤：", "当微波炉加热时", "只有微波炉不在加热时", "门关着时，按",
        "即可停止加热", "加热时请勿打开它"))}
    assert {x["line"] for x in other["learned"]} == about


def test_a_heading_that_names_the_steps_takes_its_thing_from_them(capsys, tmp_path):
    other = read(capsys, tmp_path / "kb", OTHER)
    lines = OTHER.read_text(encoding="utf-8").splitlines()
    heading = lines.index("加热步骤：") + 1
    procedure = next(x for x in other["learned"] if x["kind"] == "procedure")
    assert procedure["line"] == heading
    assert procedure["text"] == ("加热步骤：打开微波炉的门，将食物放入微波炉，关闭炉门，"
                                 "然后按“开始/再加热”键。")
    assert procedure["lines"] == [heading + 2, heading + 3, heading + 4, heading + 5]
    assert any("food(X)" in rule for rule in procedure["rules"])


@pytest.mark.parametrize("task", TASKS)
def test_after_the_other_chinese_manual_the_breakfast_is_planned_as_after_the_first(
        capsys, tmp_path, task):
    plans = []
    for manual in (CHINESE, OTHER):
        kb = tmp_path / manual.name
        read(capsys, kb, manual)
        plans.append(plan(capsys, kb, task))
    assert plans[0] == plans[1]
    assert "push(pause_cancel_button)" in plans[1] and plans[1][-1] == "hand_over(milk1,user)"


@pytest.mark.parametrize(("heading", "said"), [
    ("加热步骤：", "加热步骤：打开微波炉的门，把食物放进微波炉，然后按开始键。"),
    ("加热食物的步骤：", "加热食物的步骤：打开微波炉的门，把食物放进微波炉，然后按开始键。"),
    ("【加热方法】", "加热方法：打开微波炉的门，把食物放进微波炉，然后按开始键。"),
    ("加热食物：", "要加热食物，打开微波炉的门，把食物放进微波炉，然后按开始键。"),
])
def test_a_chinese_heading_over_steps_is_said_as_the_grammar_says_it(tmp_path, heading, said):
    manual = tmp_path / "m.txt"
    manual.write_text(f"{heading}\n1、打开微波炉的门。\n2、把食物放进微波炉。\n3、按开始键。\n",
                      encoding="utf-8")
    [piece] = pieces(manual)
    assert procedure_sentence(piece) == said


def test_a_heading_that_names_only_the_task_is_listed_as_heating_is_in_english(
        capsys, tmp_path):
    # "Heating" over steps is no procedure in English (no 'To'); 加热： is none in Chinese
    manual = tmp_path / "m.txt"
    manual.write_text("加热：\n\n1、打开微波炉的门。\n2、把食物放进微波炉。\n3、按开始键。\n",
                      encoding="utf-8")
    code, out = run(capsys, "read", "--json", "--kb", str(tmp_path / "kb"), "--world",
                    str(Path(CHINESE).with_name("breakfast.yaml")), str(manual))
    reading = json.loads(out)
    assert code == 0 and reading["learned"] == []
    [review] = reading["review"]
    assert (review["line"], review["kind"], review["lines"]) == (1, "procedure", [3, 4, 5])
    assert review["text"].startswith("要加热，打开微波炉的门")
    assert review["reason"].startswith("这里不能用“，”") and "名词" in review["reason"]
