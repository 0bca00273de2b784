"""Completion as the user types Chinese: no spaces, so the word being typed is found by the
grammar (workbench/tui/widgets/prompt.py, complete_chinese)."""

from __future__ import annotations

import asyncio

import pytest

from kejia.workbench.tui.widgets.prompt import WordSuggester


@pytest.fixture(scope="module")
def suggester(rules) -> WordSuggester:
    return WordSuggester(rules.lexicon.vocabulary(), rules.parser.next_words)


@pytest.mark.parametrize(("typed", "completed"), [
    ("从餐厅拿两罐啤", "从餐厅拿两罐啤酒"),  # the noun after a classifier
    ("把红色的瓶子给吉", "把红色的瓶子给吉姆"),  # a name after 给
])
def test_the_chinese_word_being_typed_is_completed(suggester, typed: str,
                                                   completed: str) -> None:
    assert asyncio.run(suggester.get_suggestion(typed)) == completed


def test_a_whole_sentence_gets_no_ghost_characters(suggester) -> None:
    assert asyncio.run(suggester.get_suggestion("书在桌子上")) is None


def test_english_completion_is_unchanged(suggester) -> None:
    assert asyncio.run(suggester.get_suggestion("Put the gre")) == "Put the green"
