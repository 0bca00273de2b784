"""Whatever a user types, the pipeline answers with ASP or a KejiaError, never a crash.

Random edits (deleted, doubled, swapped and foreign characters, cut sentences) of every
golden sentence, with a fixed seed so a failure reproduces.
"""

from __future__ import annotations

import random
from pathlib import Path

import pytest

from kejia.grammar.errors import KejiaError
from kejia.transform.golden import golden_files, load_suite

GOLDEN = Path(__file__).parent / "golden"
ALPHABET = ("abcdefghijklmnopqrstuvwxyz ABC.,?!'-:;()#@\"\\{}[]|%&*0123456789"
            "\t\n\x00\x7f\u00e9\u4e2d")


def _sentences() -> list[str]:
    return [c.sentence for p in golden_files([GOLDEN]) if (s := load_suite(p)) for c in s.cases]


def _mutate(rng: random.Random, text: str) -> str:
    chars = list(text)
    for _ in range(rng.randint(1, 3)):
        where = rng.randrange(len(chars) + 1)
        action = rng.choice(("delete", "insert", "swap", "cut", "double"))
        if action == "delete" and chars:
            del chars[min(where, len(chars) - 1)]
        elif action == "insert":
            chars.insert(where, rng.choice(ALPHABET))
        elif action == "swap" and len(chars) > 1:
            i = min(where, len(chars) - 2)
            chars[i], chars[i + 1] = chars[i + 1], chars[i]
        elif action == "cut":
            chars = chars[:where]
        elif action == "double":
            chars = chars[:where] + chars[where:where + 8] * 2 + chars[where + 8:]
    return "".join(chars)


@pytest.mark.slow  # hundreds of mutated sentences per seed
@pytest.mark.parametrize("seed", range(4))
def test_mutated_sentences_give_asp_or_a_kejia_error(transformer, seed):
    rng = random.Random(seed)
    for sentence in _sentences():
        for _ in range(5):
            text = _mutate(rng, sentence)
            try:
                transformer.translate(text)
            except KejiaError as error:
                assert str(error), text
