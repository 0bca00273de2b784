"""Every golden case under tests/golden runs as a pytest case too."""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.transform.golden import GoldenRunner, golden_files, load_suite

GOLDEN = Path(__file__).parent / "golden"

_RUNNER = GoldenRunner()


def _cases():
    for path in golden_files([GOLDEN]):
        suite = load_suite(path)
        if suite is not None:
            for case in suite.cases:
                yield pytest.param(suite, case, id=f"{case.id} {case.sentence[:50]}")


@pytest.mark.parametrize(("suite", "case"), list(_cases()))
def test_golden_case(suite, case):
    outcome = _RUNNER.run_case(case, _RUNNER.transformer(suite.rules))
    assert outcome.passed, (
        f"{case.sentence}\nexpected: {case.asp or case.error}\n"
        f"actual: {outcome.actual_asp or outcome.actual_error}\n"
        f"missing: {outcome.missing}\nunexpected: {outcome.unexpected}")


def test_the_suite_is_large_enough_and_covers_each_form():
    cases = [c for p in golden_files([GOLDEN]) if (s := load_suite(p)) for c in s.cases]
    assert len(cases) >= 80
    files = {c.file.stem for c in cases}
    assert {"paper", "information", "tasks", "negation", "conditionals", "questions", "gpsr",
            "rejected"} <= files
    assert sum(1 for c in cases if c.error) >= 15
