"""The Chinese LSNL's refusals in Chinese (rules/replies/errors.zh.yaml), and the English
semantics' refusals of a Chinese sentence naming the Chinese word the user wrote (issue 13)."""

from __future__ import annotations

import pytest

from kejia.grammar.errors import LsnlSyntaxError, RuleModuleError, SemanticError, UnknownWordError
from kejia.grammar.zh_errors import errors_path, load


def _refusal(rules, text: str) -> str:
    with pytest.raises(LsnlSyntaxError) as raised:
        rules.parser.parse(text)
    return str(raised.value)


def _semantic_refusal(transformer, text: str) -> SemanticError:
    with pytest.raises(SemanticError) as raised:
        transformer.translate(text)
    return raised.value


# --- the segmenter and the parser -------------------------------------------------------

def test_an_unknown_word_is_said_in_chinese_with_the_words_it_is_close_to(rules):
    assert _refusal(rules, "书在卓子上。") == (
        "1:3: 不认识的词“卓子”\n"
        "  书在卓子上。\n"
        "      ^^^^\n"
        "你是不是想说“桌子”、“瓶子”或“罐子”？")


def test_an_unknown_word_close_to_none_says_where_to_add_it(rules):
    with pytest.raises(UnknownWordError) as raised:
        rules.parser.parse("书在桌子x上。")
    assert str(raised.value) == (
        "1:5: 不认识的词“x”\n"
        "  书在桌子x上。\n"
        "          ^\n"
        "请把它加到中文词典文件里（rules/lexicon/zh/，language: zh）")


def test_an_unexpected_word_says_in_chinese_what_could_stand_there(rules):
    assert _refusal(rules, "给红色一个瓶子。") == (  # 给桌子…: tests/test_zh_names.py
        "1:2: 这里不能用“红色”\n"
        "  给红色一个瓶子。\n"
        "    ^^^^\n"
        "这里可以接：名词（书、桌子……）、名字（吉姆……）、代词（我、它……）、“在”")  # GPSR: 给在…


def test_a_sentence_that_ends_too_soon_says_so_in_chinese(rules):
    assert _refusal(rules, "把红色的瓶子") == (
        "1:7: 句子到这里就结束了，还缺少后面的部分\n"
        "  把红色的瓶子\n"
        "              ^\n"
        "这里可以接：方位词（上、里）、动词（给、拿、放……）、“，”或“,”、“从”、“都”、“给”、“和”")


def test_english_syntax_errors_stay_english(rules):
    assert "unknown word 'rde'" in _refusal(rules, "Give Jim a rde bottle.")
    assert "expected " in _refusal(rules, "Put the book on.")


def test_the_cli_says_it_in_chinese_and_exits_2_without_a_traceback(cli):
    result = cli("parse", "卓子上有书。")
    assert result.returncode == 2
    assert result.stderr == ("<text>:1:1: 不认识的词“卓子”\n"
                             "  卓子上有书。\n"
                             "  ^^^^\n"
                             "你是不是想说“桌子”、“瓶子”或“罐子”？\n")
    assert "Traceback" not in result.stderr


# --- the English semantics, for a Chinese sentence --------------------------------------

def test_a_pronoun_with_nothing_before_it_is_named_as_written(transformer):
    error = _semantic_refusal(transformer, "把它放在桌子上。")
    assert str(error) == ("1:2: 这句话里“它”前面没有可以指的东西\n"
                          "  把它放在桌子上。\n"
                          "    ^^\n"
                          "请说出是什么东西，比如“书”")


def test_a_state_no_task_brings_about_is_named_as_written(transformer):
    error = _semantic_refusal(transformer, "使牛奶变红色。")
    assert error.reason == "“红色”不是一个任务能带来的状态"


def test_a_verb_missing_its_object_is_named_as_written_with_the_caret_under_it(transformer):
    error = _semantic_refusal(transformer, "拿。")
    assert error.reason == "“拿”需要一个东西：我应该拿什么？"
    assert error.context == "  拿。\n  ^^"


def test_a_word_chinese_leaves_out_is_not_given_the_neighbours_characters(transformer):
    # 拿给我: the thing is left out; English says 'it', at 拿's position — not 拿 itself,
    # and not 它, which the user did not say
    error = _semantic_refusal(transformer, "拿给我。")
    assert error.reason == "“拿”没有说拿什么，这句话前面也没有可以指的东西"


def test_english_refusals_keep_the_english_word(transformer):
    assert _semantic_refusal(transformer, "Fetch.").reason == \
        "'fetch' needs a thing: What should I fetch?"
    assert _semantic_refusal(transformer, "Put it on the table.").reason.startswith(
        "'it' has nothing to refer to")


# --- the templates are data, checked -----------------------------------------------------

def test_the_templates_are_read_from_the_file(tmp_path):
    changed = tmp_path / "errors.zh.yaml"
    changed.write_text(errors_path().read_text("utf-8").replace(
        'unknown_word: "不认识的词“{word}”"', 'unknown_word: "词典里没有“{word}”"'), "utf-8")
    assert load(changed).say("unknown_word", word="卓子") == "词典里没有“卓子”"


def test_a_template_with_a_field_it_does_not_have_is_refused_with_file_and_line(tmp_path):
    text = errors_path().read_text("utf-8")
    line = next(i for i, row in enumerate(text.splitlines(), 1) if "unexpected:" in row)
    bad = tmp_path / "errors.zh.yaml"
    bad.write_text(text.replace('"这里不能用“{word}”"', '"这里不能用“{token}”"'), "utf-8")
    with pytest.raises(RuleModuleError) as raised:
        load(bad)
    assert str(raised.value) == (f"{bad}:{line}: message 'unexpected' has no field {{token}}; "
                                 "its fields are: word")


def test_a_missing_template_is_refused(tmp_path):
    bad = tmp_path / "errors.zh.yaml"
    bad.write_text("\n".join(row for row in errors_path().read_text("utf-8").splitlines()
                             if not row.lstrip().startswith("ends_too_soon:")), "utf-8")
    with pytest.raises(RuleModuleError, match="'messages' needs 'ends_too_soon'"):
        load(bad)


def test_a_text_too_long_is_refused_in_chinese(rules):
    with pytest.raises(UnknownWordError) as raised:
        rules.parser.parse("书" * 481)
    assert str(raised.value) == "这段文字超过480个词和符号：请分成几个短一些的句子"
