"""Costs that stay flat: long batches and large KBs keep nothing they do not need."""

from __future__ import annotations

from kejia.transform.validation import Validator


def test_the_validation_control_does_not_keep_the_sentences_it_was_given() -> None:
    """After a thousand sentences the Control holds a few dozen, not all of them.

    Grounding a part costs more the more parts a Control holds, so keeping them all
    made a long ``transform --file`` slower with every line.
    """
    validator = Validator()
    for n in range(1000):
        assert validator.check(f"fact_{n}(a).", "test") == []
    control = validator._control
    assert control is not None
    held = sum(1 for _ in control.symbolic_atoms)
    assert 0 < held <= 64


def test_a_refused_sentence_after_a_long_batch_still_names_its_error() -> None:
    """The replaced Controls still refuse what clingo refuses, with its message."""
    validator = Validator()
    for n in range(100):
        validator.check(f"fact_{n}(a).", "test")
    messages = validator.check("p(X) :- not q(X).", "test")
    assert any("unsafe" in m for m in messages)
    assert validator.check("fact(b).", "test") == []
