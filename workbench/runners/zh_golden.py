"""Golden pairs: a Chinese sentence and its English one must give the same ASP.

    pairs:
      - sentence: 书在桌子上。
        english: The book is on the table.
      - sentence: 书在桌x上。
        error: unknown word 'x'        # a rejected near miss: a part of the message

The two programs are compared as the golden suites compare expected ASP
(``kejia.transform.canonical``: parsed by clingo, rule by rule up to a renaming of the
variables and the order of literals, the rules in any order). The individuals an
existential introduces are named after their description in both languages
(``red_can_1``), so they compare as they are. ``kejia test`` runs these files beside the
golden suites (``tests/golden/zh/``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from kejia.grammar._yaml import Checker, LineDict, load_yaml_file
from kejia.grammar.errors import KejiaError
from kejia.transform.canonical import difference
from kejia.transform.engine import Transformer
from kejia.transform.errors import CompileError

_PAIR_KEYS = ("sentence", "english", "error", "note")


@dataclass(frozen=True)
class Pair:
    """A Chinese sentence and the English sentence it means (or the error it gets)."""

    file: Path
    line: int
    sentence: str
    english: str | None = None
    error: str | None = None
    note: str = ""

    @property
    def id(self) -> str:
        """``file:line``, naming the pair in reports."""
        return f"{self.file.name}:{self.line}"


@dataclass
class PairOutcome:
    """What running one pair gave."""

    pair: Pair
    passed: bool
    chinese: str | None = None  # the Chinese sentence's ASP
    english: str | None = None  # the English sentence's
    error: str | None = None  # the message the Chinese (or English) sentence got
    missing: list[str] = field(default_factory=list)  # the English ASP's rules not given
    unexpected: list[str] = field(default_factory=list)  # rules only the Chinese gives


def load_pairs(path: Path) -> list[Pair] | None:
    """The pairs of one file; None when the file holds no ``pairs:``."""
    document = load_yaml_file(path)
    if not isinstance(document, LineDict) or "pairs" not in document:
        return None
    check = Checker(str(path))
    check.keys(document, "a golden pairs file", ("pairs",))
    pairs = []
    for spec, line in check.items(document["pairs"], document.line_of("pairs"), "'pairs'",
                                  example="[{sentence: 书在桌子上。, english: …}]",
                                  nonempty=True):
        spec = check.mapping(spec, line, "a pair", _PAIR_KEYS, ("sentence",),
                             example="{sentence: 书在桌子上。, english: The book is on the table.}")
        if ("english" in spec) == ("error" in spec):
            raise check.fail(line, "a pair gives 'english' (the same meaning) or 'error' (a "
                             "rejected near miss), one of them")
        values = {key: check.text(spec[key], spec.line_of(key), f"{key!r}", nonempty=True)
                  for key in ("sentence", "english", "error") if key in spec}
        pairs.append(Pair(path, line, values["sentence"], values.get("english"),
                          values.get("error"), str(spec.get("note", ""))))
    return pairs


def _asp(transformer: Transformer, sentence: str) -> str:
    return "\n".join(r.text for t in transformer.translate(sentence) for r in t.rules)


def run_pair(pair: Pair, transformer: Transformer) -> PairOutcome:
    """Translate both sentences and compare their ASP (or check the expected error)."""
    try:
        chinese = _asp(transformer, pair.sentence)
    except KejiaError as error:
        message = str(error)
        return PairOutcome(pair, pair.error is not None and pair.error in message, error=message)
    if pair.english is None:
        return PairOutcome(pair, False, chinese=chinese)  # a near miss that was accepted
    try:
        english = _asp(transformer, pair.english)
    except KejiaError as error:
        return PairOutcome(pair, False, chinese=chinese, error=f"the English sentence: {error}")
    try:
        missing, unexpected = difference(english, chinese, str(pair.file))
    except CompileError as error:  # pragma: no cover - both programs come from the engine
        return PairOutcome(pair, False, chinese, english, error=str(error))
    return PairOutcome(pair, not missing and not unexpected, chinese, english,
                       missing=missing, unexpected=unexpected)


def run_pairs(pairs: Sequence[Pair], transformer: Transformer) -> list[PairOutcome]:
    """Run every pair with one transformer."""
    return [run_pair(pair, transformer) for pair in pairs]


def failure_lines(outcome: PairOutcome) -> list[tuple[str, str]]:
    """What a failed pair shows: (style, text) lines."""
    pair = outcome.pair
    lines = [("red", f"FAIL {pair.file}:{pair.line}  {pair.sentence}")]
    if pair.error is not None and outcome.error is None:
        lines.append(("red", f"  - error containing: {pair.error}"))
        lines.append(("green", "  + but the sentence was accepted:"))
        lines.extend(("", f"    {line}") for line in (outcome.chinese or "").splitlines())
        return lines
    if outcome.error is not None:
        if pair.error is not None:
            lines.append(("red", f"  - error containing: {pair.error}"))
        else:
            lines.append(("red", f"  - the same ASP as: {pair.english}; but it was rejected:"))
        lines.extend(("green", f"  + {line}") for line in outcome.error.splitlines())
        return lines
    lines.append(("dim", f"  the same ASP as: {pair.english}"))
    lines.extend(("red", f"  - {rule}") for rule in outcome.missing)
    lines.extend(("green", f"  + {rule}") for rule in outcome.unexpected)
    return lines
