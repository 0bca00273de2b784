"""Shared fixtures: one rule set and transformer for the whole session."""

from __future__ import annotations

import pytest

from kejia.transform.engine import Transformer
from kejia.transform.ruleset import RuleSet, load_rules


@pytest.fixture(scope="session")
def rules() -> RuleSet:
    return load_rules()


@pytest.fixture(scope="session")
def transformer(rules: RuleSet) -> Transformer:
    return Transformer(rules)


@pytest.fixture()
def asp(transformer: Transformer):
    """The ASP of a text, rules only, one per line."""

    def translate(text: str) -> str:
        return "\n".join(r.text for t in transformer.translate(text) for r in t.rules)

    return translate
