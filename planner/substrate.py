"""A substrate: the robot's primitive actions and built-in fluents, as a folder of data.

The folder holds the ASP programs and a declaration, ``substrate.yaml``: the programs
and the relaxed model, the fluents (which are inertial, which are shown in plan
states), the actions, what each goal fluent needs the actions to be offered, and the
words of the infeasibility explanations (the keys are described at the top of
``rules/substrate/household/substrate.yaml``). A substrate is loaded and checked once
per folder; its programs are parsed once (parsing is the slow part of setting up a
Control, and the parsed statements can be added to any number of Controls).
"""

from __future__ import annotations

import functools
import re
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from clingo import ast
from clingo.ast import AST

from kejia.grammar._yaml import LineDict, LineList, checked_mapping, load_yaml_file
from kejia.grammar.errors import RuleModuleError

DECLARATION = "substrate.yaml"


class SubstrateError(RuleModuleError):
    """A substrate folder is malformed; the message names file:line."""


@dataclass(frozen=True)
class Fluent:
    """A fluent of the substrate: ``name/arity``; inertial ones persist until ended."""

    name: str
    arity: int
    inertial: bool
    shown: bool  # part of a plan's states


@dataclass(frozen=True)
class Action:
    """A primitive action: its name, the sorts of its parameters, how it is said."""

    name: str
    parameters: tuple[str, ...]
    doing: str  # "… forbids DOING": "opening it"


@dataclass(frozen=True)
class GoalNeed:
    """What a goal fluent needs the substrate to offer: a guard atom of its actions.

    ``needs`` alone is the fact ``needs.``; with ``about`` (N, …), the rule
    ``needs(A, …) :- …`` where A is the fluent's Nth argument and the body what the goal
    says of them. ``final``: only for a goal fluent at the last time step.
    ``otherwise``: the fact offered when the rule does not bind those arguments; with
    it, the need holds for taught rules that read the fluent too, not only for goals.
    ``negated``: the need holds where the fluent is read negated too ("the cup is not
    on the table" needs the cup moved as much as "the cup is on the table").
    """

    fluent: str
    arity: int
    needs: str
    about: tuple[int, ...] = ()
    final: bool = False
    otherwise: str = ""
    negated: bool = False


@dataclass(frozen=True)
class TooLarge:
    """An impossible task because a thing it names lacks the sort an action needs."""

    kind: str  # the world kind of the things (object)
    fluent: str  # the fluent of the thing that is never reached (holding)
    allowed: str  # the sort that would allow it (small)
    sizes: tuple[str, ...]  # the sorts that say why (large, medium)
    otherwise: str  # said when none of sizes is known ("not small")
    generic: tuple[str, ...]  # sorts that are no noun for the thing
    says: str  # with {thing} and {size}


@dataclass(frozen=True)
class Unreachable:
    """An impossible task because the agent never gets to a room it needs."""

    agent: str
    place: str  # place(X,R) of the relaxed model: X could ever be in room R
    door: str  # the world kind of doors
    opened: str  # the fluent of an open door
    opener: str  # the action that opens one (a prohibition of it is named)
    says: str  # with {room}
    closed: str  # with {doors}


@dataclass(frozen=True)
class Unmoved:
    """Things that keep their place: no step grounds them, every state shows them as at 0.

    ``things`` is the predicate (of ``base``, one argument) that names them; ``fluents``
    the fluents, with the thing first, that they keep from time 0.
    """

    things: str
    fluents: tuple[str, ...]


@dataclass(frozen=True)
class Substrate:
    """A substrate as declared in its folder."""

    folder: Path
    programs: tuple[Path, ...]
    relaxed: Path | None
    fluents: tuple[Fluent, ...]
    actions: tuple[Action, ...]
    goals: tuple[GoalNeed, ...] = ()
    too_large: TooLarge | None = None
    unreachable: Unreachable | None = None
    unmoved: Unmoved | None = None

    @property
    def shown(self) -> tuple[Fluent, ...]:
        """The fluents of a plan's states."""
        return tuple(f for f in self.fluents if f.shown)

    def action(self, name: str) -> Action | None:
        """The action of that name, if declared."""
        return next((a for a in self.actions if a.name == name), None)

    def statements(self) -> tuple[AST, ...]:
        """The parsed statements of the programs."""
        return tuple(s for path in self.programs for s in _parsed(path))

    def guarded_statements(self) -> tuple[AST, ...]:
        """The statements with every rule of a time step guarded by ``kejia_active(t)``.

        The planner grounds several steps in one call (each call has a fixed cost) and
        turns them on one at a time, so it still tries the horizons in order.
        """
        return tuple(s for path in self.programs for s in _guarded(path))

    def relaxed_statements(self) -> tuple[AST, ...]:
        """The parsed statements of the relaxed model (none without one)."""
        return _parsed(self.relaxed) if self.relaxed is not None else ()

    def names(self) -> frozenset[str]:
        """The predicates its programs and relaxed model name, and those the planner reads.

        A world's sort that none of them names (``cup1(cup1)`` in a world of a thousand
        cups) need not be grounded. The planner reads the unmoved things by signature.
        """
        files = (*self.programs, *filter(None, [self.relaxed]))
        read = {self.unmoved.things} if self.unmoved is not None else set()
        return frozenset(read).union(*(_names(path) for path in files))


