"""The robot's words from templates in data (rules/replies/), in the user's language."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from kejia.grammar.errors import KejiaError
from kejia.grammar.language import detect_language
from kejia.workbench.dialogue import session as session_module
from kejia.workbench.dialogue import templates
from tests.balance_case import FALL, NORM

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
TWO_BEERS = EXAMPLES / "two_beers" / "world.yaml"
FETCH = "Fetch two beers from the dining room."
EN = (Path(__file__).resolve().parent.parent / "rules" / "replies" / "en.yaml").read_text("utf-8")


# --- the templates are checked when read: file:line, what is wrong ----------------------------
def broken(tmp_path: Path, old: str, new: str) -> tuple[Path, int]:
    """en.yaml with `old` replaced by `new`, and the line `old` starts on."""
    assert EN.count(old) == 1
    path = tmp_path / "en.yaml"
    path.write_text(EN.replace(old, new), "utf-8")
    return path, EN[:EN.index(old)].count("\n") + 1


@pytest.mark.parametrize("old, new, message", [
    ('  forgot: "Forgot [{id}] {text}"', '  forgot: "Forgot [{ident}] {text}"',
     "unknown placeholder {ident} in 'forgot'; its placeholders are: {id}, {text}"),
    ('  forgot: "Forgot [{id}] {text}"', '  forgot: "Forgot [{id}]"',
     "'forgot' lacks the placeholder {text}"),
    ('  forgot: "Forgot [{id}] {text}"', '  forgot: "Forgot [{id}] {text.__class__}"',
     "{text.__class__} is not a plain placeholder"),
    ('  forgot: "Forgot [{id}] {text}"', '  forgot: "Forgot [{id}] {text!r}"',
     "{text!r} is not a plain placeholder"),
    ('  forgot: "Forgot [{id}] {text}"', '  forgot: "Forgot [{id}] {text:>99999}"',
     "{text:>99999} is not a plain placeholder"),
    ('  forgot: "Forgot [{id}] {text}"', '  forgot: "Forgot [{id}] {text"',
     "'forgot': "),
    ('  forgot: "Forgot [{id}] {text}"', '  forgott: "Forgot [{id}] {text}"',
     "unknown key 'forgott' in 'replies'"),
    ('  push: "push {button}"', '  press: "press {button}"', "unknown action 'press'"),
    ('  push: "push {button}"', '  push: "push {door}"', "unknown placeholder {door} in 'push'"),
    ('  plan_nothing: "Nothing to do: that holds already."',
     '  plan_nothing: {one: "x", other: "y"}', "'plan_nothing' does not count"),
])
def test_a_wrong_template_is_refused_with_its_line(tmp_path, old, new, message):
    path, line = broken(tmp_path, old, new)
    with pytest.raises(KejiaError) as refused:
        templates.load(path, "en")
    assert str(refused.value).startswith(f"{path}:{line}: ")
    assert message in str(refused.value)


def test_a_missing_reply_is_named(tmp_path):
    path, _ = broken(tmp_path, '  forgot: "Forgot [{id}] {text}"\n', "")
    with pytest.raises(KejiaError, match=r"'replies' needs 'forgot'"):
        templates.load(path, "en")


def test_a_counted_template_needs_its_other_form(tmp_path):
    path, line = broken(tmp_path, '{one: "Plan of {count} step:", other: "Plan of {count} steps:"}',
                        '{one: "Plan of {count} step:"}')
    with pytest.raises(KejiaError, match=rf":{line}: 'plan_heading' needs 'other'"):
        templates.load(path, "en")


def test_a_broken_template_stops_the_cli_at_start(tmp_path, monkeypatch, cli):
    path, line = broken(tmp_path, '  nothing_to_undo: "There is nothing to undo."',
                        '  nothing_to_undo: "There is nothing to {undo}."')
    for name in ("zh.yaml", "zh_words.yaml"):
        (tmp_path / name).write_text((templates.folder() / name).read_text("utf-8"), "utf-8")
    monkeypatch.setattr(templates, "folder", lambda: tmp_path)
    monkeypatch.setattr(templates, "_loaded", {})
    done = cli("ask", "--kb", str(tmp_path / "kb"), "--world", str(TWO_BEERS), "Undo.")
    assert done.returncode == 2
    assert f"{path}:{line}: unknown placeholder {{undo}} in 'nothing_to_undo'" in done.stderr
    assert "Traceback" not in done.stderr


def test_every_language_has_every_reply():
    for lang in ("en", "zh"):
        said = templates.replies(lang)
        assert set(said.replies) == set(templates.REPLIES)
        assert set(said.plan) == set(templates.PLAN)


# --- English as before -------------------------------------------------------------------------
def test_english_replies_are_the_words_they_were(fresh_session):
    session = fresh_session(TWO_BEERS)
    assert session.say("Why?").text == ("There is nothing to explain yet: give me a task or ask "
                                        "a question, then ask \"Why?\".")
    assert session.say("Undo.").text == "There is nothing to undo."
    assert session.say("The kitchen door is open.").text.startswith(
        "Learned [1] The kitchen door is open.")
    refused = session.say("The kitchen door is not open.")
    assert refused.text.split("\n") == [
        "I cannot accept that: it contradicts what I know. Nothing was changed.",
        "  [1] The kitchen door is open."]
    assert session.say("Undo.").text == "Took back [1] The kitchen door is open."
    plan = session.say(FETCH)
    assert plan.text.split("\n")[:2] == ["Plan of 6 steps:", "  1. goto(table1)"]
    assert session.say("Forget the last sentence.").text == (
        "There is nothing to forget: nothing taught is in force.")


# --- Chinese ----------------------------------------------------------------------------------
def test_a_chinese_session_replies_in_chinese(fresh_session):
    session = fresh_session(TWO_BEERS, lang="zh")
    assert session.say("Why?").text == ("还没有什么可以解释的：先给我一个任务或问一个问题，"
                                        "再问“为什么？”。")
    assert session.say("Undo.").text == "没有可以撤销的。"
    learned = session.say("The kitchen door is open.")
    assert learned.kind == "learned" and learned.text.startswith(
        "学会了 [1] The kitchen door is open.")
    refused = session.say("The kitchen door is not open.")
    assert refused.kind == "refused"
    assert refused.text.split("\n") == ["我不能接受：这与我所知道的相矛盾。什么都没有改变。",
                                        "  [1] The kitchen door is open."]
    why = session.say("Why?")
    assert why.text.startswith("我拒绝了“The kitchen door is not open.”，因为它与以下内容矛盾：")
    assert session.say("Undo.").text == "收回了 [1] The kitchen door is open."
    plan = session.say(FETCH)
    assert plan.text.split("\n")[0] == "计划共6步："
    assert plan.words == "我会去餐厅，拿两罐啤酒，回来，把它们给你。"
    assert plan.to_json()["words"] == plan.words


def test_a_refusal_to_forget_is_said_in_chinese(fresh_session):
    session = fresh_session(lang="zh")
    session.say(FALL)
    session.say(NORM)
    session.say("The green can is on the table.")
    assert session.say("Forget that the green can is on the table.").kind == "nothing"
    off = session.say("Forget the last sentence.")
    assert off.text == f"忘记了 [2] {NORM}"


def test_the_language_follows_the_last_sentence(fresh_session):
    session = fresh_session(TWO_BEERS)
    assert session.lang == "en"
    assert session.say("厨房门开着。").text.startswith("学会了 [1] 厨房门开着。")
    assert session.lang == "zh"
    assert session.say("Undo.").text == "Took back [1] 厨房门开着。"
    assert session.lang == "en"
    assert session.say("撤销。").text == "没有可以撤销的。"


def test_a_forced_language_stays(fresh_session):
    session = fresh_session(TWO_BEERS, lang="zh")
    assert session.say("Undo.").text == "没有可以撤销的。"
    assert session.lang == "zh"


def test_an_unknown_language_is_refused(fresh_session):
    with pytest.raises(KejiaError, match="no language 'fr'; the languages are: en, zh"):
        fresh_session(TWO_BEERS, lang="fr")


def test_a_reply_made_in_the_spare_worker_is_in_the_turns_language(fresh_session, monkeypatch):
    """"Why?" is explained in a worker forked before the turn: it gets the turn's language."""
    session = fresh_session(TWO_BEERS)
    assert session.say(FETCH).kind == "plan"
    session.prepare()  # forked while the language was English
    monkeypatch.setattr(session_module, "language_of", lambda text: "zh")
    why = session.say("Why?")
    assert why.kind == "explanation"
    assert why.text.startswith(f"“{FETCH}”的计划（goto(table1), ")


