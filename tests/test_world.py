"""World files (schema 1): facts for the planner, and errors that name file:line."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from kejia.kb.world import WorldError, load_world

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "two_beers"

BASE = """\
schema: 1
rooms: [living_room, kitchen]
doors:
  - {between: [living_room, kitchen]}
robot: {at: living_room}
user: {at: living_room}
furniture:
  - {id: table1, sort: table, at: kitchen}
objects:
  - {id: cup1, sort: cup, color: red, on: table1}
"""


def _load(tmp_path: Path, text: str):
    path = tmp_path / "world.yaml"
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    return load_world(tmp_path)


def test_example_world_facts():
    facts = load_world(EXAMPLE).asp().splitlines()
    for fact in ("room(kitchen).", "holds(on(beer1,table1),0).", "hands(2).",
                 "kitchen_door(kitchen_door).", "beer(beer1).", "size(fridge1,large).",
                 "holds(at(user,living_room),0)."):
        assert fact in facts
    assert "holds(open(kitchen_door),0)." not in facts  # it starts closed


def test_a_world_file_or_its_folder(tmp_path):
    assert _load(tmp_path, BASE).source.endswith("world.yaml")
    assert "red(cup1)." in load_world(tmp_path / "world.yaml").asp()


@pytest.mark.parametrize(("change", "expected"), [
    (("robot: {at: living_room}", "robot: {at: attic}"),
     "world.yaml:5: unknown room or furniture 'attic'"),
    (("{id: cup1, sort: cup, color: red, on: table1}",
      "{id: cup1, sort: cup, on: table1, at: kitchen}"), "world.yaml:10: object 'cup1' must be in "
     "exactly one place"),
    (("{id: table1, sort: table, at: kitchen}", "{id: cup1, sort: table, at: kitchen}"),
     "duplicate id 'cup1'"),
    (("on: table1", "on: shelf9"), "world.yaml:10: 'cup1' is on 'shelf9', which is no"),
    (("schema: 1", "schema: 2"), "world.yaml:1: this version reads 'schema: 1'"),
    (("color: red", "colour: red"), "unknown key 'colour' for an object"),
    (("sort: cup", "sort: Cup"), "a sort must be a snake_case identifier"),
    (("[living_room, kitchen]\n", "[living_room, kitchen\n"), "YAML error"),
])
def test_bad_world_files_name_file_and_line(tmp_path, change, expected):
    with pytest.raises(WorldError) as caught:
        _load(tmp_path, BASE.replace(*change))
    assert expected in str(caught.value)


def test_missing_world(tmp_path):
    with pytest.raises(WorldError, match="no such world file"):
        load_world(tmp_path / "nowhere")


def test_extra_facts_are_read(tmp_path):
    world = _load(tmp_path, BASE + 'facts: |\n  heavy(cup1).\n  fragile(cup1).\n')
    assert "heavy(cup1)." in world.asp() and "fragile(cup1)." in world.asp()


@pytest.mark.parametrize(("facts", "expected"), [
    ('#include "x.lp".', "world.yaml:12: 'facts' may hold only facts: no directives"),
    ("#script (python) import os #end.", "no directives ('#')"),
    ("p(@f(1)).", "'@' calls"),
    ("heavy(X).", "world.yaml:12: 'facts' may hold only ground facts"),
    ("heavy(cup1) :- red(cup1).", "may hold only ground facts"),
    ("heavy(cup1)", "world.yaml:12: ASP syntax error"),
])
def test_bad_extra_facts_name_file_and_line(tmp_path, facts, expected):
    with pytest.raises(WorldError) as caught:
        _load(tmp_path, BASE + f"facts: |\n  {facts}\n")
    assert expected in str(caught.value)


@pytest.mark.parametrize(("change", "expected"), [
    (("user: {at: living_room}\n", ""),
     "world.yaml:1: a world file needs 'user': where the person who gives the commands is "
     "(the 'me' of \"Bring me the cup.\"), e.g. user: {at: living_room}"),
    (("sort: table, at: kitchen", "sort: table"),
     "a piece of furniture needs 'at': where it is, e.g. at: kitchen"),
])
def test_a_missing_key_says_what_it_is_for(tmp_path, change, expected):
    with pytest.raises(WorldError) as caught:
        _load(tmp_path, BASE.replace(*change))
    assert expected in str(caught.value)