@functools.cache
def _parsed(path: Path) -> tuple[AST, ...]:
    parsed: list[AST] = []
    try:
        ast.parse_string(path.read_text("utf-8"), parsed.append)
    except (OSError, UnicodeDecodeError) as error:
        raise SubstrateError(f"{path}: cannot read: {error}") from None
    except RuntimeError:
        raise SubstrateError(f"{path}: not a valid ASP program") from None
    return tuple(parsed)


# An identifier read as a predicate or function (``cup(``, ``cup/1``); a constant argument
# (``size(O,small)``) is no predicate a world fact could be of.
_PREDICATE = re.compile(r"([a-z][A-Za-z0-9_]*)\s*[(/]")
_NOISE = re.compile(r'%\*.*?\*%|%[^\n]*|"(?:[^"\\]|\\.)*"', re.S)  # comments, strings


@functools.cache
def _names(path: Path) -> frozenset[str]:
    """The predicate (and function) names a program holds."""
    try:
        text = path.read_text("utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise SubstrateError(f"{path}: cannot read: {error}") from None
    return frozenset(_PREDICATE.findall(_NOISE.sub(" ", text)))


# The guard of a step: an external the planner turns on for the steps of a horizon.
ACTIVE = "kejia_active"
_TIMED = ("state", "step")


@functools.cache
def _guarded(path: Path) -> tuple[AST, ...]:
    return guarded(_parsed(path))


def guarded(statements: Iterable[AST]) -> tuple[AST, ...]:
    """Statements (from ``base`` on) with ``kejia_active(t)`` added to each timed rule.

    A static rule (`_static`) is left as it is: what it derives at a step ahead follows
    from time 0 alone and is read only by guarded rules, so it changes no horizon; and
    unguarded it is a fact the grounder can use (``not still(X,t)`` drops the rules of a
    thing that stays where it is, instead of grounding them for every step).
    """
    guard: list[AST] = []
    ast.parse_string(f"kejia_guarded :- {ACTIVE}(t).", guard.append)
    literal = guard[-1].body[0]
    found, part = [], "base"
    for statement in statements:
        if statement.ast_type == ast.ASTType.Program:
            part = statement.name
        elif statement.ast_type == ast.ASTType.Rule and part in _TIMED \
                and not _static(statement):
            statement = statement.update(body=[*statement.body, literal])
        found.append(statement)
    return tuple(found)


def _static(rule: AST) -> bool:
    """A normal rule whose body reads no atom of the step: ``still(X,t) :- fixed(X), t > 0.``.

    Choice rules and constraints are never static (they would choose or forbid at the
    steps grounded ahead); comparisons with the step are allowed.
    """
    if rule.head.ast_type != ast.ASTType.Literal \
            or rule.head.atom.ast_type != ast.ASTType.SymbolicAtom:
        return False
    for item in rule.body:
        if item.ast_type != ast.ASTType.Literal:
            return False  # a conditional literal or an aggregate: keep it guarded
        if item.atom.ast_type == ast.ASTType.SymbolicAtom and _reads_step(item.atom):
            return False
        if item.atom.ast_type not in (ast.ASTType.SymbolicAtom, ast.ASTType.Comparison,
                                      ast.ASTType.BooleanConstant):
            return False
    return True


def _reads_step(atom: AST) -> bool:
    """Whether the step parameter ``t`` occurs in the atom."""
    found: list[bool] = []

    class _Finder(ast.Transformer):
        def visit_Function(self, node: AST) -> AST:  # noqa: N802 (clingo's visitor names)
            if node.name == "t" and not node.arguments:
                found.append(True)
            return node.update(**self.visit_children(node))

        def visit_SymbolicTerm(self, node: AST) -> AST:  # noqa: N802
            if str(node.symbol) == "t":
                found.append(True)
            return node

    _Finder()(atom)
    return bool(found)


def rules_folder() -> Path:
    """The workbench's own rules/ folder (kejia.rules, a package on disk).

    Found from the package's file, not with importlib.resources: its ``files()`` imports
    zipfile and importlib's readers (6 ms of every planning request).
    """
    import kejia.rules

    return Path(kejia.rules.__file__).resolve().parent


def default_folder() -> Path:
    """The household substrate shipped with the workbench."""
    return rules_folder() / "substrate" / "household"


@functools.cache
def default_substrate() -> Substrate:
    """The household substrate (found once: resolving its folder costs a request time)."""
    return load_substrate(default_folder())


def load_substrate(folder: Path) -> Substrate:
    """The substrate declared in `folder`/substrate.yaml, checked (cached per folder)."""
    return _load(Path(folder).resolve())


@functools.cache
def _load(folder: Path) -> Substrate:
    path = folder / DECLARATION
    if not path.is_file():
        raise SubstrateError(f"{folder}: not a substrate folder (no {DECLARATION} there)")
    reader = _Reader(path)
    substrate = reader.substrate(load_yaml_file(path))
    for program in (*substrate.programs, *filter(None, [substrate.relaxed])):
        _parsed(program)  # a bad program is an error now, not at the first plan
    return substrate


def _empty() -> LineDict:
    """An empty mapping, for a section the declaration leaves out."""
    empty = LineDict()
    empty.key_lines, empty.spans = {}, {}
    return empty


_TOP = ("substrate", "programs", "relaxed", "fluents", "actions", "goals", "explanations",
        "unmoved")


class _Reader:
    """Checks a declaration, naming file:line for each mistake."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def fail(self, line: int, message: str) -> SubstrateError:
        return SubstrateError(f"{self.path}:{line}: {message}")

    def mapping(self, value: Any, line: int, what: str, known: tuple[str, ...],
                required: tuple[str, ...] = ()) -> LineDict:
        return checked_mapping(value, line, what, known, required, self.fail)

    def word(self, value: Any, line: int, what: str) -> str:
        if not isinstance(value, str) or not value.strip():
            raise self.fail(line, f"{what} is a word or a phrase")
        return value

    def words(self, value: Any, line: int, what: str) -> tuple[str, ...]:
        if not isinstance(value, LineList):
            raise self.fail(line, f"{what} is a list")
        return tuple(self.word(v, n, what) for v, n in zip(value, value.item_lines, strict=True))

    def number(self, value: Any, line: int, what: str) -> int:
        if not isinstance(value, int) or isinstance(value, bool) or value < 0:
            raise self.fail(line, f"{what} is a whole number")
        return value

    def file(self, value: Any, line: int) -> Path:
        name = self.word(value, line, "a program")
        path = self.path.parent / name
        if not path.is_file():
            raise self.fail(line, f"no file {name!r} in {self.path.parent}")
        return path

    def substrate(self, document: Any) -> Substrate:
        top = self.mapping(document, 1, "a substrate", _TOP, ("substrate", "programs",
                                                              "fluents", "actions"))
        if top["substrate"] != 1:
            raise self.fail(top.line_of("substrate"), "this version reads 'substrate: 1'")
        programs = top["programs"]
        if not isinstance(programs, LineList) or not programs:
            raise self.fail(top.line_of("programs"), "'programs' is a list of .lp files")
        relaxed = top.get("relaxed")
        explanations = self.mapping(top.get("explanations", _empty()),
                                    top.line_of("explanations"), "explanations",
                                    ("too_large", "unreachable"))
        fluents = self.fluents(top["fluents"], top.line_of("fluents"))
        return Substrate(
            self.path.parent,
            tuple(self.file(p, n) for p, n in zip(programs, programs.item_lines, strict=True)),
            self.file(relaxed, top.line_of("relaxed")) if relaxed is not None else None,
            fluents,
            self.actions(top["actions"], top.line_of("actions")),
            self.goals(top.get("goals", _empty()), top.line_of("goals"), fluents),
            self.too_large(explanations.get("too_large"), explanations.line_of("too_large")),
            self.unreachable(explanations.get("unreachable"),
                             explanations.line_of("unreachable")),
            self.unmoved(top.get("unmoved"), top.line_of("unmoved"), fluents))

    def unmoved(self, value: Any, line: int, fluents: tuple[Fluent, ...]) -> Unmoved | None:
        if value is None:
            return None
        spec = self.mapping(value, line, "unmoved", ("things", "fluents"), ("things", "fluents"))
        kept = self.words(spec["fluents"], spec.line_of("fluents"), "fluents")
        known = {f.name for f in fluents}
        for name in kept:
            if name not in known:
                raise self.fail(spec.line_of("fluents"), f"{name!r} is no fluent of this "
                                "substrate")
        return Unmoved(self.word(spec["things"], spec.line_of("things"), "'things'"), kept)

    def entries(self, value: Any, line: int, what: str) -> list[tuple[str, int, Any]]:
        if not isinstance(value, LineDict):
            raise self.fail(line, f"'{what}' maps each name to its declaration")
        return [(name, value.line_of(name), spec) for name, spec in value.items()]

    def fluents(self, value: Any, line: int) -> tuple[Fluent, ...]:
        found = []
        for name, at, spec in self.entries(value, line, "fluents"):
            spec = self.mapping(spec, at, f"fluent {name!r}", ("arity", "kind", "shown"),
                                ("arity", "kind"))
            if spec["kind"] not in ("inertial", "derived"):
                raise self.fail(spec.line_of("kind"), "a fluent's kind is inertial or derived")
            inertial = spec["kind"] == "inertial"
            shown = spec.get("shown", inertial)
            if not isinstance(shown, bool):
                raise self.fail(spec.line_of("shown"), "'shown' is true or false")
            found.append(Fluent(name, self.number(spec["arity"], spec.line_of("arity"),
                                                  "an arity"), inertial, shown))
        return tuple(found)

    def actions(self, value: Any, line: int) -> tuple[Action, ...]:
        found = []
        for name, at, spec in self.entries(value, line, "actions"):
            spec = self.mapping(spec, at, f"action {name!r}", ("parameters", "doing"),
                                ("parameters", "doing"))
            found.append(Action(name, self.words(spec["parameters"], spec.line_of("parameters"),
                                                 "parameters"),
                                self.word(spec["doing"], spec.line_of("doing"), "'doing'")))
        return tuple(found)

    def goals(self, value: Any, line: int, fluents: tuple[Fluent, ...]
              ) -> tuple[GoalNeed, ...]:
        found = []
        arities = {f.name: f.arity for f in fluents}
        for name, at, spec in self.entries(value, line, "goals"):
            if name not in arities:
                raise self.fail(at, f"{name!r} is no fluent of this substrate")
            # one need, or a list of them (a fluent may need several guards)
            listed = list(zip(spec, spec.item_lines, strict=True)) \
                if isinstance(spec, LineList) else [(spec, at)]
            found += [self.goal(name, arities[name], one, where) for one, where in listed]
        return tuple(found)

    def goal(self, name: str, arity: int, spec: Any, at: int) -> GoalNeed:
        """One need of a goal fluent."""
        spec = self.mapping(spec, at, f"goal {name!r}",
                            ("needs", "about", "final", "otherwise", "negated"), ("needs",))
        about = self.positions(spec.get("about", ()), spec.line_of("about"))
        if any(n > arity for n in about):
            raise self.fail(spec.line_of("about"), f"{name!r} has {arity} arguments")
        final, negated = (self.flag(spec, key) for key in ("final", "negated"))
        return GoalNeed(name, arity, self.word(spec["needs"], spec.line_of("needs"), "'needs'"),
                        about, final, self.word(spec.get("otherwise", "-"),
                                                spec.line_of("otherwise"),
                                                "'otherwise'").strip("-"), negated)

    def flag(self, spec: LineDict, key: str) -> bool:
        """A true/false key of a declaration (false when left out)."""
        value = spec.get(key, False)
        if not isinstance(value, bool):
            raise self.fail(spec.line_of(key), f"'{key}' is true or false")
        return value

    def positions(self, value: Any, line: int) -> tuple[int, ...]:
        """``about``: one argument position (1-based) or a list of them."""
        listed = value if isinstance(value, (list, tuple)) else [value]
        found = tuple(self.number(v, line, "'about'") for v in listed)
        if 0 in found:
            raise self.fail(line, "'about' counts arguments from 1")
        return found

    def too_large(self, value: Any, line: int) -> TooLarge | None:
        if value is None:
            return None
        keys = ("kind", "fluent", "allowed", "sizes", "otherwise", "generic", "says")
        spec = self.mapping(value, line, "too_large", keys, keys)
        word = {k: self.word(spec[k], spec.line_of(k), k) for k in keys
                if k not in ("sizes", "generic")}
        return TooLarge(**word, sizes=self.words(spec["sizes"], spec.line_of("sizes"), "sizes"),
                        generic=self.words(spec["generic"], spec.line_of("generic"), "generic"))

    def unreachable(self, value: Any, line: int) -> Unreachable | None:
        if value is None:
            return None
        keys = ("agent", "place", "door", "opened", "opener", "says", "closed")
        spec = self.mapping(value, line, "unreachable", keys, keys)
        return Unreachable(*(self.word(spec[k], spec.line_of(k), k) for k in keys))
