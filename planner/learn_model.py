"""A substrate's actions as STRIPS, and the plan steps they explain, for macro learning.

A macro's preconditions and effects are composed from its steps' (planner/macro_learning.py);
those of one primitive action are read from a STRIPS model with unified-planning: the
household substrate's ``household.pddl`` through ``rules/learning/household.yaml`` (which says
which PDDL action a substrate action is, and which substrate fluent or world fact a PDDL
predicate is), or a PDDL domain given by the user, as it is.

A plan step names only the substrate action's arguments (``pick_up(cup1)``); the PDDL
action has more (the place it is picked up from, the spot, the hand). `ActionModel.ground`
finds the variant and the values of those other parameters that the state before the step
bears out, and gives the step's ground literals in the substrate's words.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from kejia.grammar.errors import KejiaError
from kejia.planner.substrate import Substrate, default_folder

LEARNING_FOLDER = Path(str(resources.files("kejia.rules").joinpath("learning")))
UNBOUND = "kejia_free_"  # a parameter no state binds: lifted to a variable of its own
READ = "kejia_read_"  # a parameter only static facts read: lifted to a variable of its own


class LearningError(KejiaError):
    """A model or a plan that macro learning cannot read."""


@dataclass(frozen=True)
class Template:
    """How a PDDL predicate reads in the substrate: a fluent, a world fact, or nothing."""

    kind: str  # "fluent" | "static" | "none"
    text: str = ""  # with $1, $2 … for the predicate's arguments

    def render(self, values: Sequence[str]) -> str:
        """The literal for these argument values."""
        return re.sub(r"\$(\d+)", lambda m: values[int(m.group(1)) - 1], self.text)


@dataclass(frozen=True)
class Condition:
    """One literal of a PDDL precondition or effect: predicate (or ``=``) and arguments."""

    positive: bool
    predicate: str  # "=" for equality
    arguments: tuple[str, ...]  # "?p" for a parameter, else a constant


@dataclass(frozen=True)
class Variant:
    """One PDDL action that a substrate action can be."""

    pddl: str
    parameters: tuple[str, ...]  # "?o", "?p", …
    arguments: tuple[str, ...]  # the parameters that are the substrate action's arguments
    pre: tuple[Condition, ...]
    add: tuple[Condition, ...]
    delete: tuple[Condition, ...]


@dataclass(frozen=True)
class GroundStep:
    """One plan step in the substrate's words: what it needs and what it changes."""

    action: str
    static: frozenset[str]  # world facts it needs
    pre: frozenset[str]  # fluents that must hold before
    pre_not: frozenset[str]  # fluents that must not hold before
    add: frozenset[str]
    delete: frozenset[str]
    distinct: frozenset[tuple[str, str]]  # values that must differ
    values: frozenset[str]  # the world's names in it (lifted to variables)


