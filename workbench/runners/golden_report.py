"""``kejia test``: run golden suites and show what differs, in colour."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from rich.console import Console
from rich.text import Text

from kejia.grammar.errors import RuleModuleError
from kejia.kb.atomic import write_atomic
from kejia.transform.golden import GoldenRunner, Outcome, golden_files, load_suite, updated_text
from kejia.workbench.runners.zh_golden import Pair, failure_lines, load_pairs, run_pairs


def _line(console: Console, *parts: tuple[str, str] | str) -> None:
    """Print user text literally (never as rich markup), one line, unwrapped."""
    console.print(Text.assemble(*parts), soft_wrap=True)


def _show_failure(console: Console, outcome: Outcome) -> None:
    case = outcome.case
    _line(console, ("FAIL ", "red"), f"{case.file}:{case.line}  ", (case.sentence, "bold"))
    if outcome.problem:
        _line(console, ("  ! ", "yellow"), outcome.problem)
    if outcome.actual_error is not None:
        if case.error is not None:
            _line(console, ("  - error containing: ", "red"), case.error)
        else:
            _line(console, ("  - expected ASP, but the sentence was rejected:", "red"))
        for line in outcome.actual_error.splitlines():
            _line(console, ("  + ", "green"), line)
        return
    if case.error is not None:
        _line(console, ("  - error containing: ", "red"), case.error)
        _line(console, ("  + but the sentence was accepted:", "green"))
    for rule in outcome.missing:
        _line(console, (f"  - {rule}", "red"))
    for rule in outcome.unexpected:
        _line(console, (f"  + {rule}", "green"))
    _line(console, ("  actual output:", "dim"))
    for line in (outcome.actual_asp or "").splitlines():
        _line(console, f"    {line}")


def _run_pairs(console: Console, runner: GoldenRunner, pairs: list[Pair],
               quiet: bool) -> tuple[int, int]:
    """Run golden pairs (tests/golden/zh/); how many passed and failed."""
    passed = failed = 0
    for outcome in run_pairs(pairs, runner.transformer(())):
        if outcome.passed:
            passed += 1
            if not quiet:
                _line(console, ("ok   ", "green"), f"{outcome.pair.id}  ", outcome.pair.sentence)
            continue
        failed += 1
        for style, text in failure_lines(outcome):
            _line(console, (text, style))
    return passed, failed


def run_golden(paths: Sequence[Path], rules: Sequence[Path], *, update: bool,
               quiet: bool) -> int:
    """Run every suite under `paths`; 0 when all pass, 1 otherwise."""
    console = Console(highlight=False)
    runner = GoldenRunner(rules)
    passed = failed = updated = 0
    for path in golden_files(paths):
        suite = load_suite(path)
        if suite is None:
            pairs = load_pairs(path)  # Chinese and English sentences of the same meaning
            if pairs is not None:
                good, bad = _run_pairs(console, runner, pairs, quiet)
                passed, failed = passed + good, failed + bad
            continue
        outcomes = runner.run_suite(suite)
        for outcome in outcomes:
            if outcome.passed:
                passed += 1
                if not quiet:
                    _line(console, ("ok   ", "green"), f"{outcome.case.id}  ",
                          outcome.case.sentence)
            else:
                failed += 1
                _show_failure(console, outcome)
        if update and any(not o.passed for o in outcomes):
            text, edits = updated_text(path, outcomes)
            write_atomic(path, text)
            updated += edits
            _line(console, ("updated ", "yellow"), str(path))
    if passed + failed == 0:
        raise RuleModuleError("no golden cases found in " + ", ".join(map(str, paths)))
    if updated:
        print(f"wrote {updated} new output(s); run kejia test again to check them")
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 or updated else 1
