"""Transformation rule modules: YAML files whose rules map DRS shapes to ASP templates.

A template is ordinary ASP in which slot atoms, all starting with ``_``, stand for
what the sentence contributes (see SLOTS). Templates are parsed with clingo at load
time and checked against an allow-list, so a malformed module fails at its
file:line before any sentence reaches it.
"""

from __future__ import annotations

from dataclasses import dataclass

from clingo.ast import AST, ASTType

from kejia.grammar._yaml import Checker, LineDict
from kejia.transform import _ast, finite
from kejia.transform.errors import CompileError
from kejia.transform.terms import Fn, Rule, Var, map_terms, rule_from_ast, variables

# slot name → (number of arguments, where it may stand, what it expands to)
SLOTS: dict[str, tuple[int, str, str]] = {
    "_restrictions": (0, "body", "the static description of the referents: sorts, attributes, "
                      "parts, 'other', and where command objects are at time 0"),
    "_fact": (1, "any", "what an assertion or question claims, at the given time"),
    "_conditions": (1, "body", "the if-clause at the given time; 'not' and 'nothing' as "
                    "negation as failure"),
    "_effect": (1, "any", "what a conditional concludes, at the given time"),
    "_goals": (1, "body", "the fluents the tasks achieve (each verb's goal), at the given time "
               "or, for verbs with 'time: any', at some time of their own"),
    "_actions": (1, "body", "the primitive action of a task (occurs(A,T)); without one, its goal"),
    # action descriptions (rules/transform/actions.yaml) [minimal edit, flagged: actions12]
    "_occurs": (1, "body", "the actions an if-clause names ('if you press …'), occurs(A,T)"),
    "_ended": (1, "any", "the fluents a conclusion names, as ends(F,T): what an action ends"),
    # procedures (rules/transform/procedures.yaml) [proc12]
    "_procedure": (0, "head", "a procedure as procedure(Task,steps(A1,…),achieves(G,…)): the "
                   "task after 'To', its steps' primitive actions in order, its goal"),
    "_describe": (1, "head", "the description of the individuals an existential introduces, "
                  "as facts"),
}
TERM_SLOTS = {"_answer": "the questioned referent of a where/what question"}
SHAPES = ("assertion/state", "assertion/existence", "command/task", "conditional/rule",
          "question/where", "question/what", "question/yesno",
          # action descriptions [minimal edit, flagged: actions12]
          "conditional/action", "conditional/precondition", "conditional/change",
          "conditional/procedure")
POLARITIES = ("positive", "negative")
_RULE_KEYS = ("id", "match", "asp", "prepositions", "skolem", "note")
_MODULE_KEYS = ("module", "description", "rules")


@dataclass(frozen=True)
class TemplateRule:
    """One rule of a module: which DRS shapes it handles and the ASP it emits."""

    module: str
    id: str
    shapes: frozenset[str]
    polarity: str | None
    statements: tuple[Rule, ...]
    source: str
    prepositions: str = "fluent"
    skolem: bool = False
    anchored: bool | None = None

    @property
    def name(self) -> str:
        """``module/id``, the rule's name in provenance and messages."""
        return f"{self.module}/{self.id}"

    def matches(self, shape: str, polarity: str, anchored: bool) -> bool:
        """Whether the rule handles this shape, polarity and anchoring (None: any)."""
        return (shape in self.shapes and self.polarity in (None, polarity)
                and self.anchored in (None, anchored))


@dataclass(frozen=True)
class Module:
    """A transformation module: a named, ordered list of template rules."""

    name: str
    rules: tuple[TemplateRule, ...]
    source: str
    description: str = ""


def read_module(document: LineDict, source: str) -> Module:
    """Validate and compile one module document."""
    check = Checker(source)
    check.keys(document, "a module", _MODULE_KEYS)
    name = document.get("module")
    if not isinstance(name, str) or not _ast_identifier(name):
        raise check.wrong(name, document.line_of("module"), "'module'", "a name", "tasks")
    compiled = []
    seen: set[str] = set()
    lines: list[int] = []  # the line of each template statement, in order
    for spec, line in check.items(document.get("rules"), document.line_of("rules"), "'rules'",
                                  nonempty=True):
        template = _read_rule(name, spec, check, line)
        if template.id in seen:
            raise check.fail(line, f"rule id {template.id!r} is used twice in this module")
        seen.add(template.id)
        compiled.append(template)
        lines += [line] * len(template.statements)
    statements = [rule for template in compiled for rule in template.statements]
    if (index := finite.unbounded(statements)) is not None:
        raise check.fail(lines[index], f"'{statements[index]}' is refused: {finite.REASON}")
    return Module(name, tuple(compiled), f"{source}:{document.line}",
                  str(document.get("description", "")))


def _ast_identifier(name: str) -> bool:
    return name.replace("_", "a").replace("-", "a").isalnum() and name[:1].isalpha()