@dataclass
class ActionModel:
    """The STRIPS model of a substrate's (or a PDDL domain's) actions."""

    substrate: str
    variants: dict[str, list[Variant]]
    predicates: dict[str, Template]
    derived: frozenset[str] = frozenset()  # fluents a state does not list (handempty)
    sorts: dict[str, list[str]] = field(default_factory=dict)  # action: its argument sorts

    def ground(self, action: str, state: frozenset[str]) -> GroundStep:
        """The step `action` (``pick_up(cup1)``) done in `state` (fluents, no holds())."""
        name, arguments = split_term(action)
        for variant in self.variants.get(name, []):
            if len(variant.arguments) != len(arguments):
                continue
            bound = dict(zip(variant.arguments, arguments, strict=True))
            for binding in self._bindings(variant, bound, state):
                return self._step(action, variant, binding)
        raise LearningError(f"the step {action} is not one the action model explains in the "
                            "state it is done in (rules/learning/ maps the substrate's "
                            "actions to STRIPS)")

    def _bindings(self, variant: Variant, bound: dict[str, str],
                  state: frozenset[str]) -> Iterator[dict[str, str]]:
        """Values of the other parameters under which the fluent preconditions hold."""
        fluents = [c for c in variant.pre if c.positive and c.predicate != "="
                   and self.predicates[c.predicate].kind == "fluent"
                   and self._template(c).text.split("(")[0] not in self.derived]
        yield from self._match(fluents, bound, state)

    def _match(self, conditions: list[Condition], bound: dict[str, str],
               state: frozenset[str]) -> Iterator[dict[str, str]]:
        if not conditions:
            yield bound
            return
        first, rest = conditions[0], conditions[1:]
        template = self._template(first)
        used = {int(n) - 1 for n in re.findall(r"\$(\d+)", template.text)}
        unknown = list(dict.fromkeys(a for i, a in enumerate(first.arguments)
                                     if i in used and a.startswith("?") and a not in bound))
        groups = {a: f"g{i}" for i, a in enumerate(unknown)}
        values = [(None, bound[a]) if a in bound else (groups[a], "") if a in groups
                  else (None, a) for a in first.arguments]
        pattern = re.compile(_literal_pattern(template, values))
        for fluent in sorted(state):
            found = pattern.fullmatch(fluent)
            if found is not None:
                more = {a: found.group(g) for a, g in groups.items()}
                yield from self._match(rest, {**bound, **more}, state)

    def _template(self, condition: Condition) -> Template:
        return self.predicates[condition.predicate]

    def _step(self, action: str, variant: Variant, binding: dict[str, str]) -> GroundStep:
        values = dict(binding)
        for number, parameter in enumerate(variant.parameters):
            values.setdefault(parameter, f"{UNBOUND}{number}")
        # A parameter only static facts read (the rooms and the route of the PDDL export's
        # go) is a name of its own in each place: the room of a place, not the place the
        # robot stands at when that is a room; macro learning lifts it to its own variable.
        changing = {a for c in (*variant.pre, *variant.add, *variant.delete)
                    if c.predicate != "=" and self._template(c).kind == "fluent"
                    for a in c.arguments}
        for number, parameter in enumerate(variant.parameters):
            if parameter not in changing and not values[parameter].startswith(UNBOUND):
                values[parameter] = f"{READ}{number}_{values[parameter]}"
        if any(v.startswith(READ) for v in values.values()):
            name = split_term(action)[0]
            action = f"{name}({','.join(values[a] for a in variant.arguments)})"
        parts: dict[str, set[str]] = {k: set() for k in ("static", "pre", "pre_not", "add",
                                                            "delete")}
        distinct: set[tuple[str, str]] = set()
        for condition in variant.pre:
            arguments = [values.get(a, a) for a in condition.arguments]
            if condition.predicate == "=":
                if not condition.positive:
                    distinct.add((arguments[0], arguments[1]))
                continue
            template = self._template(condition)
            if template.kind == "none":
                continue
            literal = template.render(arguments)
            key = ("static" if template.kind == "static"
                   else "pre" if condition.positive else "pre_not")
            parts[key].add(literal if condition.positive or key == "pre_not"
                           else f"not {literal}")
        for key, conditions in (("add", variant.add), ("delete", variant.delete)):
            for condition in conditions:
                template = self._template(condition)
                if template.kind == "fluent":
                    parts[key].add(template.render([values.get(a, a)
                                                    for a in condition.arguments]))
        lifted = frozenset(v for p, v in values.items() if p in variant.parameters)
        return GroundStep(action, frozenset(parts["static"]), frozenset(parts["pre"]),
                          frozenset(parts["pre_not"]), frozenset(parts["add"]),
                          frozenset(parts["delete"] - parts["add"]), frozenset(distinct),
                          lifted)


def _literal_pattern(template: Template, values: Sequence[tuple[str | None, str]]) -> str:
    """A regular expression of the template: known values as they are, a group for others."""
    markers = [f"\x00{i}\x00" for i in range(len(values))]
    pattern = re.escape(template.render(markers))
    for marker, (group, value) in zip(markers, values, strict=True):
        piece = f"(?P<{group}>[^,()]+)" if group else re.escape(value)
        pattern = pattern.replace(re.escape(marker), piece, 1)
    return pattern


def split_term(term: str) -> tuple[str, list[str]]:
    """``put_on(cup1,table2)`` as ``("put_on", ["cup1", "table2"])`` (flat terms only)."""
    name, _, rest = term.partition("(")
    return name, [a for a in rest.rstrip(")").split(",") if a]


def _conditions(node: Any, name: Any) -> list[Condition]:
    """A unified-planning conjunction of literals as Conditions."""
    if node.is_and():
        return [c for arg in node.args for c in _conditions(arg, name)]
    if node.is_true():
        return []
    if node.is_not():
        return [Condition(not c.positive, c.predicate, c.arguments)
                for c in _conditions(node.arg(0), name)]
    if node.is_equals():
        return [Condition(True, "=", tuple(_argument(a, name) for a in node.args))]
    if node.is_fluent_exp():
        return [Condition(True, name(node.fluent().name),
                          tuple(_argument(a, name) for a in node.args))]
    raise LearningError(f"not STRIPS: the condition {node} (only conjunctions of literals)")


