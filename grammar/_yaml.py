"""Reading YAML files with the line of every key, and checking what they hold.

Every YAML file the workbench reads (rules, lexicons, worlds, golden suites, scenarios,
dialogues, the KB) goes through `load_yaml_file`, which refuses anchors and aliases, and
is checked with a `Checker`, so a mistake is reported one way: ``file:line: what is
wrong; what it should be``.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import yaml

from kejia.grammar.errors import KejiaError, RuleModuleError


class LineDict(dict[str, Any]):
    """A mapping that remembers the 1-based line of itself and of each of its keys."""

    line: int = 0
    key_lines: dict[str, int]
    # key → (first line of the key, last line of its value, column of the key), 1-based
    spans: dict[str, tuple[int, int, int]]
    flow: bool = False  # written as {key: value, ...}

    def line_of(self, key: str) -> int:
        """Line of `key`, or of the mapping itself when the key is absent."""
        return self.key_lines.get(key, self.line)


class LineList(list[Any]):
    """A sequence that remembers the line of each item."""

    line: int = 0
    item_lines: list[int]


class _Loader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):  # type: ignore[misc]
    """SafeLoader that records line numbers; no tags beyond the safe ones."""


def _construct_mapping(loader: _Loader, node: yaml.MappingNode) -> LineDict:
    loader.flatten_mapping(node)
    result = LineDict()
    result.line = node.start_mark.line + 1
    result.key_lines = {}
    result.spans = {}
    result.flow = bool(node.flow_style)
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if not isinstance(key, str | int | float | bool) or key is None:
            raise yaml.constructor.ConstructorError(
                None, None, "keys must be plain words", key_node.start_mark
            )
        key = str(key)
        if key in result:
            raise yaml.constructor.ConstructorError(
                None, None, f"duplicate key {key!r}", key_node.start_mark
            )
        result[key] = loader.construct_object(value_node, deep=True)
        result.key_lines[key] = key_node.start_mark.line + 1
        end = value_node.end_mark
        last = end.line if end.column == 0 else end.line + 1
        result.spans[key] = (key_node.start_mark.line + 1, max(last, key_node.start_mark.line + 1),
                             key_node.start_mark.column)
    return result


def _construct_sequence(loader: _Loader, node: yaml.SequenceNode) -> LineList:
    result = LineList(loader.construct_object(child, deep=True) for child in node.value)
    result.line = node.start_mark.line + 1
    result.item_lines = [child.start_mark.line + 1 for child in node.value]
    return result


# YAML 1.1 reads on/off/yes/no as booleans: "on:" would define the preposition "true".
# Only true/false are booleans here, as in YAML 1.2.
_Loader.yaml_implicit_resolvers = {
    first: [(tag, pattern) for tag, pattern in resolvers if tag != "tag:yaml.org,2002:bool"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_Loader.add_implicit_resolver("tag:yaml.org,2002:bool",
                              re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"), list("tTfF"))
_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_sequence)


def load_yaml_text(text: str, source: str) -> Any:
    """Parse YAML text; a syntax error becomes a RuleModuleError naming source:line:column.

    Anchors and aliases are refused: a few lines of them can stand for a value of billions
    of items (a "billion laughs"), and no file of the workbench needs them.
    """
    try:
        if "&" in text or "*" in text:  # the only signs that start an anchor or an alias
            _refuse_aliases(text, source)
        return yaml.load(text, Loader=_Loader)  # noqa: S506 - _Loader derives from SafeLoader
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        where = f"{source}:{mark.line + 1}:{mark.column + 1}" if mark else source
        problem = error.problem or error.context or "malformed YAML"
        raise RuleModuleError(f"{where}: YAML error: {problem}") from None
    except yaml.YAMLError as error:
        raise RuleModuleError(f"{source}: YAML error: {error}") from None


def _refuse_aliases(text: str, source: str) -> None:
    for event in yaml.parse(text, Loader=_Loader):
        anchor = getattr(event, "anchor", None)  # set on an alias and on an anchored node
        if anchor is not None:
            mark = event.start_mark
            where = f"{source}:{mark.line + 1}:{mark.column + 1}" if mark else source
            raise RuleModuleError(f"{where}: YAML anchors and aliases (&{anchor}, *{anchor}) "
                                  "are not allowed; write the value out")


def load_yaml_file(path: Path) -> Any:
    """Read and parse a YAML file (UTF-8)."""
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise RuleModuleError(f"{path}: cannot read: {error}") from None
    return load_yaml_text(text, str(path))


def plain(value: Any) -> Any:
    """`value` with plain dicts and lists for LineDict and LineList (safe dumpers refuse those)."""
    if isinstance(value, dict):
        return {key: plain(item) for key, item in value.items()}
    if isinstance(value, list):
        return [plain(item) for item in value]
    return value


def _shown(value: Any) -> str:
    """A value as a message quotes it: short scalars as written, containers by their kind."""
    if value is None:
        return "nothing"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    text = str(value).lower() if isinstance(value, bool) else repr(value)  # as YAML writes it
    return text if len(text) <= 40 else text[:37] + "..."


class Checker:
    """Checks the values read from one YAML file; every refusal names file:line.

    The messages have one form: ``unknown key 'x' for a rule; the keys are: a, b``,
    ``a case needs 'sentence'`` and ``'hands' must be a whole number from 1 to 2; got 3``.

    Args:
        source: the file as messages name it.
        error: the exception class of the reading layer (RuleModuleError, WorldError, …).
    """

    def __init__(self, source: str, error: Callable[[str], KejiaError] = RuleModuleError
                 ) -> None:
        self.source = source
        self.error = error

    def fail(self, line: int, message: str) -> KejiaError:
        """The error to raise for `message` at `line`."""
        return self.error(f"{self.source}:{line}: {message}")

    def keys(self, mapping: LineDict, what: str, allowed: Sequence[str],
             required: Sequence[str] = (), noun: str = "key",
             hints: Mapping[str, str] | None = None) -> LineDict:
        """`mapping`, after checking it has only `allowed` keys and all `required` ones.

        `what` names the mapping in the message ("a rule", "noun 'cup'"); `noun` says what
        its keys are ("key", "section", "expectation"); `hints` say what a missing key is
        for and how to write it.
        """
        for key in mapping:
            if key not in allowed:
                raise self.fail(mapping.line_of(key), f"unknown {noun} {key!r} for {what}; the "
                                f"{noun}s are: {', '.join(allowed)}")
        missing = [key for key in required if key not in mapping]
        if missing:
            hint = "; ".join((hints or {})[key] for key in missing if key in (hints or {}))
            raise self.fail(mapping.line, f"{what} needs " + " and ".join(map(repr, missing))
                            + (f": {hint}" if hint else ""))
        return mapping

    def mapping(self, value: Any, line: int, what: str, allowed: Sequence[str] | None = None,
                required: Sequence[str] = (), example: str = "", noun: str = "key",
                hints: Mapping[str, str] | None = None) -> LineDict:
        """`value` as a mapping (its keys checked when `allowed` is given)."""
        if not isinstance(value, LineDict):
            raise self.wrong(value, line, what, "a mapping", example)
        if allowed is not None:
            self.keys(value, what, allowed, required, noun, hints)
        return value

    def listing(self, value: Any, line: int, what: str, example: str = "",
                nonempty: bool = False) -> LineList:
        """`value` as a list (None, an absent key, is the empty list unless `nonempty`)."""
        if value is None and not nonempty:
            value = LineList()
            value.line, value.item_lines = line, []
        if not isinstance(value, LineList) or nonempty and not value:
            raise self.wrong(value, line, what, "a non-empty list" if nonempty else "a list",
                             example)
        return value

    def items(self, value: Any, line: int, what: str, example: str = "",
              nonempty: bool = False) -> list[tuple[Any, int]]:
        """The items of a list with their lines."""
        checked = self.listing(value, line, what, example, nonempty)
        return list(zip(checked, checked.item_lines, strict=True))

    def text(self, value: Any, line: int, what: str, example: str = "",
             nonempty: bool = False) -> str:
        """`value` as a string (`nonempty`: not blank)."""
        if not isinstance(value, str) or nonempty and not value.strip():
            raise self.wrong(value, line, what, "non-empty text" if nonempty else "text",
                             example)
        return value

    def integer(self, value: Any, line: int, what: str, low: int, high: int | None = None
                ) -> int:
        """`value` as a whole number from `low` to `high` (None: no upper bound)."""
        if not isinstance(value, int) or isinstance(value, bool) or value < low \
                or high is not None and value > high:
            bounds = f"from {low} to {high}" if high is not None else f"from {low} up"
            raise self.wrong(value, line, what, f"a whole number {bounds}")
        return value

    def flag(self, value: Any, line: int, what: str) -> bool:
        """`value` as a boolean (true or false)."""
        if not isinstance(value, bool):
            raise self.wrong(value, line, what, "true or false")
        return value

    def choice(self, value: Any, line: int, what: str, choices: Sequence[Any]) -> Any:
        """`value`, which must be one of `choices`."""
        # True == 1 and 2.0 == 2 in Python; 'hands: true' or 2.0 is still no number of hands
        if not any(value == c and type(value) is type(c) for c in choices):
            shown = [_shown(choice) for choice in choices]
            listed = ", ".join(shown[:-1]) + f" or {shown[-1]}" if len(shown) > 1 else shown[0]
            raise self.wrong(value, line, what, listed)
        return value

    def wrong(self, value: Any, line: int, what: str, kind: str, example: str = ""
              ) -> KejiaError:
        """The error for a value of the wrong kind: ``what must be kind, e.g. …; got …``."""
        hint = f", e.g. {example}" if example else ""
        return self.fail(line, f"{what} must be {kind}{hint}; got {_shown(value)}")


def checked_mapping(value: Any, line: int, what: str, known: tuple[str, ...],
                    required: tuple[str, ...], fail: Callable[[int, str], Exception]
                    ) -> LineDict:
    """`value` as a mapping of only `known` keys with every `required` one, else fail(line, why)."""
    if not isinstance(value, LineDict):
        raise fail(line, f"{what} is a mapping")
    for key in value:
        if key not in known:
            raise fail(value.line_of(key), f"unknown key {key!r} for {what}; "
                       f"known: {', '.join(known)}")
    for key in required:
        if key not in value:
            raise fail(value.line, f"{what} needs '{key}'")
    return value
