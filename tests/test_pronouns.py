"""Pronouns are lexicon data: a --rules folder adds one, and it refers back with no Python."""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.grammar.drs import Task
from kejia.grammar.errors import KejiaError, UnknownWordError
from kejia.transform.engine import Transformer
from kejia.transform.ruleset import load_rules
from kejia.workbench.dialogue import anaphora

MODULE = """\
lexicon: 1
pronouns:
  this: {anaphor: thing}
  these: {anaphor: things}
"""


@pytest.fixture(scope="module")
def extended(tmp_path_factory: pytest.TempPathFactory) -> Transformer:
    folder: Path = tmp_path_factory.mktemp("my_rules")
    (folder / "pronouns.yaml").write_text(MODULE)
    return Transformer(load_rules([folder]))


def _themes(transformer: Transformer, text: str) -> list[tuple[str, ...]]:
    (drs,) = transformer.drs(text)
    return [dict(c.roles)["theme"] for c in drs.box.conditions if isinstance(c, Task)]


def _resolved(transformer: Transformer, text: str, earlier: list[str]):
    with pytest.raises(KejiaError) as caught:
        transformer.drs(text)
    return anaphora.resolve(text, caught.value, earlier, transformer.drs,
                            transformer.rules.lexicon)


def test_a_pronoun_is_an_unknown_word_until_a_lexicon_module_declares_it(transformer) -> None:
    with pytest.raises(UnknownWordError):
        transformer.drs("Pick up the red can and bring this to me.")


def test_a_declared_thing_pronoun_refers_to_the_thing_before_it(extended) -> None:
    picked, brought = _themes(extended, "Pick up the red can and bring this to me.")
    assert brought == picked


def test_a_declared_plural_pronoun_refers_to_the_things_named_together(extended) -> None:
    picked, brought = _themes(extended, "Pick up two cans and bring these to me.")
    assert len(picked) == 2 and brought == picked


@pytest.mark.parametrize(("pronoun", "meant"), [("her", "Lucy"), ("him", "Jim")])
def test_a_person_pronoun_agrees_in_gender_within_its_sentence(transformer, pronoun: str,
                                                               meant: str) -> None:
    (drs,) = transformer.drs(f"Find Lucy and Jim and give {pronoun} the can.")
    recipient = next(dict(c.roles)["recipient"] for c in drs.box.conditions
                     if isinstance(c, Task) and c.verb == "give")
    assert [drs.referents[r].phrase for r in recipient] == [meant]


def test_a_declared_pronoun_refers_to_the_turn_before(extended) -> None:
    text, _structures, notes = _resolved(extended, "Bring this to me.",
                                         ["There is a red cup on the table."])
    assert text == "Bring the red cup to me."
    assert notes == ["(taking 'this' as the red cup)"]


def test_across_turns_a_pronoun_agrees_in_gender_with_the_name(transformer) -> None:
    earlier = ["Jim is in the kitchen. Lucy is in the bedroom."]
    assert _resolved(transformer, "Bring him the can.", earlier)[0] == "Bring Jim the can."
    assert _resolved(transformer, "Bring her the can.", earlier)[0] == "Bring Lucy the can."


@pytest.mark.parametrize("count", ["two", "six", "7"])
def test_across_turns_a_counted_phrase_is_no_antecedent_for_it(transformer, count: str) -> None:
    assert _resolved(transformer, "Bring it to me.", [f"Pick up {count} cans."]) is None