def _read_rule(module: str, spec: object, check: Checker, line: int) -> TemplateRule:
    spec = check.mapping(spec, line, "a rule", _RULE_KEYS, ("id", "match", "asp"),
                         example="{id: goal, match: {shape: command/task}, asp: …}")
    rule_id = spec.get("id")
    if not isinstance(rule_id, str) or not _ast_identifier(rule_id):
        raise check.wrong(rule_id, spec.line_of("id"), "'id'", "a short name", "goal")
    shapes, polarity, anchored = _read_match(spec, check)
    prepositions = check.choice(spec.get("prepositions", "fluent"), spec.line_of("prepositions"),
                                "'prepositions'", ("fluent", "locative"))
    text = check.text(spec.get("asp"), spec.line_of("asp"), "'asp'", nonempty=True,
                      example="|\n  goal :- ...")
    # A block scalar starts on the line after its key.
    first_line = spec.line_of("asp") + (1 if "\n" in text.rstrip("\n") or text.endswith("\n")
                                        else 0)
    statements = _compile_template(text, check, first_line)
    skolem = check.flag(spec.get("skolem", False), spec.line_of("skolem"), "'skolem'")
    return TemplateRule(module, rule_id, shapes, polarity, statements,
                        f"{check.source}:{spec.line}", prepositions, skolem, anchored)


def _read_match(spec: LineDict, check: Checker
                ) -> tuple[frozenset[str], str | None, bool | None]:
    match = check.mapping(spec.get("match"), spec.line_of("match"), "'match'",
                          ("shape", "polarity", "anchored"), ("shape",),
                          example="{shape: command/task}")
    shapes = match["shape"]
    shapes = [shapes] if isinstance(shapes, str) else shapes
    if not isinstance(shapes, list) or not shapes:
        raise check.wrong(shapes, match.line_of("shape"), "'shape'",
                          "a DRS shape or a list of them", "command/task")
    for shape in shapes:
        if shape not in SHAPES:
            raise check.fail(match.line_of("shape"), f"unknown DRS shape {shape!r}; known "
                             "shapes: " + ", ".join(SHAPES))
    polarity = match.get("polarity")
    if polarity is not None:
        check.choice(polarity, match.line_of("polarity"), "'polarity'", POLARITIES)
    anchored = match.get("anchored")
    if anchored is not None:
        check.flag(anchored, match.line_of("anchored"), "'anchored'")
    return frozenset(shapes), polarity, anchored


def _compile_template(text: str, check: Checker, first_line: int) -> tuple[Rule, ...]:
    fail = check.fail
    source = check.source
    for directive in ("#include", "#script"):
        if directive in text:
            offset = text[: text.index(directive)].count("\n")
            raise fail(first_line + offset, f"'{directive}' is not allowed in a template")
    try:
        statements = _ast.parse_statements(text, source)
    except _ast.AspSyntaxError as error:
        raise fail(first_line + error.line - 1, f"ASP syntax error: {error.detail}") from None
    kept = []
    for statement in statements:
        line = first_line + statement.location.begin.line - 1
        if statement.ast_type == ASTType.Comment:
            continue
        if statement.ast_type != ASTType.Rule:
            raise fail(line, f"a template may hold only rules, not {statement.ast_type.name}")
        if _ast.has_external_call(statement):
            raise fail(line, "'@' calls are not allowed in a template")
        _check_slots(statement, line, check)
        try:
            rule = rule_from_ast(statement)
        except CompileError as error:
            raise fail(line, str(error)) from None
        reserved = [name for name in variables(rule) if "__" in name]
        if reserved:
            raise fail(line, f"variable {reserved[0]} has '__', which the engine keeps for its "
                       "own variables")
        kept.append(_answer_slot(rule))
    if not kept:
        raise fail(first_line, "the template holds no rule")
    return tuple(kept)


ANSWER = "__answer"


def _answer_slot(rule: Rule) -> Rule:
    """The term slot ``_answer`` becomes a variable, so plain substitution fills it."""
    slot = Fn("_answer")
    return map_terms(rule, lambda term: Var(ANSWER) if term == slot else None)


def _check_slots(statement: AST, line: int, checker: Checker) -> None:
    head = statement.head
    fail = checker.fail

    def check(node: AST, where: str) -> None:
        def visit(item: AST) -> None:
            if item.ast_type == ASTType.SymbolicAtom:
                term = item.symbol
                name = getattr(term, "name", "")
                if not name.startswith("_"):
                    return
                if name not in SLOTS:
                    raise fail(line, f"unknown slot {name!r}; slots are "
                               + ", ".join([*SLOTS, *TERM_SLOTS]))
                arity, allowed, _ = SLOTS[name]
                args = getattr(term, "arguments", [])
                if len(args) != arity:
                    raise fail(line, f"slot {name} takes {arity} argument(s)")
                if allowed not in ("any", where):
                    raise fail(line, f"slot {name} may stand only in the {allowed}")

        _ast.walk(node, visit)

    check(head, "head")
    for item in statement.body:
        check(item, "body")
