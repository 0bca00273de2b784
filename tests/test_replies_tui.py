"""The TUI's plan pane says the plan in words above its steps (Textual's pilot)."""

from __future__ import annotations

import pytest
from textual.pilot import Pilot

from kejia.workbench.dialogue.session import open_session
from kejia.workbench.tui.widgets.plan_view import PlanView
from tests.balance_case import FALL, NORM, TASK
from tests.test_tui import app_on, run, say

pytestmark = pytest.mark.slow

EN = "I will take the red can, put it on the table, take the green can and put it on the table."
ZH = "我会拿红色的罐子，把它放在桌子上，拿绿色的罐子，把它放在桌子上。"


@pytest.mark.parametrize("lang, words", [("en", EN), ("zh", ZH)])
def test_the_plan_pane_says_the_plan(tmp_path, lang, words):
    session = open_session(tmp_path / "kb", lang=lang)
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        await say(pilot, FALL)
        await say(pilot, NORM)
        reply = await say(pilot, TASK)
        assert reply.kind == "plan"
        view = app.query_one("#plan-view", PlanView)
        assert view.words == words
        title = str(app.query_one("#plan-title").render())
        assert words in title.replace("\n", " ") or words in title
        await say(pilot, "Undo.")  # the knowledge changed: still said, marked stale
        title = str(app.query_one("#plan-title").render())
        assert ("the knowledge changed since" if lang == "en" else "此后我所知道的改变了") in title

    try:
        run(app, body)
    finally:
        session.close()
