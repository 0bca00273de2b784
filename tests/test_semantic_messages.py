"""The semantics' refusals and questions back from templates in data, in the sentence's
language (issue 13 point 4): rules/replies/semantics.en.yaml and semantics.zh.yaml."""

from __future__ import annotations

import string
from pathlib import Path

import pytest

from kejia.grammar import messages as messages_module
from kejia.grammar.errors import KejiaError, MissingRoleError, RuleModuleError, SemanticError
from kejia.grammar.language import force_language
from kejia.grammar.messages import FIELDS, WORDS, load, messages, messages_path, said_in


def _refusal(transformer, text: str) -> SemanticError:
    with pytest.raises(SemanticError) as raised:
        transformer.translate(text)
    return raised.value


def _fields(text: str) -> set[str]:
    return {name for _, name, _, _ in string.Formatter().parse(text) if name is not None}


# --- the two files: every key, the same fields --------------------------------------------

@pytest.mark.parametrize("language", ["en", "zh"])
def test_every_key_has_a_template_in_both_languages(language):
    said = messages(language)
    assert said.language == language
    assert set(said.templates) == set(FIELDS)
    assert set(said.words) == set(WORDS)


def test_a_key_uses_the_same_fields_in_both_languages_but_the_optional_ones():
    english, chinese = messages("en"), messages("zh")
    for key, fields in FIELDS.items():
        optional = {name.rstrip("?") for name in fields if name.endswith("?")}
        used = {}
        for said in (english, chinese):
            template = said.templates[key]
            used[said.language] = _fields(template.message) | _fields(template.hint)
        assert used["en"] - optional == used["zh"] - optional, key
        assert used["en"] | optional >= {name.rstrip("?") for name in fields}, key
    for key in WORDS:
        assert _fields(english.words[key]) == _fields(chinese.words[key]), key


def test_code_with_its_own_errors_says_a_message_in_the_language_of_its_sentence():
    assert said_in("书是红色的桌子。", "not_a_noun", word="红色") == ("“红色”不是名词", "")
    assert said_in("The book is red.", "not_a_noun", word="red") == ("'red' is not a noun", "")


def test_the_code_passes_each_message_exactly_its_fields():
    with pytest.raises(TypeError, match="takes the fields"):
        messages("en").say("not_a_noun", noun="can")
    with pytest.raises(KeyError):
        messages("en").say("no_such_message")


# --- exact messages, in English and in Chinese -----------------------------------------------

@pytest.mark.parametrize(("text", "message"), [
    ("Make the milk red.", "'red' is no state a task can bring about"),
    ("使牛奶变红色。", "“红色”不是一个任务能带来的状态"),
    ("Put it on the table.", "'it' has nothing to refer to before it in this sentence"),
    ("把它放在桌子上。", "这句话里“它”前面没有可以指的东西"),
    ("Find a can and follow her.", "'her' needs a person, but 'a can' is a thing"),
    ("找到一个罐子，然后跟着她。", "“她”指的是一个人，但“一个罐子”是一个东西"),
    ("To open the door, press the start button.",
     "'open' is an action the robot already does"),
    ("要打开门，按开始键。", "“打开”是机器人本来就会做的动作"),
    ("Pressing the button starts heating.",
     "'… starts the heating': what starts heating is not said"),
    ("按按钮会开始加热。", "“……开始加热”：没有说是什么在加热"),
])
def test_a_refusal_is_said_in_the_sentences_language(transformer, text, message):
    assert _refusal(transformer, text).reason == message


def test_a_chinese_refusal_has_its_hint_in_chinese_too(transformer):
    error = _refusal(transformer, "把它放在桌子上。")
    assert error.hint == "请说出是什么东西，比如“书”"
    assert error.key == "no_antecedent_thing"
    assert _refusal(transformer, "Put it on the table.").hint == "name the thing, e.g. 'the book'"


@pytest.mark.parametrize(("text", "question", "role", "verb", "named"), [
    ("Go.", "Where should I go?", "place", "go", ""),
    ("去。", "我应该去哪里？", "place", "go", ""),
    ("Fetch.", "What should I fetch?", "theme", "fetch", ""),
    ("拿。", "我应该拿什么？", "theme", "fetch", ""),
    ("Deliver the coke.", "Where should I deliver it, or to whom?", "recipient", "deliver",
     "it"),
    ("送可乐。", "我应该把它送到哪里，或者送给谁？", "recipient", "deliver", "it"),
    ("Put the book.", "Where should I put it?", "place", "put", "it"),
    ("把书放。", "我应该把它放到哪里？", "place", "put", "it"),
])
def test_a_missing_role_is_asked_back_in_the_sentences_language(transformer, text, question,
                                                                role, verb, named):
    error = _refusal(transformer, text)
    assert isinstance(error, MissingRoleError)
    assert error.question == question
    assert (error.role, error.verb, error.named) == (role, verb, named)


