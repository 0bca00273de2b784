"""Refusals of the GPSR forms said in the language of the sentence (issue 13).

A noun that names a term (a gesture, a pose, the time) is no thing to find: the
refusal names its kind by a word of rules/replies/semantics.LANG.yaml (``kind_*``), not by
the lexicon's functor.
"""

from __future__ import annotations

import pytest

from kejia.grammar.errors import SemanticError
from kejia.grammar.messages import WORDS, messages


def refusal(transformer, sentence: str) -> str:
    with pytest.raises(SemanticError) as raised:
        transformer.translate(sentence)
    return raised.value.reason


def test_each_kind_of_term_of_the_lexicon_has_a_word_in_each_language(rules):
    kinds = {(n.term or "").split("(")[0] for n in rules.lexicon.nouns.values() if n.term}
    assert "gesture" in kinds and "pose" in kinds
    for kind in kinds:
        assert f"kind_{kind}" in WORDS, kind
        assert messages("en").word(f"kind_{kind}") == kind  # English: as before
        chinese = messages("zh").word(f"kind_{kind}")
        assert chinese and not chinese.isascii(), (kind, chinese)


@pytest.mark.parametrize(("sentence", "message"), [
    ("找到一个挥手的。", "“一个挥手的”是手势，但“找到”的对象要一个东西或一个人"),
    ("找到名字。", "“名字”是名字，但“找到”的对象要一个东西或一个人"),
    ("带领时间到厨房。", "“时间”是时间，但“带领”的对象要一个人"),
])
def test_a_term_where_a_thing_is_needed_is_refused_with_a_chinese_kind(transformer, sentence,
                                                                       message):
    assert refusal(transformer, sentence) == message


def test_the_english_kind_mismatch_is_said_as_before(transformer):
    assert refusal(transformer, "Find a waving") == (
        "'a waving' is a gesture, but 'find' needs a thing or a person as its theme")
