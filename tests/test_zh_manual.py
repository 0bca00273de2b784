"""The microwave's manual in Chinese (issue 12 point 4): read to the same knowledge and plan.

examples/microwave/manual.zh.txt is the oven's manual written as a Chinese appliance
manual is (【】 sections, 安全注意事项, a 规格 table, the 按键功能 table, the heating
procedure under 加热食物： with numbered steps １．…); manual.txt is the English one.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kejia.planner.outcomes import Plan
from kejia.transform.canonical import difference
from kejia.workbench.cli import main
from kejia.workbench.read_command import pieces, procedure_sentence
from kejia.workbench.runners.dialogues import differences, load_dialogue, run_dialogue

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "microwave"
WORLD = str(EXAMPLE / "breakfast.yaml")
ENGLISH, CHINESE = EXAMPLE / "manual.txt", EXAMPLE / "manual.zh.txt"
TASKS = ("Heat the milk and bring it to me.", "把牛奶加热，然后拿给我。")


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str]:
    with pytest.raises(SystemExit) as exited:
        main(list(argv))
    out, _ = capsys.readouterr()
    return int(exited.value.code), out


def read(capsys: pytest.CaptureFixture[str], kb: Path, manual: Path) -> dict:
    code, out = run(capsys, "read", "--json", "--kb", str(kb), "--world", WORLD, str(manual))
    assert code == 0, out
    return json.loads(out)


def knowledge(capsys: pytest.CaptureFixture[str], kb: Path) -> str:
    """Every rule the KB holds, each once (a frame axiom comes with several sentences)."""
    _, out = run(capsys, "kb", "show", "--json", "--kb", str(kb))
    rules = {rule["asp"] for s in json.loads(out)["sentences"] for rule in s["rules"]}
    return "\n".join(sorted(rules))


def plan(capsys: pytest.CaptureFixture[str], kb: Path, task: str) -> list[str]:
    code, out = run(capsys, "ask", "--json", "--kb", str(kb), task)
    assert code == 0, out
    return [step["action"] for step in json.loads(out)["outcome"]["steps"]]


def assert_every_line_with_words_accounted(reading: dict, lines: list[str]) -> None:
    """Every line of a manual with words is learned or listed for review with its reason."""
    accounted = {x["line"] for x in reading["learned"] + reading["review"]}
    accounted |= {n for x in reading["learned"] + reading["review"] for n in x.get("lines", [])}
    worded = {n for n, line in enumerate(lines, 1)
              if any(c.isalnum() for c in line) and not set(line.strip()) <= set("|-: =")}
    assert worded <= accounted
    assert all(x["reason"] for x in reading["review"])


def test_the_chinese_manual_reads_to_the_knowledge_of_the_english_one(capsys, tmp_path):
    readings = {m.name: read(capsys, tmp_path / m.stem, m) for m in (ENGLISH, CHINESE)}
    english = knowledge(capsys, tmp_path / ENGLISH.stem)
    chinese = knowledge(capsys, tmp_path / CHINESE.stem)
    missing, unexpected = difference(english, chinese)
    assert (missing, unexpected) == ([], [])
    assert english.count("\n") >= 6  # the buttons, the precondition, hot, the procedure
    zh = readings[CHINESE.name]
    assert zh["counts"]["learned"] == readings[ENGLISH.name]["counts"]["learned"] == 6
    assert zh["counts"]["refused"] == 0
    lines = CHINESE.read_text(encoding="utf-8").splitlines()
    assert_every_line_with_words_accounted(zh, lines)
    # the lines about the task are the ones learned, found by their words
    about = {n for n, line in enumerate(lines, 1) if any(w in line for w in (
        "你按开始键", "按暂停键", "只有微波炉", "会变热", "不要打开它", "加热食物："))}
    assert {x["line"] for x in zh["learned"]} == about


def test_the_chinese_procedure_is_one_sentence_of_its_numbered_steps(capsys, tmp_path):
    zh = read(capsys, tmp_path / "kb", CHINESE)
    lines = CHINESE.read_text(encoding="utf-8").splitlines()
    heading = lines.index("加热食物：") + 1
    procedure = next(x for x in zh["learned"] if x["kind"] == "procedure")
    assert procedure["line"] == heading
    assert procedure["text"] == ("要加热食物，打开微波炉的门，把食物放进微波炉，关上门，"
                                 "然后按开始键。")
    assert procedure["lines"] == [heading + 2, heading + 3, heading + 4, heading + 5]


@pytest.mark.parametrize("task", TASKS)
def test_after_the_chinese_manual_the_breakfast_is_planned_as_after_the_english(
        capsys, tmp_path, task):
    plans = []
    for manual in (ENGLISH, CHINESE):
        kb = tmp_path / manual.stem
        read(capsys, kb, manual)
        plans.append(plan(capsys, kb, task))
    assert plans[0] == plans[1]
    assert plans[1][:6] == ["goto(counter1)", "open(microwave_door)", "pick_up(milk1)",
                            "put_in(milk1,microwave1)", "close(microwave_door)",
                            "push(start_reheat_button)"]
    assert "push(pause_cancel_button)" in plans[1]


@pytest.mark.parametrize(("step", "text"), [
    ("１．打开微波炉的门。", "打开微波炉的门。"),
    ("1. 打开微波炉的门。", "打开微波炉的门。"),
    ("1、打开微波炉的门。", "打开微波炉的门。"),
    ("一、打开微波炉的门。", "打开微波炉的门。"),
    ("第一步：打开微波炉的门。", "打开微波炉的门。"),
    ("第1步 打开微波炉的门。", "打开微波炉的门。"),
    ("（1）打开微波炉的门。", "打开微波炉的门。"),
])
def test_chinese_numbered_steps_under_a_heading_ending_in_a_wide_colon(tmp_path, step, text):
    manual = tmp_path / "m.txt"
    manual.write_text(f"如何加热食物：\n\n{step}\n{step.replace('打开微波炉的门', '按开始键')}\n",
                      encoding="utf-8")
    found = list(pieces(manual))
    assert [(p.kind, p.text) for p in found] == [("procedure", "如何加热食物：")]
    assert [s for _, s in found[0].steps] == [text, text.replace("打开微波炉的门", "按开始键")]
    assert procedure_sentence(found[0]) == "要加热食物，打开微波炉的门，然后按开始键。"


def test_an_english_line_starting_with_a_decimal_is_no_step(tmp_path):
    manual = tmp_path / "m.txt"
    manual.write_text("Weight:\n\n10.5 kg when empty.\n【规格】\n", encoding="utf-8")
    assert [(p.kind, p.text) for p in pieces(manual)] == [
        ("heading", "Weight:"), ("sentence", "10.5 kg when empty."), ("heading", "规格")]


def _played(transformer, name: str) -> list[tuple[str, list[str]]]:
    world, turns = load_dialogue(EXAMPLE, name)
    played = []
    for turn, reply in run_dialogue(transformer, world, turns):
        assert reply is not None
        assert not differences(turn, reply), (name, turn.say, differences(turn, reply))
        actions = [s.action for s in reply.outcome.steps] \
            if isinstance(reply.outcome, Plan) else []
        played.append((reply.kind, actions))
    return played


def test_the_chinese_breakfast_dialogue_gives_the_english_ones_kinds_and_plans(transformer):
    english = _played(transformer, "dialogue.yaml")
    chinese = _played(transformer, "dialogue.zh.yaml")
    assert chinese == english
    assert sum(1 for kind, _ in chinese if kind == "plan") == 3