def _argument(node: Any, name: Any) -> str:
    if node.is_parameter_exp():
        return "?" + node.parameter().name
    if node.is_object_exp():
        return str(name(node.object().name))
    raise LearningError(f"not STRIPS: the term {node}")


def _variant(action: Any, arguments: Sequence[str] | None, name: Any) -> Variant:
    """The Variant of one unified-planning action (`arguments`: None for all parameters)."""
    parameters = tuple("?" + p.name for p in action.parameters)
    pre = tuple(c for p in action.preconditions for c in _conditions(p, name))
    add: list[Condition] = []
    delete: list[Condition] = []
    for effect in action.effects:
        if effect.is_conditional() or not effect.value.is_bool_constant():
            raise LearningError(f"not STRIPS: the effect {effect} of {action.name}")
        [condition] = _conditions(effect.fluent, name)
        (add if effect.value.is_true() else delete).append(condition)
    chosen = parameters if arguments is None else tuple("?" + a for a in arguments)
    missing = set(chosen) - set(parameters)
    if missing:
        raise LearningError(f"the PDDL action {action.name} has no parameter "
                            f"{', '.join(sorted(missing))}")
    return Variant(name(action.name), parameters, chosen, pre, tuple(add), tuple(delete))


def substrate_model(substrate: Substrate, substrate_name: str = "household",
                    folder: Path | None = None) -> ActionModel:
    """The action model of a substrate, from its learning file and its PDDL domain."""
    path = (folder or LEARNING_FOLDER) / f"{substrate_name}.yaml"
    if not path.is_file():
        raise LearningError(f"no action model to learn macros of the {substrate_name} "
                            f"substrate: {path} is missing")
    spec = yaml.safe_load(path.read_text(encoding="utf-8"))
    domain = (default_folder() / spec["domain"]).read_text(encoding="utf-8")
    problem = _read_domain(domain.replace(";; ROUTES", spec.get("routes", "")))
    actions = {a.name: a for a in problem.actions}
    predicates = {name: _template(value) for name, value in spec["predicates"].items()}
    variants: dict[str, list[Variant]] = {}
    for action, ways in spec["actions"].items():
        for way in ways:
            if way["pddl"] not in actions:
                raise LearningError(f"{path}: {way['pddl']} is no action of {spec['domain']}")
            variants.setdefault(action, []).append(
                _variant(actions[way["pddl"]], way["arguments"], str))
    derived = frozenset(f.name for f in substrate.fluents if not f.inertial)
    sorts = {a.name: list(a.parameters) for a in substrate.actions}
    return ActionModel(substrate_name, variants, predicates, derived, sorts)


def _template(value: Mapping[str, str] | None) -> Template:
    if not value:
        return Template("none")
    [(kind, text)] = value.items()
    return Template(kind, text)


def pddl_model(problem: Any, names: Any) -> ActionModel:
    """The action model of a unified-planning problem, in the ASP names of `names`."""
    static = {names(f.name) for f in problem.get_static_fluents()}
    predicates: dict[str, Template] = {}
    for fluent in problem.fluents:
        asp = names(fluent.name)
        arity = len(fluent.signature)
        text = asp + (f"({','.join(f'${i}' for i in range(1, arity + 1))})" if arity else "")
        predicates[asp] = Template("static" if asp in static else "fluent", text)
    variants = {names(a.name): [_typed(_variant(a, None, names), a, names)]
                for a in problem.actions}
    for kind in problem.user_types:
        asp = f"type_{names(kind.name)}"  # as planner/pddl_import.py names a type
        predicates[asp] = Template("static", f"{asp}($1)")
    sorts = {names(a.name): [names(p.type.name) for p in a.parameters] for a in problem.actions}
    domain = names(problem.name.split("_")[0]) if problem.name else "pddl"
    return ActionModel(domain, variants, predicates, frozenset(), sorts)


def _typed(variant: Variant, action: Any, names: Any) -> Variant:
    """The variant with its parameters' types as world facts (they bind a macro's variables)."""
    types = tuple(Condition(True, f"type_{names(p.type.name)}", ("?" + p.name,))
                  for p in action.parameters if p.type.is_user_type())
    return Variant(variant.pddl, variant.parameters, variant.arguments, types + variant.pre,
                   variant.add, variant.delete)


def _read_domain(text: str) -> Any:
    try:
        from unified_planning.io import PDDLReader
    except ImportError:
        raise LearningError("learning macros needs unified-planning: "
                            "pip install -e '.[bench]'") from None
    try:
        return PDDLReader().parse_problem_string(text)
    except Exception as error:  # noqa: BLE001 - the reader raises many kinds
        raise LearningError(f"the substrate's PDDL domain is not readable: {error}") from None
