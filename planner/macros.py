"""Macro-actions as data: HTN tasks and methods read from ``rules/macros/<substrate>.yaml``.

A task (``fetch(O,P)``) has methods; a method is an ordered list of subtasks (primitive
actions of the substrate, or tasks of the same file) with where it applies, what must
hold before, what it achieves and what stops holding (MACROS_SCHEMA.md). Loading checks
everything a planner would trip over later — the schema version, the substrate, every
subtask a known action, every variable bound, no directive or script smuggled into an
item — and names file:line and how to fix it.
"""

from __future__ import annotations

import functools
import json
import re
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from clingo import ast

from kejia.grammar._yaml import (
    LineDict,
    LineList,
    checked_mapping,
    load_yaml_file,
    load_yaml_text,
)
from kejia.grammar.errors import RuleModuleError
from kejia.planner.substrate import Substrate, rules_folder

__all__ = ["TAUGHT", "MacroError", "Macros", "Method", "Routes", "Task", "default_macros",
           "load_macros", "taught_macros"]

TAUGHT = "taught"  # the origin of a procedure said in a sentence (taught_macros)
ORIGINS = ("written", "learned", TAUGHT)
_TASK_KEYS = ("task", "parameters", "description", "origin", "methods")
_METHOD_KEYS = ("method", "where", "pre", "subtasks", "effects", "deletes", "stats")
_VARIABLE = re.compile(r"\b[A-Z][A-Za-z0-9_']*")


class MacroError(RuleModuleError):
    """A macro file is malformed; the message names file:line and how to fix it."""


@dataclass(frozen=True)
class Method:
    """One way of doing a task: its subtasks in order, with where and when it applies."""

    name: str
    where: tuple[str, ...]  # ASP body literals; holds(F) is the state before
    pre: tuple[str, ...]  # "F" or "not F": fluents before the macro
    subtasks: tuple[str, ...]  # primitive actions or task calls, as terms
    effects: tuple[str, ...]
    deletes: tuple[str, ...]
    helpers: tuple[str, ...]  # the variables `where` binds besides the parameters
    line: int


@dataclass(frozen=True)
class Task:
    """A macro-action: ``name(parameters)`` and its methods."""

    name: str
    parameters: tuple[str, ...]
    description: str
    origin: str
    methods: tuple[Method, ...]
    line: int

    def call(self) -> str:
        """The task as a term: ``fetch(O,P)``."""
        return f"{self.name}({','.join(self.parameters)})" if self.parameters else self.name


@dataclass(frozen=True)
class Routes:
    """What a goto through the door graph reads (planner/hier_routes.py).

    ``connects(D,R1,R2)``: door D joins rooms R1 and R2 (static); ``room_of(S,R)``: spot
    S is in room R (static); ``open(D)``: the action that opens D from a room it joins,
    and the fluent it makes hold.
    """

    connects: str
    room_of: str
    open: str


ROUTE_KEYS = tuple(Routes.__dataclass_fields__)


@dataclass(frozen=True)
class Macros:
    """The tasks of one macro file, for one substrate."""

    path: Path
    substrate: str
    tasks: tuple[Task, ...]
    # the primitive actions the macro level plans with beside the macros (name, arity);
    # None: every one (optional key `primitives`, an addition to the schema)
    primitives: tuple[tuple[str, int], ...] | None = None
    # gotos through closed doors (optional key `routes`, an addition to the schema): the
    # names of the door graph's predicates and of the action that opens a door; None:
    # a goto needs its room open (the macro's own conditions say so)
    routes: Routes | None = None

    def task(self, name: str) -> Task | None:
        """The task of that name, if the file has one."""
        return next((t for t in self.tasks if t.name == name), None)


def default_path(substrate: Substrate) -> Path:
    """``rules/macros/<substrate folder name>.yaml``, shipped with the workbench."""
    return rules_folder() / "macros" / f"{substrate.folder.name}.yaml"


def default_macros(substrate: Substrate) -> Macros | None:
    """The written macros of the substrate, or None when it has none."""
    path = default_path(substrate)
    return load_macros(path, substrate) if path.is_file() else None


def load_macros(path: Path, substrate: Substrate) -> Macros:
    """The macros of `path`, checked against `substrate` (cached per file and substrate)."""
    return _load(Path(path).resolve(), substrate)


@functools.cache
def _load(path: Path, substrate: Substrate) -> Macros:
    return _Reader(path, substrate).macros(load_yaml_file(path))


