"""Each Chinese GPSR command of the golden pairs plans as its English one (issue 13).

tests/golden/zh/gpsr.yaml pairs each Chinese command with its English sentence and
compares their ASP; here both are planned in examples/gpsr_arena, as ``kejia plan --world
examples/gpsr_arena`` plans them, and what comes out must be the same beyond the words
quoted: the same steps, the same assumptions (each read back from its English template:
the same template and the same relation, `in` or `at`), the same question back (its key,
the spots it offers, the ids an answer may name), the same refusal's data.
"""

from __future__ import annotations

import re
import string
from pathlib import Path
from typing import Any

import pytest
import yaml

from kejia.grammar.zh_lexicon import read_zh_lexicon
from kejia.kb.world import load_world
from kejia.planner.outcomes import Infeasible, NoPlanWithin, Plan
from kejia.workbench.dialogue.outcomes import Clarification, RequestError, UnknownReferent
from kejia.workbench.dialogue.request import plan_request
from kejia.workbench.dialogue.templates import REPLIES, read_back, replies

ROOT = Path(__file__).resolve().parent.parent
PAIRS = [(p["sentence"], p["english"]) for p in yaml.safe_load(
    (ROOT / "tests" / "golden" / "zh" / "gpsr.yaml").read_text(encoding="utf-8"))["pairs"]
    if "english" in p]

pytestmark = pytest.mark.slow  # ~100 pairs planned twice: half a minute on a loaded machine


@pytest.fixture(scope="module")
def arena():
    return load_world(ROOT / "examples" / "gpsr_arena")


def assumption(english: str) -> tuple[str, str | None]:
    """An assumption's template and relation, read back from the English templates."""
    say = replies("en")
    for key in (k for k in REPLIES if k.startswith("assumed_")):  # as explain.py reads them
        found = read_back(say.replies[key].text(None), english)
        if found is not None:
            return key, found.get("relation")
    return english, None  # said by no template: compared as it is


def _read_back_repeated(template: str, text: str) -> dict[str, str] | None:
    """As templates.read_back, for a template that says a field twice (the same words)."""
    seen: set[str] = set()
    pattern = ""
    for literal, field, _, _ in string.Formatter().parse(template):
        pattern += re.escape(literal)
        if field:
            pattern += f"(?P={field})" if field in seen else f"(?P<{field}>.+?)"
            seen.add(field)
    found = re.fullmatch(pattern, text)
    return found.groupdict() if found is not None else None


def reason(transformer, text: str) -> tuple[str, str] | str:
    """A refusal's template and relation (a Chinese one's word as its English), else the text.

    "I cannot tell what is behind the dish" and 我看不出“盘子后面”的是什么 are the same
    refusal (relations.py); the relation said in Chinese is the lexicon's word for it.
    """
    for lang in ("en", "zh"):
        found = _read_back_repeated(replies(lang).replies["undecided_relation"].text(None), text)
        if found is not None:
            said = found["relation"]
            if lang == "zh":
                said = read_zh_lexicon(transformer.rules.lexicon).words[said].english
            return "undecided_relation", said
    return text


def shape(transformer, world, sentence: str) -> tuple[Any, ...]:
    """What planning `sentence` gives, without the words it quotes."""
    try:
        outcome = plan_request(transformer, world, sentence, max_steps=30)
    except Exception as error:  # noqa: BLE001 - the pair must fail alike
        return ("raised", type(error).__name__)
    match outcome:
        case Plan():
            return ("plan", [s.action for s in outcome.steps],
                    [assumption(a) for a in outcome.assumed])
        case Infeasible():
            return ("infeasible", outcome.unmade, outcome.substrate_parts,
                    [c.source for c in outcome.culprits])
        case NoPlanWithin():
            return ("no plan",)  # how far it got depends on the machine's speed
        case Clarification():
            return ("clarify", type(outcome).__name__, outcome.candidates,
                    getattr(outcome, "key", None), getattr(outcome, "spots", None))
        case UnknownReferent():
            # a reason said from data (no such thing, too few) has its data; another its text
            return ("unknown", outcome.candidates, outcome.needed,
                    reason(transformer, outcome.reason) if not outcome.phrase else None)
        case RequestError():
            return ("error", outcome.candidates, getattr(outcome, "key", None))
    raise AssertionError(outcome)


def test_the_golden_file_has_pairs_to_plan():
    assert len(PAIRS) >= 100


@pytest.mark.parametrize(("chinese", "english"), PAIRS, ids=[p[0] for p in PAIRS])
def test_a_chinese_gpsr_command_plans_as_its_english_sentence(transformer, arena, chinese,
                                                              english):
    assert shape(transformer, arena, chinese) == shape(transformer, arena, english)
