"""The Chinese LSNL (issue 13): segmenter, grammar, the same DRS as English, errors, CLI."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from kejia.grammar.drs import DRS, Box, Implication, Negation
from kejia.grammar.errors import LsnlSyntaxError, RuleModuleError, UnknownWordError, caret, cells
from kejia.grammar.language import detect_language, force_language, language_of
from kejia.grammar.zh_acts import zh_act
from kejia.grammar.zh_lexicon import segment
from kejia.transform.canonical import difference
from kejia.transform.engine import Transformer
from kejia.transform.ruleset import load_rules
from kejia.workbench.dialogue.dialogue_acts import read_act
from kejia.workbench.runners.zh_golden import Pair, load_pairs, run_pair

GOLDEN_ZH = Path(__file__).parent / "golden" / "zh"


def words(rules, text):
    return [(t.value, t.type) for t in segment(text, rules.parser.zh.zh)]


# --- language -------------------------------------------------------------------------

def test_detect_language_by_cjk_characters():
    assert detect_language("书在桌子上。") == "zh"
    assert detect_language("The book is on the table.") == "en"
    assert detect_language("Put ball 1 on table2, then go.") == "en"
    assert detect_language("Give Jim the 书.") == "zh"  # one CJK character is enough
    assert detect_language("书在桌子上") == "zh"


def test_forced_language_wins_over_the_text_and_is_undone():
    force_language("zh")
    try:
        assert language_of("The book is on the table.") == "zh"
    finally:
        force_language(None)
    assert language_of("The book is on the table.") == "en"
    with pytest.raises(ValueError, match="unknown language 'fr'"):
        force_language("fr")


# --- segmenting -----------------------------------------------------------------------

def test_segmenter_takes_the_longest_word(rules):
    assert words(rules, "两罐啤酒") == [("两", "NUM"), ("罐", "CL"), ("啤酒", "N")]
    assert words(rules, "红瓶子") == [("红", "ADJ"), ("瓶子", "N")]  # not 红 + 瓶 (classifier)
    assert words(rules, "厨房门开着") == [("厨房门", "N"), ("开着", "STATE")]
    assert words(rules, "伸出的一端") == [("伸出", "ADJ"), ("的", "_DE"), ("一端", "N")]
    assert words(rules, "2罐") == [("2", "NUM"), ("罐", "CL")]


def test_unknown_characters_are_an_error_at_their_column_with_the_nearest_words(rules):
    with pytest.raises(UnknownWordError) as raised:
        rules.parser.parse("书在卓子上。")
    error = raised.value
    assert (error.line, error.column) == (1, 3)
    assert "不认识的词“卓子”" in str(error)
    assert "“桌子”" in error.hint
    # the caret stands under 卓子, two cells per character
    assert error.context.splitlines()[1] == "  " + " " * 4 + "^" * 4


def test_an_unknown_latin_word_in_chinese_text_is_named(rules):
    with pytest.raises(UnknownWordError, match=r"1:5: 不认识的词“x”"):
        rules.parser.parse("书在桌子x上。")


# --- carets ---------------------------------------------------------------------------

def test_caret_counts_two_cells_for_a_wide_character():
    assert cells("书a，") == 5
    assert caret("书在桌子上。", 1, 3, 2) == "  书在桌子上。\n      ^^^^"
    assert caret("Give Jim a rde bottle.", 1, 12, 3) == \
        "  Give Jim a rde bottle.\n             ^^^"


def test_syntax_error_points_under_the_chinese_word(rules):
    with pytest.raises(LsnlSyntaxError) as raised:
        rules.parser.parse("给桌子一个红瓶子。")
    assert "这里不能用“桌子”" in str(raised.value)
    assert raised.value.context.splitlines()[1] == "    ^^^^"


def test_a_sentence_that_ends_too_soon_says_what_may_follow(rules):
    with pytest.raises(LsnlSyntaxError) as raised:
        rules.parser.parse("书在")
    assert "句子到这里就结束了" in str(raised.value)
    assert any("名词" in e for e in raised.value.expected)


# --- the same DRS ---------------------------------------------------------------------

def _plain(box: Box) -> tuple:
    """A box without what names the words (phrases), recursively."""
    conditions = []
    for condition in box.conditions:
        if isinstance(condition, Negation):
            conditions.append(("not", _plain(condition.box)))
        elif isinstance(condition, Implication):
            conditions.append(("if", _plain(condition.antecedent), _plain(condition.consequent)))
        elif hasattr(condition, "phrase"):
            conditions.append(replace(condition, phrase=""))
        else:
            conditions.append(condition)
    return (tuple((r.name, r.definite, r.universal) for r in box.referents), tuple(conditions))


def _same_drs(one: DRS, other: DRS) -> bool:
    return (one.mood, one.kind, one.questioned, one.new, _plain(one.box)) == \
        (other.mood, other.kind, other.questioned, other.new, _plain(other.box))


@pytest.mark.parametrize(("chinese", "english"), [
    ("书在桌子上。", "The book is on the table."),
    ("桌子上有一个红色的罐子。", "There is a red can on the table."),
    ("给吉姆一个红瓶子。", "Give Jim a red bottle."),
    ("把红色的瓶子给吉姆。", "Give the red bottle to Jim."),
    ("从餐厅拿两罐啤酒给我。", "Fetch me two beers from the dining room."),
    ("不要打开门。", "Do not open the door."),
    ("什么都不能掉下来。", "Nothing may fall."),
    ("如果一个物体在木板伸出的一端上，并且木板的另一端上什么都没有，那么它会掉下来。",
     "If an object is on the sticking-out end of the board and there is nothing on the other "
     "end of the board, then it will fall."),
    ("书在哪里？", "Where is the book?"),
    ("桌子上有什么？", "What is on the table?"),
    ("门开着吗？", "Is the door open?"),
])
def test_a_chinese_sentence_builds_the_drs_of_its_english_one(transformer, chinese, english):
    [zh] = transformer.drs(chinese)
    [en] = transformer.drs(english)
    assert _same_drs(zh, en), (zh.box, en.box)
    assert zh.text == chinese  # the Chinese words, with their 。


def test_a_different_meaning_is_a_different_drs(transformer):
    [zh] = transformer.drs("从餐厅拿两罐啤酒。")
    [en] = transformer.drs("Fetch two cans from the dining room.")
    assert not _same_drs(zh, en)


def test_referent_phrases_are_the_chinese_words(transformer):
    [drs] = transformer.drs("给吉姆一个红瓶子。")
    assert [r.phrase for r in drs.box.referents] == ["吉姆", "一个红瓶子"]


def test_semantic_errors_of_the_english_semantics_point_at_chinese_characters(transformer):
    with pytest.raises(LsnlSyntaxError) as raised:
        transformer.drs("把它放在桌子上。")
    assert "“它”前面没有可以指的东西" in str(raised.value)
    assert (raised.value.line, raised.value.column) == (1, 2)
    assert raised.value.context.splitlines()[1] == "    ^^"


# --- golden pairs ---------------------------------------------------------------------

def _pairs():
    for path in sorted(GOLDEN_ZH.glob("*.yaml")):
        for pair in load_pairs(path) or []:
            yield pytest.param(pair, id=f"{pair.id} {pair.sentence[:30]}")


@pytest.mark.parametrize("pair", list(_pairs()))
def test_golden_pair(transformer, pair):
    outcome = run_pair(pair, transformer)
    assert outcome.passed, (outcome.error, outcome.missing, outcome.unexpected)


def test_pairs_cover_every_construction_and_the_papers_sentences():
    files = {p.stem for p in GOLDEN_ZH.glob("*.yaml")}
    assert {"information", "tasks", "negation", "conditionals", "questions", "paper",
            "rejected", "quantifiers", "relative", "gpsr", "coordination"} <= files
    paper = [p.english for p in load_pairs(GOLDEN_ZH / "paper.yaml") or []]
    english = (Path(__file__).parent.parent / "examples" / "paper" / "sentences.txt")
    for line in english.read_text("utf-8").splitlines():
        if line and not line.startswith("#"):
            assert line in paper, line
    rejected = load_pairs(GOLDEN_ZH / "rejected.yaml") or []
    assert len(rejected) >= 8 and all(p.error for p in rejected)


def test_a_pair_whose_meanings_differ_fails(transformer, tmp_path):
    pair = Pair(tmp_path / "x.yaml", 1, "从餐厅拿两罐啤酒。",
                "Fetch two cans from the dining room.")
    outcome = run_pair(pair, transformer)
    assert not outcome.passed
    assert any("can(" in rule for rule in outcome.missing)
    assert any("beer(" in rule for rule in outcome.unexpected)


def test_a_near_miss_that_is_accepted_fails(transformer, tmp_path):
    outcome = run_pair(Pair(tmp_path / "x.yaml", 1, "书在桌子上。", error="unknown word"),
                       transformer)
    assert not outcome.passed


def test_a_pairs_file_needs_english_or_error(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("pairs:\n  - sentence: 书在桌子上。\n", encoding="utf-8")
    with pytest.raises(RuleModuleError, match="bad.yaml:2: a pair gives 'english'"):
        load_pairs(path)


def test_kejia_test_runs_the_pairs(cli):
    result = cli("test", str(GOLDEN_ZH))
    pairs = sum(len(load_pairs(p) or []) for p in GOLDEN_ZH.glob("*.yaml"))
    assert result.returncode == 0, result.stdout
    assert f"{pairs} passed, 0 failed" in result.stdout


# --- the lexicon is data --------------------------------------------------------------

def test_a_rules_folder_adds_chinese_words(tmp_path):
    folder = tmp_path / "my_rules"
    folder.mkdir()
    (folder / "zh.yaml").write_text("lexicon: 1\nlanguage: zh\nnouns:\n  茶杯: cup\n",
                                    encoding="utf-8")
    transformer = Transformer(load_rules([folder]))
    [translation] = transformer.translate("茶杯在桌子上。")
    assert "cup(X)" in translation.asp.replace("cup(Y)", "cup(X)")


def test_a_chinese_word_must_name_an_english_entry(tmp_path):
    folder = tmp_path / "my_rules"
    folder.mkdir()
    (folder / "zh.yaml").write_text("lexicon: 1\nlanguage: zh\nnouns:\n  茶壶: teapot\n",
                                    encoding="utf-8")
    rules = load_rules([folder])
    with pytest.raises(RuleModuleError, match=r"zh.yaml:4: 茶壶 means 'teapot', which the "
                       r"English lexicon has no noun for"):
        rules.parser.parse("茶壶在桌子上。")


def test_a_noun_may_say_its_owner_and_the_owner_must_be_a_noun(transformer, tmp_path):
    # 炉门 is the door of the microwave (rules/lexicon/zh/appliances.yaml): as the English
    chinese = "\n".join(r.text for t in transformer.translate("打开炉门。") for r in t.rules)
    english = "\n".join(r.text for t in transformer.translate("Open the door of the microwave.")
                        for r in t.rules)
    assert difference(english, chinese, "") == ([], []) and "door_of(X,Y)" in chinese
    folder = tmp_path / "my_rules"
    folder.mkdir()
    (folder / "zh.yaml").write_text("lexicon: 1\nlanguage: zh\nnouns:\n"
                                    "  壶盖: {noun: lid, of: teapot}\n", encoding="utf-8")
    with pytest.raises(RuleModuleError, match=r"zh.yaml:4: 'of: teapot' is no noun of the "
                       r"English lexicon"):
        load_rules([folder]).parser.parse("打开壶盖。")

def test_a_word_has_one_category(tmp_path):
    folder = tmp_path / "my_rules"
    folder.mkdir()
    (folder / "zh.yaml").write_text("lexicon: 1\nlanguage: zh\nadjectives:\n  书: red\n",
                                    encoding="utf-8")
    with pytest.raises(RuleModuleError, match="书 is already a word of another section"):
        load_rules([folder]).parser.parse("书在桌子上。")


def test_a_lexicon_language_must_be_known(tmp_path):
    folder = tmp_path / "my_rules"
    folder.mkdir()
    (folder / "fr.yaml").write_text("lexicon: 1\nlanguage: fr\nnouns: {}\n", encoding="utf-8")
    with pytest.raises(RuleModuleError, match="'language' must be 'en' or 'zh'"):
        load_rules([folder])


# --- dialogue acts and completion -----------------------------------------------------

def test_chinese_dialogue_acts():
    assert read_act("为什么？").kind == "why"
    assert read_act("撤销。").kind == "undo"
    assert read_act("忘记上一句。").kind == "forget_last"
    assert read_act("忘记不要打开厨房门").text == "不要打开厨房门。"
    assert read_act("书在桌子上。").kind == "say"
    assert zh_act("为什么") == ("why", "")


def test_completion_offers_chinese_words(rules):
    after = rules.parser.next_words("书在桌子")
    assert after is not None and {"上", "里"} <= after
    assert rules.parser.next_words("书在卓") is None


# --- the command line -----------------------------------------------------------------

def test_transform_takes_chinese(cli):
    result = cli("transform", "书在桌子上。")
    assert result.returncode == 0
    assert "% 书在桌子上。" in result.stdout
    assert "holds(samelocation(X,Y),0) :- book(X), table(Y)." in result.stdout


def test_an_unknown_chinese_word_exits_2_with_a_caret(cli):
    result = cli("transform", "书在卓子上。")
    assert result.returncode == 2
    assert "1:3: 不认识的词“卓子”" in result.stderr
    assert "      ^^^^" in result.stderr
    assert "Traceback" not in result.stderr


def test_a_how_many_question_exits_2_with_the_task_to_say(cli):
    result = cli("transform", "桌子上有几个罐子？")
    assert result.returncode == 2
    assert "1:1: 问有几个要说成一个任务" in result.stderr
    assert "请说“告诉我桌子上有几个罐子。”" in result.stderr
    assert "Traceback" not in result.stderr
    task = cli("transform", "告诉我桌子上有几个罐子。")
    assert task.returncode == 0 and "how_many(can,on,X)" in task.stdout


def test_nearest_words_keep_the_lexicons_order_among_equals(rules):
    from kejia.grammar.zh_lexicon import _table, nearest, read_zh_lexicon

    zh = read_zh_lexicon(rules.lexicon)
    # 卓子 shares 子 with many nouns (勺子, 叉子 of the GPSR words too): the core's 桌子 first
    assert nearest("卓子", _table(zh))[0] == "桌子"


@pytest.mark.parametrize(("chinese", "english"), [
    ("把书放在第二个架子上。", "Put the book on the second shelf."),
    ("第一个架子在厨房里。", "The first shelf is in the kitchen."),
    ("把第一个架子上的书给我。", "Give the book which is on the first shelf to me."),
])
def test_an_ordinal_names_a_worlds_numbered_id(rules, chinese, english):
    from kejia.transform.canonical import difference
    from kejia.transform.engine import Transformer
    from kejia.transform.ruleset import with_world_words

    world = with_world_words(rules, {"shelf1": "thing", "shelf2": "thing"}, "world.yaml")
    transformer = Transformer(world)

    def asp(text):
        return "\n".join(r.text for t in transformer.translate(text) for r in t.rules)

    chinese_asp = asp(chinese)
    assert "shelf1(" in chinese_asp or "shelf2(" in chinese_asp
    assert difference(asp(english), chinese_asp, "world") == ([], [])


def test_lang_forces_the_grammar(cli):
    english = cli("transform", "--lang", "en", "书在桌子上。")
    assert english.returncode == 2 and "unexpected character '书'" in english.stderr
    chinese = cli("transform", "--lang", "zh", "book")
    assert chinese.returncode == 2 and "不认识的词“book”" in chinese.stderr
    after = cli("transform", "The book is on the table.")  # --lang lasts one command only
    assert after.returncode == 0


def test_parse_and_plan_take_chinese(cli):
    parsed = cli("parse", "--json", "给吉姆一个红瓶子。")
    assert parsed.returncode == 0 and '"mood": "command"' in parsed.stdout
    world = Path(__file__).parent.parent / "examples" / "balance"
    planned = cli("plan", "--world", str(world), "--json", "把绿色的罐子放在桌子上。")
    assert planned.returncode == 0
    assert "put_on(green_can,table1)" in planned.stdout


def test_a_kb_holds_sentences_of_both_languages(cli):
    world = Path(__file__).parent.parent / "examples" / "balance"
    taught = cli("teach", "--kb", "kb", "--world", str(world),
                 "If an object is on the sticking-out end of a board and there is nothing "
                 "on the other end of the board, then it will fall.", "什么都不能掉下来。")
    assert taught.returncode == 0, taught.stderr
    asked = cli("ask", "--kb", "kb", "--json", "把绿色的罐子放在桌子上。")
    assert asked.returncode == 0, asked.stderr
    assert asked.stdout.index("pick_up(red_can)") < asked.stdout.index("pick_up(green_can)")


# --- throughput -----------------------------------------------------------------------

def test_chinese_throughput_is_within_twice_the_english(transformer):
    from kejia.workbench.bench.suites import ZH_RATIO, _pairs_corpus, bench_languages

    pairs = _pairs_corpus(GOLDEN_ZH)
    assert len(pairs) >= 40
    result = bench_languages(transformer, pairs, runs=3)
    assert result["pairs"] == len(pairs) and len(result["zh_per_s"]) == 3
    assert result["ratio"] <= ZH_RATIO, result


def test_read_learns_chinese_sentences_line_by_line(cli, tmp_path):
    manual = tmp_path / "manual.txt"
    manual.write_text("# 平衡木板\n\n如果一个物体在木板伸出的一端上，并且木板的另一端上什么都没有，"
                      "那么它会掉下来。\n什么都不能掉下来。书在桌子上。\n这是一个说明。\n",
                      encoding="utf-8")
    world = Path(__file__).parent.parent / "examples" / "balance"
    result = cli("read", str(manual), "--kb", "kb", "--world", str(world))
    assert result.returncode == 0, result.stderr
    assert "learned 3 sentences, 2 lines for review" in result.stdout
    assert "manual.txt:4  [3] 书在桌子上。" in result.stdout  # two sentences on one line
    assert "不认识的词“这” (column 1)" in result.stdout


def test_an_action_description_in_chinese(asp):
    rules = asp("如果微波炉的门关着，你按开始键，微波炉就会加热。")
    assert "occurs(push(Y),T)" in rules and "holds(closed(Z),T-1)" in rules
