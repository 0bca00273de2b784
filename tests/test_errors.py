"""Bad sentences get a clear message with position and caret; nothing else."""

from __future__ import annotations

import pytest

from kejia.grammar.errors import LsnlSyntaxError, SemanticError, UnknownWordError


def _error(rules, text: str) -> LsnlSyntaxError:
    from kejia.transform.engine import Transformer

    with pytest.raises(LsnlSyntaxError) as caught:
        Transformer(rules).translate(text)
    return caught.value


def test_unknown_word_names_position_caret_and_suggestion(rules):
    error = _error(rules, "Bring me the bok.")
    assert isinstance(error, UnknownWordError)
    assert (error.line, error.column) == (1, 14)
    assert error.context.splitlines()[1].index("^") - 2 == 13  # under the 'b' of 'bok'
    assert "did you mean 'book'" in error.hint


def test_unknown_word_without_close_match_says_how_to_add_it(rules):
    error = _error(rules, "Bring me the zyzzyva.")
    assert "lexicon" in error.hint and "--rules" in error.hint


def test_syntax_error_lists_what_could_come_next(rules):
    error = _error(rules, "The book is on")
    assert "a preposition needs a noun phrase after it" in error.reason
    assert "a determiner (the, a, …)" in error.expected


def test_a_sentence_that_stops_early_says_so(rules):
    error = _error(rules, "Put the")
    assert error.reason == "the sentence ends too soon"  # was "unexpected the end of …"
    assert "a noun" in ", ".join(error.expected)


def test_position_on_a_later_line(rules):
    error = _error(rules, "The book is on the table.\nPut the cup on.")
    assert error.line == 2 and error.column == 15


def test_semantic_error_points_at_the_pronoun(rules):
    error = _error(rules, "Put it on the table.")
    assert isinstance(error, SemanticError)
    assert error.column == 5 and "^^" in error.context


@pytest.mark.parametrize("text", ["\x00", "Open the door\x1b[2J", "Open\tthe door\r\n", "\u202e"])
def test_control_characters_are_refused_or_ignored_cleanly(rules, text):
    from kejia.transform.engine import Transformer

    try:
        Transformer(rules).translate(text)
    except LsnlSyntaxError as error:
        assert error.line >= 1 and "\x1b" not in error.reason


def test_very_long_input_is_refused_with_the_limit(rules):
    error = _error(rules, "Bring me the book and " * 500 + "open the door.")
    assert "limit" in error.reason


def test_many_words_are_refused_with_the_limit(rules):
    error = _error(rules, "Open the door, " * 200 + "open the door.")
    assert "limit" in str(error)


def test_empty_text(rules):
    assert "empty" in _error(rules, "   ").reason


def test_a_huge_number_is_refused_quickly(rules):
    error = _error(rules, "Fetch " + "9" * 4400 + " cans.")
    assert "a number of things must be from 1 to 20" in error.reason


def test_coordination_cannot_multiply_referents_without_bound(rules):
    text = "Give 20 men 20 cans" + " and 20 cans" * 20 + "."
    error = _error(rules, text)
    assert "names more than 60 things" in error.reason


def test_sixty_things_still_transform(transformer):
    text = "Bring me " + " and ".join(["the book", "the cup"] * 2) + " and three cans."
    assert transformer.translate(text)
