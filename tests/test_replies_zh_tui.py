"""The TUI's plan pane heads the plan in the dialogue's language (Textual's pilot)."""

from __future__ import annotations

import pytest
from textual.pilot import Pilot

from kejia.workbench.dialogue.session import open_session
from tests.balance_case import FALL, NORM, TASK
from tests.test_tui import app_on, run, say

pytestmark = pytest.mark.slow


@pytest.mark.parametrize("lang, heading", [("en", "Plan of 4 steps  "), ("zh", "计划共4步  ")])
def test_the_plan_pane_heading_is_in_the_dialogue_s_language(tmp_path, lang, heading):
    session = open_session(tmp_path / "kb", lang=lang)
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        await say(pilot, FALL)
        await say(pilot, NORM)
        reply = await say(pilot, TASK)
        assert reply.kind == "plan" and len(reply.outcome.steps) == 4
        title = str(app.query_one("#plan-title").render())
        assert title.startswith(heading + TASK)
        assert ("Plan of" in title) == (lang == "en")

    try:
        run(app, body)
    finally:
        session.close()


# --- the dialogue's labels, the no-plan line, Chinese wrapped at 80×24 ----------------------
def _run_at(app, body, size: tuple[int, int]) -> None:
    """`body` with a pilot on `app`, headless at `size` (test_tui.run is at 100×30)."""
    import asyncio

    async def main() -> None:
        async with app.run_test(size=size) as pilot:
            await pilot.pause()
            await body(pilot)

    asyncio.run(main())


def _shown(app) -> list[tuple[str, list[str]]]:
    """Each turn of the dialogue pane: its text, and its lines as the screen shows them."""
    from textual.geometry import Region

    found = []
    for static in app.query_one("#dialogue").children:
        width, height = static.size
        lines = [strip.text.rstrip() for strip in
                 static.render_lines(Region(0, 0, width, height))]
        found.append((str(static.render()), lines))
    return found


CLARIFY_ZH = ("你说的“罐子”是指哪一个：绿色的罐子还是红色的罐子？\n（请用“红色的那个”这样的词回答，"
              "或给出一个编号：green_can、red_can）")
CLARIFY_EN = ("Which one do you mean by 'the can': green_can (green) or red_can (red)?\n"
              "(answer with words such as \"the red one\", or an id: green_can, red_can)")
CLOSING = tuple("，。、；：？！）」”")


@pytest.mark.parametrize("size", [(80, 24), (120, 40)])
def test_a_chinese_dialogue_has_chinese_labels_and_no_line_starts_with_a_comma(tmp_path,
                                                                               size):
    session = open_session(tmp_path / "kb")
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        await say(pilot, "什么都不能掉下来。")
        reply = await say(pilot, "把罐子放在桌子上。")
        assert reply.kind == "clarify" and reply.lang == "zh"
        turns = _shown(app)
        assert [text for text, _ in turns[-4:]] == [
            "你 › 什么都不能掉下来。",
            " ●  学会了 [1] 什么都不能掉下来。\n    :- holds(falling(X),T).",
            "你 › 把罐子放在桌子上。", f" 问题  {CLARIFY_ZH}"]
        lines = [line for _, shown in turns for line in shown]
        assert "".join(lines).replace(" ", "") == "".join(t for t, _ in turns).replace(
            " ", "").replace("\n", "")  # nothing lost, nothing cropped
        assert not [line for line in lines if line.strip().startswith(CLOSING)]
        assert len(turns[-1][1]) > 2  # two paragraphs, wrapped at this width
        title = str(app.query_one("#plan-title").render())
        assert title == ("问题：把罐子放在桌子上。\n"
                         "你说的“罐子”是指哪一个：绿色的罐子还是红色的罐子？")

    try:
        _run_at(app, body, size)
    finally:
        session.close()


def test_an_english_dialogue_keeps_its_labels_and_the_planner_s_question(tmp_path):
    session = open_session(tmp_path / "kb")
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        await say(pilot, NORM)
        reply = await say(pilot, "Put the can on the table.")
        assert reply.kind == "clarify" and reply.lang == "en"
        assert [text for text, _ in _shown(app)[-4:]] == [
            f"you › {NORM}", f" ●  Learned [1] {NORM}\n    :- holds(falling(X),T).",
            "you › Put the can on the table.", f" question  {CLARIFY_EN}"]
        title = str(app.query_one("#plan-title").render())
        assert title == ("clarify: Put the can on the table.\nWhich one do you mean by 'the "
                         "can': green_can (green) or red_can (red)?")

    try:
        _run_at(app, body, (80, 24))
    finally:
        session.close()


@pytest.mark.parametrize("lang, task, badge, title", [
    ("zh", "把冰箱给吉姆。", " 不可能  我做不到：只有小物体才能拿起来，而冰箱是大的。",
     "不可能：把冰箱给吉姆。\n我做不到：只有小物体才能拿起来，而冰箱是大的。"),
    ("en", "Give Jim the fridge.",
     " impossible  I cannot give Jim the fridge: only small objects can be picked up, and "
     "the fridge is large.",
     "infeasible: Give Jim the fridge.\nI cannot give Jim the fridge: only small objects can "
     "be picked up, and the fridge is large."),
])
def test_the_plan_pane_says_why_not_as_the_reply_does(tmp_path, lang, task, badge, title):
    from pathlib import Path

    world = Path(__file__).resolve().parent.parent / "examples" / "general_service"
    session = open_session(tmp_path / "kb", world / "world.yaml")
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        reply = await say(pilot, task)
        assert reply.kind == "infeasible"
        shown = str(app.query_one("#dialogue").children[-1].render())
        assert shown.startswith(badge + "\n")  # the culprit's line after it
        assert str(app.query_one("#plan-title").render()) == title

    try:
        _run_at(app, body, (120, 40))
    finally:
        session.close()


@pytest.mark.parametrize("lang, sentences, heading, state, initial, stale", [
    ("zh", ("什么都不能掉下来。",
            "如果一个物体在木板伸出的一端上，并且木板的另一端上什么都没有，那么它会掉下来。",
            "把罐子放在桌子上。", "绿色的那个", "撤销。"),
     "计划共4步  把罐子放在桌子上。（绿色的那个）",
     "第4步之后的状态\n+ holds(on(green_can,table1))",
     "  0  初始状态", "（此后我所知道的改变了：再给一次这个任务，就有新的计划）"),
    ("en", (NORM, FALL, "Put the can on the table.", "the green one", "Undo."),
     "Plan of 4 steps  Put the can on the table.  (the green one)",
     "State after step 4\n+ holds(on(green_can,table1))", "  0  initial state",
     "(the knowledge changed since: give the task again for a new plan)"),
])
def test_the_plan_pane_s_own_lines_are_in_the_plan_s_language(tmp_path, lang, sentences,
                                                              heading, state, initial, stale):
    from textual.widgets import OptionList

    session = open_session(tmp_path / "kb")
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        for sentence in sentences[:3]:
            await say(pilot, sentence)
        reply = await say(pilot, sentences[3])
        assert reply.kind == "plan" and len(reply.outcome.steps) == 4
        assert str(app.query_one("#plan-title").render()).startswith(heading + "\n")
        assert str(app.query_one("#plan-state").render()).startswith(state)
        steps = app.query_one("#plan-steps", OptionList)
        assert str(steps.get_option_at_index(0).prompt) == initial
        await say(pilot, sentences[4])
        assert str(app.query_one("#plan-title").render()).endswith("\n" + stale)

    try:
        run(app, body)
    finally:
        session.close()