def test_detect_language():
    assert detect_language("书在桌子上。") == "zh"
    assert detect_language("Put the green can on the table.") == "en"
    assert detect_language("Bring me the 书.") == "zh"


# --- --say on the command line -----------------------------------------------------------------
def test_kejia_plan_says_the_plan(cli):
    done = cli("plan", "--say", FETCH, "--world", str(TWO_BEERS))
    assert done.returncode == 0
    assert done.stdout.splitlines()[-1] == ("I will go to the dining room, take both beers, come "
                                            "back and give them to you.")
    plain = cli("plan", FETCH, "--world", str(TWO_BEERS))
    assert "I will" not in plain.stdout


def test_kejia_plan_json_has_the_words(cli):
    import json

    done = cli("plan", "--say", "--json", "Go to the kitchen.", "--world", str(TWO_BEERS))
    assert json.loads(done.stdout)["words"] == ("I will go to the dining room, open the kitchen "
                                                "door and go to the kitchen.")


def test_kejia_ask_says_the_plan(cli, tmp_path):
    done = cli("ask", "--say", "--kb", str(tmp_path / "kb"), "--world", str(TWO_BEERS), FETCH)
    assert done.returncode == 0
    lines = done.stdout.splitlines()
    assert lines[0] == "Plan of 6 steps:"
    assert lines[-1] == ("I will go to the dining room, take both beers, come back and give "
                         "them to you.")
    quiet = cli("ask", "--kb", str(tmp_path / "kb"), FETCH)
    assert not re.search("I will", quiet.stdout)