def test_the_missing_role_message_says_what_is_needed_in_chinese(transformer):
    error = _refusal(transformer, "去。")
    assert str(error) == ("1:1: “去”需要一个地方：我应该去哪里？\n"
                          "  去。\n"
                          "  ^^\n"
                          "请在句子里说出来，或者回答这个问题")
    assert _refusal(transformer, "Go.").reason == "'go' needs a place: Where should I go?"


def test_a_person_is_asked_about_as_him_or_her(transformer):
    error = _refusal(transformer, "在书桌旁边见玛丽，然后带领她。")
    assert error.question == "我应该把她带领到哪里？" and error.named == "her"


def test_a_task_to_where_one_is_already_asks_where_else_in_both_languages(transformer):
    assert _refusal(transformer, "Meet Michael at the exit and lead him to the exit.").reason \
        == ("'lead' needs a place other than where it is: Where should I lead him? The exit is "
            "where he is already.")
    assert _refusal(transformer, "在出口见迈克尔，然后带领他到出口。").reason == (
        "“带领”需要另一个地方：我应该把他带领到哪里？他已经在出口了。")


def test_forced_chinese_says_the_refusal_in_chinese(transformer):
    force_language("zh")
    try:
        assert _refusal(transformer, "拿。").question == "我应该拿什么？"
    finally:
        force_language(None)


def test_kejia_plan_asks_back_in_chinese(cli):
    arena = Path(__file__).resolve().parents[1] / "examples" / "gpsr_arena"
    result = cli("plan", "--world", str(arena), "去，然后找水果。")
    assert result.returncode == 1
    assert result.stdout.strip() == "我应该去哪里？"


# --- a bad template file is refused with file:line ---------------------------------------

def _shipped(language: str) -> str:
    return messages_path(language).read_text("utf-8")


def _line(text: str, start: str) -> int:
    return next(i for i, row in enumerate(text.splitlines(), 1) if row.lstrip().startswith(start))


def test_the_templates_are_read_from_the_file(tmp_path):
    changed = tmp_path / "semantics.zh.yaml"
    changed.write_text(_shipped("zh").replace('not_a_noun: "“{word}”不是名词"',
                                              'not_a_noun: "“{word}”不是一个名词"'), "utf-8")
    assert load(changed, "zh").say("not_a_noun", word="红色") == ("“红色”不是一个名词", "")


def test_a_template_with_a_field_it_does_not_have_is_refused_with_file_and_line(tmp_path):
    text = _shipped("zh")
    bad = tmp_path / "semantics.zh.yaml"
    bad.write_text(text.replace('not_a_noun: "“{word}”不是名词"', 'not_a_noun: "“{noun}”不是名词"'),
                   "utf-8")
    with pytest.raises(RuleModuleError) as raised:
        load(bad, "zh")
    assert str(raised.value) == (f"{bad}:{_line(text, 'not_a_noun:')}: 'not_a_noun' has no field "
                                 "{noun}; its fields are: word")


def test_a_template_that_leaves_out_a_field_is_refused_with_file_and_line(tmp_path):
    text = _shipped("en")
    bad = tmp_path / "semantics.en.yaml"
    bad.write_text(text.replace('''message: "'{word}' is no state a task can bring about"''',
                                '''message: "that is no state a task can bring about"'''),
                   "utf-8")
    with pytest.raises(RuleModuleError) as raised:
        load(bad, "en")
    line = _line(text, "message: \"'{word}' is no state a task")
    assert str(raised.value).startswith(f"{bad}:{line}: 'make_not_fluent' leaves out the field "
                                        "{word}")


def test_a_missing_key_and_a_wrong_language_are_refused(tmp_path):
    bad = tmp_path / "semantics.zh.yaml"
    bad.write_text("\n".join(row for row in _shipped("zh").splitlines()
                             if not row.lstrip().startswith("not_a_noun:")), "utf-8")
    with pytest.raises(RuleModuleError, match="'messages' needs 'not_a_noun'"):
        load(bad, "zh")
    with pytest.raises(RuleModuleError, match=r"semantics.zh.yaml:8: language must be 'en'"):
        load(messages_path("zh"), "en")


def test_a_bad_template_file_stops_the_cli_with_exit_2_and_file_and_line(cli, tmp_path,
                                                                         monkeypatch):
    text = _shipped("zh")
    bad = tmp_path / "semantics.zh.yaml"
    bad.write_text(text.replace('ask_place: "我应该{verb}哪里？"', 'ask_place: "我应该{where}？"'),
                   "utf-8")
    monkeypatch.setattr(messages_module, "messages_path", lambda language: bad)
    messages.cache_clear()
    try:
        result = cli("parse", "去。")
    finally:
        messages.cache_clear()
    assert result.returncode == 2
    assert f"{bad}:{_line(text, 'ask_place:')}: 'ask_place' has no field {{where}}" \
        in result.stderr
    assert "Traceback" not in result.stderr
    assert isinstance(RuleModuleError("x"), KejiaError)
