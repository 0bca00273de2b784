"""Chinese text in the TUI breaks between characters, never before a closing sign.

Rich and Textual fold a text without spaces at any character, so a line could start
with ，or 。 (workbench/tui/widgets/_text.py wraps text with wide characters itself).
"""

from __future__ import annotations

from rich.text import Text

from kejia.workbench.tui.widgets._text import Wrapped, breaks, wrapped

QUESTION = "你说的“罐子”是指哪一个：绿色的罐子还是红色的罐子？"


def _lines(text: str, width: int) -> list[str]:
    cuts = [0, *breaks(text, width), len(text)]
    return [text[a:b].rstrip() for a, b in zip(cuts, cuts[1:], strict=False)]


def test_a_closing_sign_stays_with_the_character_before_it():
    # 12 cells: six characters (“ and ” are one cell each); 子？ goes down together
    assert _lines(QUESTION, 12) == ["你说的“罐子”", "是指哪一个：", "绿色的罐子还", "是红色的罐",
                                    "子？"]
    # a unit wider than the line is folded; the sign takes its character along
    assert _lines("green_can、", 9) == ["green_ca", "n、"]


def test_an_opening_sign_stays_with_the_character_after_it():
    assert _lines("一二三（四）", 7) == ["一二三", "（四）"]


def test_english_words_and_ids_are_not_split_inside_chinese():
    assert _lines("编号：green_can、red_can", 12) == ["编号：", "green_can、", "red_can"]
    assert _lines("a green can", 7) == ["a green", "can"]
    # an action's term is one word, its brackets included
    assert _lines("计划（pick_up(red_can), put_on(red_can,table1)）", 24) == [
        "计划（pick_up(red_can),", "put_on(red_can,table1)）"]


def test_text_without_wide_characters_is_left_to_textual():
    english = Text("Which one do you mean by 'the can'?")
    assert wrapped(english) is english
    chinese = wrapped(Text(QUESTION))
    assert isinstance(chinese, Wrapped) and str(chinese) == QUESTION
    assert str(chinese.lines(12)).split("\n") == _lines(QUESTION, 12)
