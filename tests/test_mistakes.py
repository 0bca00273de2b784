"""Every row of the mistakes table explains each of its own examples, with a caret."""

from __future__ import annotations

import pytest

from kejia.grammar.errors import LsnlSyntaxError
from kejia.grammar.mistakes import MISTAKES

ROWS = [(message, example) for message, examples in MISTAKES.items() for example in examples]


@pytest.mark.parametrize(("message", "example"), ROWS, ids=[e for _, e in ROWS])
def test_each_example_gets_its_message(rules, message, example):
    with pytest.raises(LsnlSyntaxError) as caught:
        rules.parser.parse(example)
    error = caught.value
    assert error.reason == message
    assert error.line == 1 and error.column >= 1
    assert "^" in error.context
