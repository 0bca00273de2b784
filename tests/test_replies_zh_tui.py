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
