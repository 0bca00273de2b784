"""A world's own names are words in sentences about that world, with their kinds."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from kejia.grammar.errors import UnknownWordError
from kejia.kb.world import load_world
from kejia.transform.engine import Transformer
from kejia.transform.ruleset import RuleModuleError, with_world_words
from kejia.workbench.cli import main
from kejia.workbench.world_words import rules_for, world_words

STUDY = Path(__file__).parent / "fixtures" / "study_world.yaml"


@pytest.fixture(scope="module")
def study(rules) -> Transformer:
    return Transformer(rules_for(rules, load_world(STUDY)))


def asp(transformer: Transformer, sentence: str) -> str:
    return "\n".join(str(r.rule) for t in transformer.translate(sentence) for r in t.rules)


def test_the_study_is_no_word_of_the_lexicon(transformer):
    with pytest.raises(UnknownWordError, match="unknown word 'study'"):
        transformer.translate("Do not open the study door.")


def test_a_door_the_world_defines_can_be_named(study):
    assert asp(study, "Do not open the study door.") == ":- occurs(open(X),T), study_door(X)."


def test_sorts_categories_and_people_of_the_world_are_words(study):
    text = asp(study, "Give the tools to Zoe")
    # the sort and the person are words (whatever the variables are named)
    assert re.search(r"\btool\([A-Z]\)", text) and re.search(r"\bzoe\([A-Z]\)", text)
    assert "hammer(X)" in asp(study, "Bring me the hammer")


@pytest.mark.parametrize("said", ["ball 1", "ball1", "the ball1"])
def test_an_id_with_digits_is_said_with_or_without_a_space(study, said):
    assert asp(study, f"Put {said} on shelf 2").startswith(
        "goal :- holds(on(X,Y),lasttime), ball1(X), shelf2(Y).")


@pytest.mark.parametrize(("said", "ident"), [("the second ball", "ball2"),
                                             ("the first ball", "ball1"),
                                             ("the second shelf", "shelf2")])
def test_a_numbered_id_is_named_by_its_ordinal(study, said, ident):
    assert f"{ident}(X)" in asp(study, f"Bring me {said}.")


def test_an_ordinal_no_id_has_is_no_word(study):
    with pytest.raises(UnknownWordError, match="unknown word .third."):
        study.translate("Bring me the third ball.")


def test_kinds_follow_the_world_file():
    words = world_words(load_world(STUDY))
    assert (words["study"], words["study_door"], words["zoe"], words["hammer1"],
            words["hammer"], words["shelf"]) == ("place", "place", "person", "thing",
                                                  "thing", "place")
    assert "user" not in words


def test_the_lexicon_keeps_its_own_words(rules):
    layered = with_world_words(rules, {"kitchen": "place", "open": "thing"}, "w.yaml")
    assert layered is rules  # nothing new: the same rule set, the same parser


def test_a_word_of_an_unknown_kind_is_refused(rules):
    with pytest.raises(RuleModuleError, match="'gizmo' is a 'tool'"):
        with_world_words(rules, {"gizmo": "tool"}, "w.yaml")


def run(capsys, *argv: str) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as exited:
        main(list(argv))
    out, err = capsys.readouterr()
    return int(exited.value.code), out, err


def test_kejia_plan_understands_the_world_names(capsys):
    code, out, _ = run(capsys, "plan", "--world", str(STUDY), "Put the hammer on shelf 2")
    assert code == 0
    assert "put_on(hammer1,shelf2)" in out


def test_kejia_plan_names_the_door_a_prohibition_keeps_closed(capsys):
    code, out, _ = run(capsys, "plan", "--world", str(STUDY), "--teach",
                       "Do not open the study door.", "Bring me ball 1")
    assert code == 1
    assert "the study door is closed" in out


def test_a_place_of_the_world_is_no_thing_to_grasp(capsys):
    code, out, _ = run(capsys, "plan", "--world", str(STUDY), "Grasp the study")
    assert code != 0
    assert "'the study' is a place, but 'grasp' needs a thing" in out


def test_session_on_a_world_understands_its_names(tmp_path):
    from kejia.workbench.dialogue.session import open_session

    session = open_session(tmp_path / "kb", STUDY)
    try:
        assert session.check("Do not open the study door.") is None
    finally:
        session.close()


def test_people_by_gender_pose_and_gesture_as_the_world_says(capsys, tmp_path):
    world = tmp_path / "people.yaml"
    world.write_text("schema: 1\nrooms: [kitchen, hall]\ndoors: [{between: [kitchen, hall]}]\n"
                     "robot: {at: hall}\nuser: {at: hall}\npeople:\n"
                     "  - {id: mary, at: kitchen, gender: female, pose: sitting, "
                     "gesture: waving}\n  - {id: tom, at: kitchen, gender: male}\n")
    code, out, _ = run(capsys, "plan", "--world", str(world), "Find a woman waving")
    assert code == 0 and "goto(kitchen)" in out
    # Tom's pose is not stated: he may be sitting (open world); Mary is said to sit.
    code, out, _ = run(capsys, "plan", "--world", str(world), "Find a man sitting")
    assert code == 0 and "goto(kitchen)" in out
    code, out, _ = run(capsys, "plan", "--world", str(world), "Find a woman standing")
    assert code == 1 and "there is no woman standing" in out
