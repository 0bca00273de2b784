"""Golden suites: sentence → expected ASP (or expected error), in YAML a person writes.

    cases:
      - sentence: The book is on the table.
        asp: |
          holds(samelocation(X,Y),0) :- book(X), table(Y).
      - sentence: Give Jim a rde bottle.
        error: unknown word 'rde'

ASP compares up to variable names and literal order; ``error`` is a part of the
message. A file may name extra rule folders (``rules: [my_rules]``, relative to
the file). ``updated_text`` rewrites only the values that changed, keeping comments
(the caller writes the file: kejia has one atomic writer, in kb/atomic.py).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from itertools import takewhile
from pathlib import Path

from kejia.grammar._yaml import Checker, LineDict, load_yaml_file
from kejia.grammar.errors import KejiaError, RuleModuleError
from kejia.transform.canonical import difference
from kejia.transform.engine import Transformer
from kejia.transform.errors import CompileError
from kejia.transform.ruleset import RuleSet, load_rules

_CASE_KEYS = ("sentence", "asp", "error", "note")


@dataclass(frozen=True)
class Case:
    """One golden case."""

    file: Path
    line: int
    sentence: str
    asp: str | None = None
    error: str | None = None
    note: str = ""

    @property
    def id(self) -> str:
        """``file:line``, naming the case in reports."""
        return f"{self.file.name}:{self.line}"


@dataclass(frozen=True)
class Suite:
    """The cases of one golden file and the rule folders they run with."""

    file: Path
    cases: tuple[Case, ...]
    rules: tuple[Path, ...] = ()


@dataclass
class Outcome:
    """What running one case gave."""

    case: Case
    passed: bool
    actual_asp: str | None = None
    actual_error: str | None = None
    missing: list[str] = field(default_factory=list)
    unexpected: list[str] = field(default_factory=list)
    problem: str = ""  # what is wrong with the case itself


def golden_files(paths: Sequence[Path]) -> list[Path]:
    """The golden files named, folders searched for *.yaml holding 'cases'."""
    files: list[Path] = []
    for path in paths:
        if path.is_dir():
            files.extend(sorted(path.rglob("*.yaml")))
        elif path.is_file():
            files.append(path)
        else:
            raise RuleModuleError(f"{path}: no such golden file or folder")
    return files


def load_suite(path: Path) -> Suite | None:
    """Read one golden file; None when the YAML file is not a golden suite."""
    document = load_yaml_file(path)
    if not isinstance(document, LineDict) or "cases" not in document:
        return None
    check = Checker(str(path))
    check.keys(document, "a golden file", ("cases", "rules"))
    cases = check.items(document["cases"], document.line_of("cases"), "'cases'",
                        example="[{sentence: …, asp: …}]")
    rules = [check.text(r, line, "a rules folder")
             for r, line in check.items(document.get("rules"), document.line_of("rules"),
                                        "'rules'", example="[my_rules]")]
    return Suite(path, tuple(_read_case(path, check, spec, line) for spec, line in cases),
                 tuple((path.parent / r) for r in rules))


def _read_case(path: Path, check: Checker, spec: object, line: int) -> Case:
    spec = check.mapping(spec, line, "a case", _CASE_KEYS, ("sentence",),
                         example="{sentence: …, asp: …}")
    check.text(spec["sentence"], spec.line_of("sentence"), "'sentence'")
    if "asp" in spec and "error" in spec:
        raise check.fail(line, "a case expects 'asp' or 'error', not both")
    for key in ("asp", "error"):
        if key in spec:
            check.text(spec[key], spec.line_of(key), f"{key!r}")
    if "error" in spec and not spec["error"].strip():
        raise check.fail(spec.line_of("error"), "'error' must name a part of the message; an "
                         "empty one would match any error")
    return Case(path, line, spec["sentence"], spec.get("asp"), spec.get("error"),
                str(spec.get("note", "")))


class GoldenRunner:
    """Runs golden cases, keeping one transformer per rule-folder combination."""

    def __init__(self, extra_rules: Sequence[Path] = ()) -> None:
        self.extra_rules = tuple(extra_rules)
        self._transformers: dict[tuple[Path, ...], Transformer] = {}

    def transformer(self, suite_rules: Iterable[Path]) -> Transformer:
        """The transformer for the extra rule folders plus a suite's, built once."""
        key = (*self.extra_rules, *suite_rules)
        if key not in self._transformers:
            ruleset: RuleSet = load_rules(key)
            self._transformers[key] = Transformer(ruleset)
        return self._transformers[key]

    def run_case(self, case: Case, transformer: Transformer) -> Outcome:
        """Translate the case's sentence and compare it with the expected ASP or error."""
        try:
            translations = transformer.translate(case.sentence)
        except KejiaError as error:
            message = str(error)
            passed = case.error is not None and case.error in message
            return Outcome(case, passed, actual_error=message)
        actual = "\n".join(r.text for t in translations for r in t.rules)
        if case.asp is None:
            problem = ("" if case.error else
                       "no expectation yet: run kejia test --update to record this output")
            return Outcome(case, False, actual_asp=actual, problem=problem)
        try:
            missing, unexpected = difference(case.asp, actual, f"{case.file}:{case.line}")
        except CompileError as error:
            return Outcome(case, False, actual_asp=actual,
                           problem=f"the expected ASP is not valid: {error}")
        return Outcome(case, not missing and not unexpected, actual_asp=actual,
                       missing=missing, unexpected=unexpected)

    def run_suite(self, suite: Suite) -> list[Outcome]:
        """Run every case of a suite with the suite's rule folders."""
        transformer = self.transformer(suite.rules)
        return [self.run_case(case, transformer) for case in suite.cases]