# procedure(Task,steps(A1,…),achieves(G,…)): rules/transform/procedures.yaml
PROCEDURE = "procedure"


def taught_macros(translations: Iterable[Any], substrate: Substrate,
                  base: Macros | None = None) -> Macros | None:
    """`base` (the substrate's macros if None) with a task per taught procedure.

    A procedure sentence ("To heat food, open the door …, … and press the start button.")
    is one fact, ``procedure(heat(X),steps(open(Y),…),achieves(hot(X))) :- food(X), …``;
    here it becomes the task ``heat(X)`` with a method ``taught_N``: `where` its body and
    the goal it achieves as ``wanted(G)``, its steps as subtasks, the goal as its effect.
    It is checked as a macro file is (each subtask an action of the substrate, every
    variable bound); a mistake names the sentence. `base` itself (None too) when no
    procedure is taught.
    """
    specs: dict[str, dict[str, Any]] = {}
    sentences: list[str] = []
    for translation in translations:
        for emitted in translation.rules:
            head = emitted.rule.head
            if head is None or head.atom.name != PROCEDURE or len(head.atom.args) != 3:
                continue
            task, steps, achieves = head.atom.args
            goals = [str(g) for g in getattr(achieves, "args", ())]
            spec = specs.setdefault(getattr(task, "name", str(task)), {
                "task": getattr(task, "name", str(task)),
                "parameters": [str(a) for a in getattr(task, "args", ())],
                "description": translation.drs.text, "origin": TAUGHT, "methods": []})
            spec["methods"].append({
                "method": f"taught_{len(spec['methods']) + 1}",
                "where": [*(f"wanted({g})" for g in goals), *(str(b) for b in emitted.rule.body)],
                "subtasks": [str(a) for a in getattr(steps, "args", ())],
                "effects": goals})
            sentences.append(translation.drs.text)
    if not specs:  # the substrate's macros are read by the planner when it needs them
        return base
    if base is None:
        base = default_macros(substrate)
    document = json.dumps({"macros": 1, "substrate": substrate.folder.name,
                           "tasks": list(specs.values())})
    reader = _Reader(Path(f"taught procedure {sentences[0]!r}"), substrate)
    known = {(t.name, len(t.parameters)) for t in base.tasks} if base is not None else set()
    taught = reader.macros(load_yaml_text(document, "the taught procedures"), known)
    if base is None:
        return taught
    clash = {t.name for t in taught.tasks} & {t.name for t in base.tasks}
    if clash:
        raise reader.fail(1, f"{', '.join(sorted(clash))} is a task of {base.path.name} "
                          "already: teach a procedure for another task")
    return replace(base, tasks=(*base.tasks, *taught.tasks))


def variables(text: str) -> set[str]:
    """The variables of an item (upper-case words outside quotes; ``_`` is none)."""
    return set(_VARIABLE.findall(re.sub(r'"[^"]*"', "", text)))


def _walk(node: Any) -> Iterator[Any]:
    yield node
    for key in node.child_keys:
        value = getattr(node, key)
        for child in value if isinstance(value, Sequence) else [value]:
            if isinstance(child, ast.AST):
                yield from _walk(child)


