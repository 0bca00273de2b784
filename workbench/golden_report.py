"""``kejia test``: run golden suites and show what differs, in colour."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from rich.console import Console

from kejia.grammar.errors import RuleModuleError
from kejia.transform.golden import GoldenRunner, Outcome, golden_files, load_suite, update_file


def _show_failure(console: Console, outcome: Outcome) -> None:
    case = outcome.case
    console.print(f"[red]FAIL[/red] {case.file}:{case.line}  [bold]{case.sentence}[/bold]",
                  highlight=False)
    if outcome.actual_error is not None:
        if case.error is not None:
            console.print(f"  [red]- error containing:[/red] {case.error}", markup=True,
                          highlight=False)
        else:
            console.print("  [red]- expected ASP, but the sentence was rejected:[/red]")
        for line in outcome.actual_error.splitlines():
            console.print(f"  [green]+[/green] {line}", highlight=False)
        return
    if case.asp is None:
        console.print(f"  [red]- error containing:[/red] {case.error}", highlight=False)
        console.print("  [green]+ but the sentence was accepted:[/green]")
    for rule in outcome.missing:
        console.print(f"  [red]- {rule}[/red]", highlight=False, markup=True)
    for rule in outcome.unexpected:
        console.print(f"  [green]+ {rule}[/green]", highlight=False, markup=True)
    console.print("  [dim]actual output:[/dim]")
    for line in (outcome.actual_asp or "").splitlines():
        console.print(f"    {line}", highlight=False, markup=False)


def run_golden(paths: Sequence[Path], rules: Sequence[Path], *, update: bool,
               quiet: bool) -> int:
    """Run every suite under `paths`; 0 when all pass, 1 otherwise."""
    console = Console(highlight=False)
    runner = GoldenRunner(rules)
    files = golden_files(paths)
    passed = failed = 0
    updated = 0
    for path in files:
        suite = load_suite(path)
        if suite is None:
            continue
        outcomes = runner.run_suite(suite)
        for outcome in outcomes:
            if outcome.passed:
                passed += 1
                if not quiet:
                    console.print(f"[green]ok[/green]   {outcome.case.id}  "
                                  f"{outcome.case.sentence}", highlight=False, markup=True)
            else:
                failed += 1
                _show_failure(console, outcome)
        if update and any(not o.passed for o in outcomes):
            updated += update_file(path, outcomes)
            console.print(f"[yellow]updated[/yellow] {path}", highlight=False)
    if passed + failed == 0:
        raise RuleModuleError("no golden cases found in " + ", ".join(map(str, paths)))
    if updated:
        console.print(f"wrote {updated} new output(s); run kejia test again to check them")
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 or updated else 1
