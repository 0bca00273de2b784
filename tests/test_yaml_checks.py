"""The one checked-YAML reader: anchors refused, one form for every mistake in every file."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from kejia.grammar._yaml import Checker, load_yaml_file, load_yaml_text
from kejia.grammar.errors import KejiaError, RuleModuleError
from kejia.kb.world import WorldError, load_world
from kejia.transform.golden import load_suite
from kejia.transform.ruleset import load_rules
from kejia.workbench.runners.dialogues import load_dialogue
from kejia.workbench.runners.scenarios import load_scenario

# Nine levels of nine aliases: 9**9 (387 million) strings if the aliases were expanded.
BOMB = "a: &l0 [x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{chr(98 + i)}: &l{i + 1} [{', '.join([f'*l{i}'] * 9)}]\n" for i in range(8))


def test_an_alias_bomb_is_refused_at_its_first_anchor(tmp_path: Path) -> None:
    path = tmp_path / "bomb.yaml"
    path.write_text(BOMB, encoding="utf-8")
    with pytest.raises(RuleModuleError) as caught:
        load_yaml_file(path)
    assert f"{path}:1:4: YAML anchors and aliases (&l0, *l0) are not allowed" in str(caught.value)


@pytest.mark.parametrize(("text", "where"), [
    ("base: &b {at: kitchen}\n", "f.yaml:1:7"),
    ("x: 1\nmerged:\n  <<: *b\n", "f.yaml:3:7"),  # an alias whose anchor is nowhere
    ("note: a * b & c\nlist: [\"*x\", '&y']\n", None),  # the signs inside scalars are fine
])
def test_anchors_and_aliases_name_file_line_and_column(text: str, where: str | None) -> None:
    if where is None:
        assert load_yaml_text(text, "f.yaml")["list"] == ["*x", "&y"]
        return
    with pytest.raises(RuleModuleError, match=f"{where}: YAML anchors and aliases"):
        load_yaml_text(text, "f.yaml")


@pytest.mark.slow  # a real process with a timeout
def test_kb_show_refuses_an_alias_bomb_at_once(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    env = {**os.environ, "KEJIA_KB": str(folder)}

    def kejia(*args: str) -> subprocess.CompletedProcess[str]:
        return subprocess.run([sys.executable, "-m", "kejia.workbench", *args],
                              capture_output=True, text=True, env=env, check=False, timeout=60)

    assert kejia("teach", "Nothing may fall.").returncode == 0
    knowledge = folder / "knowledge.yaml"
    text = knowledge.read_text(encoding="utf-8")
    # the stored 'taught' time, once printed, would be billions of strings long
    knowledge.write_text(BOMB.replace("a:", "spare:", 1) + re.sub(
        r"taught: .*", "taught: *l8", text), encoding="utf-8")
    result = kejia("kb", "show")
    assert result.returncode == 2
    assert "knowledge.yaml:1:8: YAML anchors and aliases" in result.stderr


def _unknown_key(where: str, key: str, what: str) -> str:
    """The one unknown-key message, as a pattern."""
    return rf"{re.escape(where)}: unknown key '{key}' for {re.escape(what)}; the keys are: \w+"


WORLD = """\
schema: 1
rooms: [kitchen]
robot: {at: kitchen, hands: 1}
user: {at: kitchen}
"""


@pytest.mark.parametrize(("name", "text", "load", "expected"), [
    ("world.yaml", WORLD.replace("hands: 1", "hands: 1, legs: 2"), load_world,
     _unknown_key("world.yaml:3", "legs", "'robot'")),
    ("world.yaml", WORLD + "furniture:\n  - id: t\n    at: kitchen\n    shape: round\n",
     load_world, _unknown_key("world.yaml:8", "shape", "a piece of furniture")),
    ("m.yaml", "module: mine\nrules:\n  - id: r\n    match: {shape: command/task}\n"
     "    asp: 'goal :- _goals(T).'\n    when: always\n", lambda p: load_rules([p.parent]),
     _unknown_key("m.yaml:6", "when", "a rule")),
    ("m.yaml", "module: mine\nrules:\n  - id: r\n    match: {shape: command/task, mood: x}\n"
     "    asp: 'goal :- _goals(T).'\n", lambda p: load_rules([p.parent]),
     _unknown_key("m.yaml:4", "mood", "'match'")),
    ("words.yaml", "lexicon: 1\nnouns:\n  rag:\n    colour: red\n",
     lambda p: load_rules([p.parent]),
     _unknown_key("words.yaml:4", "colour", "noun 'rag'")),
    ("g.yaml", "cases:\n  - sentence: Open the door.\n    expect: x\n", load_suite,
     _unknown_key("g.yaml:3", "expect", "a case")),
    ("scenario.yaml", "cases:\n  - task: Open the door.\n    teach: []\n    wish: x\n",
     lambda p: load_scenario(p.parent), _unknown_key("scenario.yaml:4", "wish", "a case")),
    ("dialogue.yaml", "turns:\n  - say: Hello.\n    reply: x\n",
     lambda p: load_dialogue(p.parent), _unknown_key("dialogue.yaml:3", "reply", "a turn")),
])
def test_every_file_reports_an_unknown_key_one_way(tmp_path: Path, name, text, load, expected
                                                   ) -> None:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    with pytest.raises(KejiaError) as caught:
        load(path)
    assert re.search(expected, str(caught.value)), str(caught.value)


@pytest.mark.parametrize(("change", "expected"), [
    (("hands: 1", "hands: 3"), "world.yaml:3: 'hands' must be 1 or 2; got 3"),
    (("hands: 1", "hands: true"), "'hands' must be 1 or 2; got true"),  # True == 1 in Python
    (("rooms: [kitchen]", "rooms: kitchen"), "world.yaml:2: 'rooms' must be a list; got 'kitchen'"),
    (("robot: {at: kitchen, hands: 1}", "robot: kitchen"),
     "world.yaml:3: 'robot' must be a mapping, e.g. {at: living_room}; got 'kitchen'"),
    (("user: {at: kitchen}", "user: {at: kitchen}\ndoors:\n  - {between: [kitchen, kitchen], "
      "closed: yes}"), "world.yaml:6: 'closed' must be true or false; got 'yes'"),
])
def test_world_values_of_the_wrong_kind_say_what_they_must_be(tmp_path: Path, change, expected
                                                              ) -> None:
    (tmp_path / "world.yaml").write_text(WORLD.replace(*change), encoding="utf-8")
    with pytest.raises(WorldError) as caught:
        load_world(tmp_path)
    assert expected in str(caught.value)


def test_the_scenario_and_dialogue_files_check_their_values(tmp_path: Path) -> None:
    (tmp_path / "scenario.yaml").write_text("cases:\n  - task: Go.\n    teach: Nothing may "
                                            "fall.\n", encoding="utf-8")
    with pytest.raises(KejiaError, match="scenario.yaml:3: 'teach' must be a list"):
        load_scenario(tmp_path)
    (tmp_path / "dialogue.yaml").write_text("turns:\n  - restart: yes\n", encoding="utf-8")
    with pytest.raises(KejiaError, match="dialogue.yaml:2: 'restart' must be true; got 'yes'"):
        load_dialogue(tmp_path)
    (tmp_path / "dialogue.yaml").write_text("world: w.yaml\nturns:\n  - say: Hello.\n"
                                            "    expect: {kind: plan, mood: calm}\n",
                                            encoding="utf-8")
    with pytest.raises(KejiaError, match="dialogue.yaml:4: unknown expectation 'mood' for "
                       "'expect'; the expectations are: kind, actions"):
        load_dialogue(tmp_path)


def test_the_checker_refuses_values_of_the_wrong_kind() -> None:
    check = Checker("f.yaml")
    document = load_yaml_text(textwrap.dedent("""\
        count: 0
        name: ''
        items: []
        on: true
        """), "f.yaml")
    with pytest.raises(RuleModuleError, match=r"f.yaml:1: 'count' must be a whole number from "
                       r"1 to 9; got 0"):
        check.integer(document["count"], document.line_of("count"), "'count'", 1, 9)
    with pytest.raises(RuleModuleError, match="f.yaml:4: 'on' must be a whole number from 0 up"):
        check.integer(document["on"], document.line_of("on"), "'on'", 0)
    with pytest.raises(RuleModuleError, match="f.yaml:2: 'name' must be non-empty text; got ''"):
        check.text(document["name"], document.line_of("name"), "'name'", nonempty=True)
    with pytest.raises(RuleModuleError, match="f.yaml:3: 'items' must be a non-empty list"):
        check.items(document["items"], document.line_of("items"), "'items'", nonempty=True)
    with pytest.raises(RuleModuleError, match="f.yaml:1: a file needs 'title' and 'body'"):
        check.keys(document, "a file", ("count", "name", "items", "on"), ("title", "body"))
    assert check.flag(document["on"], document.line_of("on"), "'on'") is True
    assert check.items(None, 5, "'missing'") == []