class _Reader:
    """Checks a macro file, naming file:line for each mistake."""

    def __init__(self, path: Path, substrate: Substrate) -> None:
        self.path = path
        self.substrate = substrate
        self.tasks: set[tuple[str, int]] = set()
        # each item parsed once: `where` items are read for the variables they bind and
        # checked, subtasks checked as terms and as actions
        self._parsed: dict[tuple[str, str], ast.AST] = {}

    def fail(self, line: int, message: str) -> MacroError:
        return MacroError(f"{self.path}:{line}: {message}")

    def mapping(self, value: Any, line: int, what: str, known: tuple[str, ...],
                required: tuple[str, ...]) -> LineDict:
        return checked_mapping(value, line, what, known, required, self.fail)

    def items(self, spec: LineDict, key: str, what: str) -> list[tuple[str, int]]:
        value = spec.get(key, LineList())
        if not isinstance(value, LineList):
            raise self.fail(spec.line_of(key), f"'{key}' of {what} is a list")
        found = []
        for item, line in zip(value, getattr(value, "item_lines", []), strict=True):
            if not isinstance(item, str | int) or isinstance(item, bool) or not str(item):
                raise self.fail(line, f"an item of '{key}' is an ASP term or literal")
            text = str(item).strip()
            for bad, why in (("#", "a directive"), ("@", "a script call"),
                             (":-", "a rule")):
                if bad in text:
                    raise self.fail(line, f"{text!r} holds {why} ({bad!r}): items of "
                                    f"'{key}' are single terms or literals")
            found.append((text, line))
        return found

    def parsed(self, text: str, line: int, wrapper: str) -> ast.AST:
        """The item parsed inside `wrapper` (``{}`` marks where), or a file:line error."""
        known = self._parsed.get((text, wrapper))
        if known is not None:
            return known
        statements: list[ast.AST] = []
        try:
            ast.parse_string(wrapper.format(text), statements.append,
                             logger=lambda code, message: None)
        except RuntimeError:
            raise self.fail(line, f"{text!r} is not valid ASP here") from None
        rules = [s for s in statements if s.ast_type == ast.ASTType.Rule]
        if len(rules) != 1 or len(statements) != 2:  # the #program base statement and one rule
            raise self.fail(line, f"{text!r} is one term or literal, nothing more")
        self._parsed[text, wrapper] = rules[0]
        return rules[0]

    def macros(self, document: Any, known: set[tuple[str, int]] | None = None) -> Macros:
        top = self.mapping(document, 1, "a macro file",
                           ("macros", "substrate", "tasks", "primitives", "routes"),
                           ("macros", "substrate", "tasks"))
        if top["macros"] != 1:
            raise self.fail(top.line_of("macros"), "this version reads 'macros: 1'")
        if top["substrate"] != self.substrate.folder.name:
            raise self.fail(top.line_of("substrate"), f"these macros are for substrate "
                            f"{top['substrate']!r}, not {self.substrate.folder.name!r}")
        tasks = top["tasks"]
        if not isinstance(tasks, LineList) or not tasks:
            raise self.fail(top.line_of("tasks"), "'tasks' is a list of tasks")
        # the tasks a subtask may call: every task of the file, by name and arity
        self.tasks = {(t["task"], len(t.get("parameters") or ())) for t in tasks
                      if isinstance(t, LineDict) and isinstance(t.get("task"), str)}
        self.tasks |= known or set()  # the tasks of the macros taught ones are added to
        read = [self.task(spec, line) for spec, line in zip(tasks, tasks.item_lines,
                                                              strict=True)]
        if len({t.name for t in read}) != len(read):
            raise self.fail(top.line_of("tasks"), "two tasks have the same name")
        return Macros(self.path, top["substrate"], tuple(read), self.primitives(top),
                      self.routes(top))

    def routes(self, top: LineDict) -> Routes | None:
        """`routes`: the door graph's predicates and the door-opening action, by name."""
        if "routes" not in top:
            return None
        spec = self.mapping(top["routes"], top.line_of("routes"), "'routes'", ROUTE_KEYS,
                            ROUTE_KEYS)
        for key in ROUTE_KEYS:
            if not isinstance(spec[key], str) or not re.fullmatch(r"[a-z][a-z0-9_]*",
                                                                  spec[key]):
                raise self.fail(spec.line_of(key), f"'{key}' of 'routes' names a predicate "
                                "(a lower-case word)")
        action = self.substrate.action(spec["open"])
        if action is None or len(action.parameters) != 1:
            raise self.fail(spec.line_of("open"), f"'open' of 'routes' is an action of the "
                            f"substrate with one parameter (the door), not {spec['open']!r}")
        return Routes(*(spec[key] for key in ROUTE_KEYS))

    def primitives(self, top: LineDict) -> tuple[tuple[str, int], ...] | None:
        """`primitives`: names of the substrate's actions the macro level may use too."""
        if "primitives" not in top:
            return None
        found = []
        for name, line in self.items(top, "primitives", "the macro file"):
            action = self.substrate.action(name)
            if action is None:
                raise self.fail(line, f"{name!r} is no action of the substrate; actions: "
                                + ", ".join(a.name for a in self.substrate.actions))
            found.append((name, len(action.parameters)))
        return tuple(found)

    def task(self, spec: Any, line: int) -> Task:
        spec = self.mapping(spec, line, "a task", _TASK_KEYS, ("task", "parameters", "methods"))
        name = spec["task"]
        if not isinstance(name, str) or not re.fullmatch(r"[a-z][a-z0-9_]*", name):
            raise self.fail(spec.line_of("task"), "a task's name is a lower-case word")
        if self.substrate.action(name) is not None:
            raise self.fail(spec.line_of("task"), f"{name!r} is a primitive action of the "
                            "substrate: give the task another name")
        parameters = [p for p, _ in self.items(spec, "parameters", f"task {name!r}")]
        if any(not re.fullmatch(r"[A-Z][A-Za-z0-9_]*", p) for p in parameters) \
                or len(set(parameters)) != len(parameters):
            raise self.fail(spec.line_of("parameters"), "parameters are distinct upper-case "
                            "variables, as in ASP: [O, P]")
        origin = spec.get("origin", "written")
        if origin not in ORIGINS:
            raise self.fail(spec.line_of("origin"), f"origin is one of {', '.join(ORIGINS)}")
        methods = spec["methods"]
        if not isinstance(methods, LineList) or not methods:
            raise self.fail(spec.line_of("methods"), "'methods' is a list of methods")
        return Task(name, tuple(parameters), str(spec.get("description", "")), origin,
                    tuple(self.method(name, tuple(parameters), m, n)
                          for m, n in zip(methods, methods.item_lines, strict=True)),
                    spec.line)

    def method(self, task: str, parameters: tuple[str, ...], spec: Any, line: int) -> Method:
        spec = self.mapping(spec, line, f"a method of {task!r}", _METHOD_KEYS,
                            ("method", "subtasks", "effects"))
        what = f"method {spec['method']!r} of {task!r}"
        where = self.items(spec, "where", what)
        pre = self.items(spec, "pre", what)
        lists = {key: self.items(spec, key, what) for key in ("subtasks", "effects", "deletes")}
        bound = self.bound(where)
        for text, at in where:
            self.parsed(text, at, "kejia_item :- {}.")
            unbound = variables(text) - bound
            if unbound:  # in a negated literal or a comparison only
                raise self.fail(at, f"{', '.join(sorted(unbound))} in {text!r} is bound by "
                                "no positive literal of 'where'")
        for text, at in pre:
            self.parsed(text.removeprefix("not ").strip(), at, "kejia_item :- holds({},0).")
        for key in ("subtasks", "effects", "deletes"):
            for text, at in lists[key]:
                self.parsed(text, at, "kejia_item({}).")
        for text, at in lists["subtasks"]:
            self.check_subtask(task, text, at)
        for text, at in [*pre, *(i for key in lists for i in lists[key])]:
            unbound = variables(text) - bound
            if unbound:
                raise self.fail(at, f"variable {', '.join(sorted(unbound))} in {text!r} is "
                                f"unbound: bind it in 'where' (e.g. holds(on(O,X)))")
        missing = set(parameters) - bound
        if missing:
            raise self.fail(spec.line_of("where"), f"parameter {', '.join(sorted(missing))} "
                            f"of {task!r} is bound by no positive literal of 'where'")
        helpers = tuple(sorted(bound - set(parameters)))
        if not lists["subtasks"]:
            raise self.fail(spec.line_of("subtasks"), "a method has at least one subtask")
        where_, pre_, subtasks, effects, deletes = (
            tuple(t for t, _ in items) for items in
            (where, pre, lists["subtasks"], lists["effects"], lists["deletes"]))
        return Method(str(spec["method"]), where_, pre_, subtasks, effects, deletes,
                      helpers, line)

    def bound(self, where: list[tuple[str, int]]) -> set[str]:
        """The variables a positive atom of `where` binds (not comparisons, not negations)."""
        bound: set[str] = set()
        for text, at in where:
            rule = self.parsed(text, at, "kejia_item :- {}.")
            literal = rule.body[0]
            if literal.ast_type != ast.ASTType.Literal or literal.sign != ast.Sign.NoSign \
                    or literal.atom.ast_type != ast.ASTType.SymbolicAtom:
                continue
            bound |= {node.name for node in _walk(literal) if node.ast_type ==
                      ast.ASTType.Variable and node.name != "_"}
        return bound

    def check_subtask(self, task: str, text: str, line: int) -> None:
        """A subtask is an action of the substrate or a task of the file, by arity."""
        term = self.parsed(text, line, "kejia_item({}).").head.atom.symbol.arguments[0]
        name = getattr(term, "name", "")
        arity = len(getattr(term, "arguments", []))
        action = self.substrate.action(name)
        if (action is not None and len(action.parameters) == arity) \
                or (name, arity) in self.tasks:
            return
        actions = ", ".join(f"{a.name}/{len(a.parameters)}" for a in self.substrate.actions)
        raise self.fail(line, f"subtask {text!r} of {task!r} is no action of the substrate "
                        f"and no task of this file; the actions: {actions}")
