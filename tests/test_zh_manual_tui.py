"""The TUI's inline error under a long Chinese line: cut by terminal cells, caret in place.

A wide character (微, 键) takes two cells; the caret line is drawn in cells
(grammar.errors.caret), so the prompt's error window cuts the sentence by cells too.
"""

from __future__ import annotations

import asyncio
import io

import pytest
from rich.console import Console

from kejia.grammar.errors import caret, cells
from kejia.workbench.dialogue.session import open_session
from kejia.workbench.tui.app import CHECK_PAUSE, KejiaApp
from kejia.workbench.tui.widgets.prompt import ErrorLine, PromptInput, _window

# a long sentence whose unknown word (冷冰冰) stands far to the right of 80 cells
LONG = ("如果微波炉的门关着，你按开始键，并且牛奶在微波炉里，那么微波炉就会加热，"
        "然后微波炉会把冷冰冰的牛奶")
UNKNOWN = "冷冰冰"


def _caret_under(context: str, marks: str, word: str) -> tuple[int, int]:
    """(the cell the word starts at in the context line, the cell of the first caret)."""
    return cells(context[:context.index(word)]), marks.index("^")


@pytest.mark.parametrize("width", [20, 31, 40, 57, 80])
def test_the_window_cuts_a_chinese_line_by_cells(width):
    column = LONG.index(UNKNOWN) + 1
    context, marks = caret(LONG, 1, column, len(UNKNOWN)).splitlines()
    shown, under = _window(context, marks, width)
    assert cells(shown) <= width and len(under) <= width
    assert UNKNOWN in shown
    start, first = _caret_under(shown, under, UNKNOWN)
    assert start == first and under.count("^") == cells(UNKNOWN)
    assert shown.startswith("…")


def test_a_wide_character_cut_by_the_edge_is_a_space():
    context, marks = "  书书书书书书书书书书x", "                      ^"
    shown, under = _window(context, marks, 9)
    assert cells(shown) <= 9 and shown.endswith("x") and under.endswith("^")
    assert cells(shown[:shown.index("x")]) == under.index("^")


def test_an_english_line_is_cut_as_before():
    context = "  " + " ".join(["word"] * 30) + " tabel"
    marks = " " * context.index("tabel") + "^^^^^"
    shown, under = _window(context, marks, 40)
    assert len(shown) <= 40 and len(under) <= 40
    assert shown.index("tabel") == under.index("^") and shown.startswith("…")


@pytest.mark.slow
def test_the_prompt_shows_the_caret_under_a_long_chinese_line_at_80_columns(tmp_path):
    session = open_session(tmp_path / "kb")
    app = KejiaApp(session, cursor_blink=False)
    rows: list[str] = []

    async def main() -> None:
        async with app.run_test(size=(80, 24)) as pilot:
            await pilot.pause()
            prompt = app.query_one("#prompt", PromptInput)
            prompt.focus()
            prompt.value = LONG + "变热。"
            prompt.cursor_position = len(prompt.value)
            await pilot.pause(CHECK_PAUSE + 0.05)
            line = app.query_one("#error", ErrorLine)
            for _ in range(100):
                if line.has_class("-shown"):
                    break
                await pilot.pause(0.05)
            assert f"不认识的词“{UNKNOWN}”" in line.message
            width = line.content_size.width
            assert cells(LONG) > width  # the line must be cut to be shown
            console = Console(width=width, file=io.StringIO(), record=True, color_system=None)
            console.print(line.render())
            rows.extend(console.export_text().splitlines())

    try:
        asyncio.run(main())
    finally:
        session.close()
    at = next(i for i, row in enumerate(rows) if i and "^" in row)
    context, marks = rows[at - 1], rows[at]
    start, first = _caret_under(context, marks, UNKNOWN)
    assert start == first and marks.count("^") == cells(UNKNOWN)