def updated_text(path: Path, outcomes: Sequence[Outcome]) -> tuple[str, int]:
    """The golden file with the actual results of failed cases written in, and how many."""
    text = path.read_text(encoding="utf-8")
    lines = text.splitlines(keepends=True)
    document = load_yaml_file(path)
    cases = document["cases"]
    by_line = {o.case.line: o for o in outcomes if not o.passed}
    edits = []
    for index, spec in enumerate(cases):
        outcome = by_line.get(cases.item_lines[index])
        if outcome is not None:
            if spec.flow:
                raise RuleModuleError(
                    f"{path}:{cases.item_lines[index]}: --update rewrites cases written in "
                    "block style only (- sentence: … / asp: |); nothing was written")
            edits.append(_edit(spec, outcome))
    for first, last, replacement in sorted(edits, reverse=True):
        # A block scalar's span takes in the blank lines after it: they stay, between cases.
        blank = len(list(takewhile(str.isspace, reversed(lines[first - 1:last]))))
        lines[first - 1:last] = replacement + lines[last - blank:last]
    return "".join(lines), len(edits)


def _edit(spec: LineDict, outcome: Outcome) -> tuple[int, int, list[str]]:
    key = "asp" if outcome.actual_asp is not None else "error"
    old = "error" if key == "asp" else "asp"
    indent = " " * spec.spans["sentence"][2]
    if key == "asp":
        body = outcome.actual_asp or ""
        new = [f"{indent}asp: |\n", *(f"{indent}  {line}\n" for line in body.splitlines())]
    else:
        first_line = (outcome.actual_error or "").splitlines()[0]
        reason = first_line.split(": ", 1)[1] if first_line[:1].isdigit() else first_line
        new = [f"{indent}error: {_yaml_scalar(reason)}\n"]
    for existing in (key, old):
        if existing in spec.spans:
            first, last, _ = spec.spans[existing]
            return first, last, new
    _, last, _ = max(spec.spans.values(), key=lambda span: span[1])
    return last + 1, last, new


def _yaml_scalar(text: str) -> str:
    escaped = text.replace("\\", "\\\\").replace('"', '\\"')
    return f'"{escaped}"'

