"""A world's own names in Chinese sentences (issue 13): its ids in Latin letters, numbered ids
by their number, and the suggestions for an unknown Chinese word."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kejia.grammar.errors import KejiaError, UnknownWordError
from kejia.kb.world import load_world
from kejia.transform.canonical import difference
from kejia.transform.engine import Transformer
from kejia.workbench.cli import main
from kejia.workbench.world_words import rules_for

FIXTURES = Path(__file__).parent / "fixtures"
STUDY = FIXTURES / "study_world.yaml"  # study_door, workbench, shelf2, hammer1, ball1, ball2, zoe
HOME = FIXTURES / "quantifiers" / "world.yaml"  # cup1, cup2, can1, can2, table1, shelf1


@pytest.fixture(scope="module")
def study(rules) -> Transformer:
    return Transformer(rules_for(rules, load_world(STUDY)))


@pytest.fixture(scope="module")
def home(rules) -> Transformer:
    return Transformer(rules_for(rules, load_world(HOME)))


def asp(transformer: Transformer, sentence: str) -> str:
    return "\n".join(r.text for t in transformer.translate(sentence) for r in t.rules)


def same_meaning(transformer: Transformer, chinese: str, english: str) -> None:
    chinese_asp, english_asp = asp(transformer, chinese), asp(transformer, english)
    assert difference(english_asp, chinese_asp, "world") == ([], []), (chinese_asp, english_asp)


# --- ids in Latin letters ------------------------------------------------------------

@pytest.mark.parametrize(("chinese", "english"), [
    ("不要打开study_door。", "Do not open the study door."),
    ("把ball1给我。", "Give ball1 to me."),
    ("把ball 1给我。", "Give ball 1 to me."),
    ("把Ball1放在workbench上。", "Put ball1 on the workbench."),
    ("去study。", "Go to the study."),
    ("把hammer1给zoe。", "Give hammer1 to Zoe."),
    ("把hammer给我。", "Give the hammer to me."),  # a sort of the world, too
    ("拿起ball2，然后把它放在shelf2上。", "Pick up ball2 and then put it on shelf2."),
])
def test_a_worlds_ids_in_latin_letters_are_words_of_a_chinese_sentence(study, chinese, english):
    assert "不" in chinese or "把" in chinese or "去" in chinese  # the Chinese grammar reads it
    same_meaning(study, chinese, english)


def test_a_latin_word_is_no_word_without_the_world(transformer):
    with pytest.raises(UnknownWordError, match="不认识的词“study_door”") as error:
        transformer.translate("不要打开study_door。")
    assert "kejia plan --world W" in str(error.value)


def test_a_latin_word_the_world_lacks_is_refused_with_its_close_ids(study):
    with pytest.raises(UnknownWordError) as error:
        study.translate("把bal1给我。")
    message = str(error.value)
    assert "1:2: 不认识的词“bal1”" in message and "“ball1”" in message
    assert "^^^^" in message  # the caret under the four letters


def test_a_latin_id_keeps_its_kind_for_the_mismatch(capsys):
    with pytest.raises(SystemExit) as exited:
        main(["plan", "--world", str(STUDY), "抓study。"])
    assert int(exited.value.code) != 0
    assert "“study”是一个地方，但“抓”的对象要一个东西" in capsys.readouterr().out


def test_a_latin_id_does_not_swallow_a_longer_run(study):
    with pytest.raises(UnknownWordError, match="不认识的词“ball12”"):
        study.translate("把ball12给我。")


# --- numbered ids by number --------------------------------------------------------

@pytest.mark.parametrize(("chinese", "english"), [
    ("把2号杯子放在桌子上。", "Put cup 2 on the table."),
    ("把二号杯子放在1号架子上。", "Put cup 2 on shelf 1."),
    ("把杯子2给我。", "Give cup2 to me."),
    ("把第二个杯子给我。", "Give the second cup to me."),
    ("2号杯子在架子上。", "Cup 2 is on the shelf."),
    ("不要拿起1号罐子。", "Do not pick up can 1."),
    ("把cup1和2号杯子都放在桌子上。", "Put cup1 on the table and put cup2 on the table."),
])
def test_a_numbered_id_said_by_its_number(home, chinese, english):
    same_meaning(home, chinese, english)
    assert "cup" not in chinese or "cup1(" in asp(home, chinese) or "cup2(" in asp(home, chinese)


def test_a_number_the_world_has_no_id_for_is_refused_at_its_words(home):
    with pytest.raises(KejiaError) as error:
        home.translate("把3号杯子给我。")
    message = str(error.value)
    assert "1:2: “3号杯子”不是这个世界里的东西" in message and "cup3" in message


def test_a_numbered_id_is_one_thing_without_other_words(home):
    with pytest.raises(KejiaError, match="带编号的东西只有一个"):
        home.translate("把2号红杯子给我。")


def test_kejia_plan_gives_the_english_commands_plan(capsys):
    def plan(task: str) -> tuple[int, str]:
        with pytest.raises(SystemExit) as exited:
            main(["plan", "--world", str(HOME), task])
        out = capsys.readouterr().out  # the steps: the heading is in the task's language
        return int(exited.value.code), "\n".join(s for s in out.splitlines() if s[:2] == "  ")

    english = plan("Put cup 2 on the table.")
    assert english[0] == 0 and "put_on(cup2,table1)" in english[1]
    for chinese in ("把2号杯子放在桌子上。", "把杯子2放在桌子上。", "把cup2放在桌子上。",
                    "把第二个杯子放在桌子上。"):
        assert plan(chinese) == english


def test_kejia_plan_in_the_study_keeps_the_door_closed(capsys):
    with pytest.raises(SystemExit) as exited:
        main(["plan", "--world", str(STUDY), "--teach", "不要打开study_door。", "把ball1给我。"])
    assert int(exited.value.code) == 1
    assert "closed(study_door)" in capsys.readouterr().out  # the text is in the task's language


def test_the_session_on_a_world_understands_its_ids_in_chinese(tmp_path):
    from kejia.workbench.dialogue.session import open_session

    session = open_session(tmp_path / "kb", STUDY)
    try:
        assert session.check("不要打开study_door。") is None
        # 球 is no word: the world's sort (ball) is English, a Chinese name needs a lexicon entry
        assert session.check("把2号球给我。") is not None
    finally:
        session.close()


# --- suggestions for an unknown Chinese word ----------------------------------------

@pytest.mark.parametrize(("typo", "first"), [
    ("卓子", "桌子"),    # one character for another, in its place
    ("子桌", "桌子"),    # two swapped
    ("卧房", "卧室"),    # the shared character where it stands, first (not 房间)
    ("红瓶", "红色"),    # one edit from 红色, two from 瓶子
    ("厨房问", "厨房门"),
    ("洗碗几", "洗碗机"),
    ("客听", "客厅"),
])
def test_an_unknown_word_suggests_the_closest_first(rules, typo, first):
    from kejia.grammar.zh_lexicon import _table, nearest, read_zh_lexicon

    assert nearest(typo, _table(read_zh_lexicon(rules.lexicon)))[0] == first


def test_the_suggestion_is_in_the_message(transformer):
    with pytest.raises(UnknownWordError, match="你是不是想说“卧室”"):
        transformer.translate("吉姆在卧房里。")


def test_a_chinese_word_in_latin_letters_stays_the_lexicons(tmp_path):
    from kejia.transform.ruleset import load_rules

    folder = tmp_path / "rules"
    folder.mkdir()
    (folder / "zh.yaml").write_text("lexicon: 1\nlanguage: zh\nnouns:\n  TV: box\n",
                                    encoding="utf-8")
    world = rules_for(load_rules([folder]), load_world(STUDY))
    assert asp(Transformer(world), "把TV给我。") == asp(Transformer(world), "Give the box to me.")


def test_latin_letters_unlike_an_id_are_a_word_to_add(transformer):
    with pytest.raises(UnknownWordError, match="请把它加到中文词典文件里"):
        transformer.translate("把book给我。")


def test_gei_with_furniture_says_to_put_it_there(rules):
    with pytest.raises(KejiaError) as error:
        rules.parser.parse("给桌子一个红瓶子。")
    message = str(error.value)
    assert message.startswith(
        "1:2: 这里不能用“桌子”：“给桌子一个红瓶子”是把一个红瓶子交给一个人，而桌子不是人")
    assert message.endswith("    ^^^^\n要把它放在那里，请说“把一个红瓶子放在桌子上。”")


def test_a_place_before_a_verb_after_a_comma_stays_a_task(transformer):
    # 在…的 as a sentence's subject is refused (relative.yaml); after a comma 在 is a place
    assert difference(asp(transformer, "Go to the kitchen and find a person in the kitchen."),
                      asp(transformer, "去厨房，在厨房里找到一个人。"), "") == ([], [])


def test_a_chinese_name_for_a_worlds_id_is_a_lexicon_entry_in_a_rules_folder(tmp_path, capsys):
    # the world's ids are English words of the lexicon once the world is loaded; a Chinese
    # word naming one is data in the user's own folder, no code and no world-file key
    folder = tmp_path / "my_rules"
    folder.mkdir()
    (folder / "study.zh.yaml").write_text(
        "lexicon: 1\nlanguage: zh\nnouns:\n  书房门: study door\n  书房: study\n"
        "  锤子: hammer\n  工作台: workbench\n", encoding="utf-8")
    plans = []
    for task in ("把锤子放在工作台上，然后去书房。",
                 "Put the hammer on the workbench and then go to the study."):
        with pytest.raises(SystemExit) as exited:
            main(["plan", "--json", "--world", str(STUDY), "--rules", str(folder), task])
        out = capsys.readouterr().out
        assert int(exited.value.code) == 0, out
        plans.append([step["action"] for step in json.loads(out)["steps"]])
    assert plans[0] == plans[1] and "open(study_door)" in plans[0]
    # without the folder the Chinese word is unknown, with the world's ids as the way out
    with pytest.raises(SystemExit) as exited:
        main(["plan", "--world", str(STUDY), "把锤子放在工作台上。"])
    assert int(exited.value.code) == 2
    assert "不认识的词“锤子”" in capsys.readouterr().err