def test_answers_are_said_in_the_sessions_language(fresh_session):
    english, chinese = fresh_session(), fresh_session(lang="zh")
    assert english.say("Where is the red can?").text == (
        "The red can is on end1, the sticking-out end of board1.")
    # the phrase is the user's own words (here English); the rest is Chinese
    assert chinese.say("Where is the red can?").text == "The red can在木板伸出的一端上。"
    assert english.say("Is the red can on the table?").text == "Not as far as I know."
    assert chinese.say("Is the red can on the table?").text == "据我所知不是。"
    assert chinese.say("The green can is on the table.").kind == "learned"
    assert chinese.say("Is the green can on the table?").text == "是的。"
    assert chinese.say("Where is the green can?").text == "The green can在桌子（table1）上。"
    assert chinese.say("What is on the table?").text == "在the table上：绿色的罐子。"


def test_a_language_forced_for_every_text_is_the_replies_language(fresh_session):
    from kejia.grammar.language import force_language

    session = fresh_session(TWO_BEERS)
    force_language("zh")  # what --lang zh does
    try:
        assert session.say("Undo.").text == "没有可以撤销的。"
    finally:
        force_language(None)
    assert session.say("Undo.").text == "There is nothing to undo."


# --- a dialogue in Chinese (the Chinese LSNL): the replies follow it ---------------------------
ZH_FALL = "如果一个物体在木板伸出的一端上，并且木板的另一端上什么都没有，那么它会掉下来。"
ZH_NORM = "什么都不能掉下来。"
ZH_TASK = "把绿色的罐子放在桌子上。"


def test_the_two_beers_said_in_chinese_are_answered_in_chinese(fresh_session):
    session = fresh_session(TWO_BEERS)
    learned = session.say("不要打开厨房门。")
    assert learned.text.startswith("学会了 [1] 不要打开厨房门。")
    assert session.say("忘记不要打开厨房门。").text == "忘记了 [1] 不要打开厨房门。"
    plan = session.say("从餐厅拿两罐啤酒。")
    assert plan.text.split("\n")[0] == "计划共6步："
    assert plan.words == "我会去餐厅，拿两罐啤酒，回来，把它们给你。"
    assert session.say("为什么？").text.startswith("“从餐厅拿两罐啤酒。”的计划（goto(table1), ")
    assert session.say("吉姆在哪里？").text == "吉姆在客厅里。"
    assert session.say("Where is Jim?").text == "Jim is in the living room."


def test_the_balance_board_taught_in_chinese(fresh_session):
    session = fresh_session()
    assert session.say(ZH_FALL).kind == "learned"
    assert session.say(ZH_NORM).kind == "learned"
    plan = session.say(ZH_TASK)
    assert plan.text.split("\n")[0] == "计划共4步："
    assert plan.words == "我会拿红色的罐子，把它放在桌子上，拿绿色的罐子，把它放在桌子上。"
    refused = session.say("绿色的罐子在桌子上。")
    assert refused.text.split("\n")[:3] == ["我不能接受：这与我所知道的相矛盾。什么都没有改变。",
                                            f"  [1] {ZH_FALL}", f"  [2] {ZH_NORM}"]
