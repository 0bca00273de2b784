"""Rule modules from disk: malformed ones name file:line; new words need no Python."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from kejia.grammar.errors import RuleModuleError
from kejia.transform.engine import Transformer
from kejia.transform.errors import CompileError
from kejia.transform.ruleset import load_rules


def _folder(tmp_path: Path, **files: str) -> Path:
    for name, text in files.items():
        (tmp_path / name).write_text(textwrap.dedent(text), encoding="utf-8")
    return tmp_path


def _load_error(tmp_path: Path, **files: str) -> str:
    with pytest.raises(RuleModuleError) as caught:
        load_rules([_folder(tmp_path, **files)])
    return str(caught.value)


MODULE = """\
module: mine
rules:
  - id: r
    match: {{shape: {shape}}}
    asp: |
      {asp}
"""


def _module(shape: str = "assertion/state", asp: str = "_fact(0) :- _restrictions.") -> str:
    return MODULE.format(shape=shape, asp=asp)


def test_yaml_error_names_file_line_and_column(tmp_path):
    message = _load_error(tmp_path, **{"bad.yaml": "lexicon: 1\nnouns:\n  rag: {\n"})
    assert "bad.yaml:4:" in message and "YAML error" in message


def test_unknown_drs_shape_names_file_and_line(tmp_path):
    message = _load_error(tmp_path, **{"m.yaml": _module(shape="assertion/wish")})
    assert "m.yaml:4:" in message and "unknown DRS shape 'assertion/wish'" in message
    assert "command/task" in message  # the known shapes are listed


def test_template_syntax_error_names_the_template_line(tmp_path):
    message = _load_error(tmp_path, **{"m.yaml": _module(asp="_fact(0) :- _restrictions")})
    assert "m.yaml:6" in message and "syntax error" in message


@pytest.mark.parametrize(("asp", "expected"), [
    ('#include "other.lp".', "'#include' is not allowed"),
    ("#script (python) import os #end.", "'#script' is not allowed"),
    ("_fact(0) :- _restrictions, p(@evil(X)).", "'@' calls are not allowed"),
    ("#show goal/0.", "may hold only rules"),
    ("_wish(0) :- _restrictions.", "unknown slot '_wish'"),
    ("goal :- _goals.", "slot _goals takes 1 argument"),
    ("_restrictions :- a.", "slot _restrictions may stand only in the body"),
    ("{ a } :- _restrictions.", "a rule head must be one atom"),
])
def test_templates_pass_an_allow_list(tmp_path, asp, expected):
    message = _load_error(tmp_path, **{"m.yaml": _module(asp=asp)})
    assert expected in message and "m.yaml:" in message


def test_unsafe_template_fails_at_compile_naming_the_module(tmp_path):
    folder = _folder(tmp_path, **{"m.yaml": _module(asp="_fact(0) :- _restrictions, not q(Z).")})
    transformer = Transformer(load_rules([folder]))
    with pytest.raises(CompileError) as caught:
        transformer.translate("The book is on the table.")
    message = str(caught.value)
    assert "mine/r" in message and "m.yaml:3" in message and "variable Z is unsafe" in message


@pytest.mark.parametrize(("lexicon", "expected"), [
    ("nouns:\n  rag: {colour: red}\n", "unknown key 'colour'"),
    ("nouns:\n  rag: {sort: Rag}\n", "sort must be a lower-case identifier"),
    ("verbs:\n  wipe: {same_as: scrub}\n", "'same_as: scrub': no such verb"),
    ("verbs:\n  wipe:\n    senses:\n      - {frame: [theme], goal: [\"clean(Thing)\"]}\n",
     "uses Thing"),
    ("verbs:\n  wipe:\n    senses:\n      - {frame: [theme], goal: [\"clean(X). #show\"]}\n",
     "not a plain ASP term"),
    ("verbs:\n  wipe:\n    senses:\n      - {frame: [theme, beneath: place], goal: [a]}\n",
     "preposition 'beneath', which no lexicon defines"),
    ("adverbs:\n  quickly: {}\n", "unknown section 'adverbs'"),
    ("pronouns:\n  thou: {term: 5}\n", "'term' must be text"),
    ('pronouns:\n  thou: {term: "a), b(c"}\n', "not a plain ASP term"),
    ("verbs:\n  zap:\n    senses:\n      - {frame: [theme], goal: [\"z(Theme)\"], action: 5}\n",
     "'action' must be text"),
    ("verbs:\n  zap:\n    senses:\n      - {frame: [], state: [a]}\n", "'state' must be text"),
    ("verbs:\n  zap:\n    senses:\n      - {frame: 5, goal: [\"z(Theme)\"]}\n",
     "'frame' must be a list"),
    ("verbs:\n  zap:\n    senses:\n      - {frame: [theme], goal: 5}\n", "'goal' must be a list"),
    ("verbs:\n  zap:\n    senses:\n      - {frame: [theme], goal: [\"Theme\"]}\n",
     "must be a constant or a function term"),
    ("verbs:\n  zap:\n    senses:\n      - {frame: [theme], goal: [\"5\"]}\n",
     "must be a constant or a function term"),
    ("verbs:\n  zap:\n    senses:\n      - {frame: [theme], defaults: {recipient: it}, "
     "goal: [\"z(Recipient,Theme)\"]}\n", "'it' refers back"),
    ("nouns:\n  gizmo: {sort: holds}\n", "reserved for the engine"),
    ("nouns:\n  gizmo: {sort: not}\n", "reserved for the engine"),
    ("nouns:\n  then: {}\n", "'then' is a word of the LSNL grammar"),
])
def test_malformed_lexicon_entries_name_file_and_line(tmp_path, lexicon, expected):
    message = _load_error(tmp_path, **{"words.yaml": "lexicon: 1\n" + lexicon})
    assert expected in message and "words.yaml:" in message


def test_yaml_on_and_off_are_words_not_booleans(tmp_path):
    folder = _folder(tmp_path, **{"w.yaml": "lexicon: 1\nprepositions:\n  off: {fluent: off}\n"
                                  "adjectives:\n  yes: {}\n"})
    rules = load_rules([folder])
    assert "off" in rules.lexicon.prepositions and "yes" in rules.lexicon.adjectives


def test_a_file_that_is_no_rule_module(tmp_path):
    message = _load_error(tmp_path, **{"x.yaml": "hello: world\n"})
    assert "not a rule file" in message


def test_a_new_verb_and_noun_are_a_yaml_edit(tmp_path):
    folder = _folder(tmp_path, **{"house.yaml": """\
        lexicon: 1
        nouns:
          rag: {}
        verbs:
          wipe:
            senses:
              - {frame: [theme], goal: ["clean(Theme)"], action: "wipe(Theme)"}
        """})
    transformer = Transformer(load_rules([folder]))
    rules = [r.text for t in transformer.translate("Wipe the table. Do not wipe the rag.")
             for r in t.rules]
    assert "goal :- holds(clean(X),lasttime), table(X)." in rules
    assert ":- occurs(wipe(X),T), rag(X)." in rules


def test_a_user_module_replaces_the_default_module_of_the_same_name(tmp_path):
    folder = _folder(tmp_path, **{"info.yaml": """\
        module: information
        rules:
          - id: exact
            match: {shape: assertion/state, polarity: positive}
            asp: |
              _fact(0) :- _restrictions.
        """})
    transformer = Transformer(load_rules([folder]))
    [translation] = transformer.translate("The book is on the table.")
    assert translation.asp == "holds(on(X,Y),0) :- book(X), table(Y)."
    assert translation.rules[0].provenance.rule == "information/exact"


def test_missing_rules_folder(tmp_path):
    with pytest.raises(RuleModuleError, match="no such rules folder"):
        load_rules([tmp_path / "nowhere"])


def test_engine_variable_names_are_refused_in_templates(tmp_path):
    message = _load_error(tmp_path, **{"m.yaml": _module(asp="_fact(0) :- _restrictions, "
                                                         "marked(R__1).")})
    assert "has '__'" in message


def test_arithmetic_in_templates_keeps_its_parentheses(tmp_path):
    folder = _folder(tmp_path, **{"m.yaml": _module(
        shape="conditional/rule", asp="_effect(T-(T-1)) :- _conditions(T), _restrictions.")})
    [translation] = Transformer(load_rules([folder])).translate(
        "A can will fall if it is on a table.")
    assert "holds(falling(X),T-(T-1))" in translation.asp


def test_auxiliary_names_differ_when_the_negated_content_differs(transformer):
    texts = ["A box will fall if there is no red can on it.",
             "A box will fall if there is no can on it."]
    heads = [r.text.split(" :-")[0] for text in texts for t in transformer.translate(text)
             for r in t.rules if r.provenance.auxiliary]
    assert heads == ["red_can_on(X,T)", "can_on(X,T)"]
