"""The rule engine: DRS → matching template rule → ASP rules as clingo AST, validated.

For each part of a sentence (its *unit*: the claims of an assertion, the positive
tasks of a command, each prohibition, a conditional, a question) the engine finds
the first template rule whose match fits the DRS shape, fills the template's slots
from the interpretation, names variables X, Y, Z … in order of appearance, and
grounds the result with clingo to prove it valid before anyone sees it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from kejia.grammar.drs import DRS, Atom, Happening, Implication, Negation, Task, linked
from kejia.grammar.semantics import build_drs
from kejia.transform.errors import CompileError
from kejia.transform.interpret import Interpretation, Unit
from kejia.transform.modules import ANSWER, TemplateRule
from kejia.transform.printing import order_body, rename_variables
from kejia.transform.ruleset import RuleSet
from kejia.transform.terms import BodyItem, Lit, Rule, Term, substitute, variables
from kejia.transform.validation import Validator


@dataclass(frozen=True)
class Provenance:
    """Where an emitted rule came from: sentence, template rule, its file:line, the words."""

    sentence: str
    rule: str
    source: str
    words: tuple[tuple[str, str], ...] = ()
    auxiliary: bool = False

    def to_json(self) -> dict[str, Any]:
        """The provenance as a JSON object, for ``--json`` output."""
        return {"sentence": self.sentence, "rule": self.rule, "source": self.source,
                "auxiliary": self.auxiliary,
                "words": [{"word": w, "source": s} for w, s in self.words]}


@dataclass(frozen=True)
class EmittedRule:
    """One ASP rule (the engine's term model and its text) with its provenance."""

    rule: Rule
    text: str
    provenance: Provenance


@dataclass(frozen=True)
class Translation:
    """A sentence, its DRS and the ASP the transformation emitted for it."""

    drs: DRS
    rules: tuple[EmittedRule, ...]

    @property
    def asp(self) -> str:
        """The rules alone, one per line."""
        return "\n".join(rule.text for rule in self.rules)

    def text(self) -> str:
        """The rules with provenance as % comments (the standalone text form)."""
        lines = [f"% {comment_text(self.drs.text)}"]
        current = None
        for rule in self.rules:
            origin = (rule.provenance.rule, rule.provenance.source)
            if origin != current:
                lines.append(f"% {comment_text(rule.provenance.rule)}  "
                             f"{comment_text(rule.provenance.source)}")
                current = origin
            lines.append(rule.text)
        return "\n".join(lines)

    def to_json(self) -> dict[str, Any]:
        """The sentence, its shape and its rules with provenance, for ``--json`` output."""
        return {"sentence": self.drs.text, "ok": True, "shape": self.drs.shape,
                "asp": self.asp,
                "rules": [{"asp": r.text, **r.provenance.to_json()} for r in self.rules]}


def comment_text(text: str) -> str:
    """Text safe inside a % comment: no line breaks or control characters.

    A folder name with a newline must not put a directive into a saved program.
    """
    return "".join(c if c.isprintable() else "?" for c in text)


class Transformer:
    """Turns LSNL text into validated ASP with one rule set."""

    def __init__(self, rules: RuleSet) -> None:
        self.rules = rules
        self.validator = Validator()

    def drs(self, text: str) -> list[DRS]:
        """Parse a text of one or more sentences into their DRSs."""
        tree = self.rules.parser.parse(text)
        return build_drs(self.rules.lexicon, text, tree)

    def translate(self, text: str) -> list[Translation]:
        """The translation of every sentence in `text`."""
        return [self.compile(drs) for drs in self.drs(text)]

    def compile(self, drs: DRS, bindings: dict[str, str] | None = None) -> Translation:
        """The validated ASP of one DRS; `bindings` fix referents to world ids."""
        emitted: list[EmittedRule] = []
        for unit in units(drs):
            template = self.match(unit, drs)
            interpretation = Interpretation(drs, unit, self.rules.lexicon, self.rules.compiled,
                                            template.prepositions, template.skolem,
                                            dict(bindings or {}))
            statements = [r for s in template.statements for r in expand(s, interpretation,
                                                                          template)]
            if not statements:
                raise CompileError(f"{drs.text}: {template.name} ({template.source}) produced "
                                   "no ASP for this sentence")
            words = tuple(sorted(interpretation.words.items()))
            for statement in statements:
                emitted.append(_emit(statement, drs, template, words, auxiliary=False))
            for statement in interpretation.aux_rules:
                emitted.append(_emit(statement, drs, template, words, auxiliary=True))
            for statement in interpretation.universal_rules:
                emitted.append(_emit(statement, drs, template, words, auxiliary=True,
                                     reading="'every'"))
        return Translation(drs, tuple(validate(drs, emitted, self.validator)))

    def match(self, unit: Unit, drs: DRS) -> TemplateRule:
        """The first template rule, in module order, whose match fits the unit."""
        for module in self.rules.modules:
            for template in module.rules:
                if template.matches(unit.shape, unit.polarity, unit.anchored):
                    return template
        raise CompileError(
            f"{drs.text}: no transformation rule handles a {unit.polarity} {unit.shape} "
            f"sentence (modules: {', '.join(m.name for m in self.rules.modules)}); add a rule "
            f"with match: {{shape: {unit.shape}, polarity: {unit.polarity}}}")


def _emit(statement: Rule, drs: DRS, template: TemplateRule,
          words: tuple[tuple[str, str], ...], auxiliary: bool,
          reading: str = "'not'/'nothing'") -> EmittedRule:
    renamed = rename_variables(order_body(statement))
    label = template.name + (f" (auxiliary for {reading})" if auxiliary else "")
    return EmittedRule(renamed, str(renamed),
                       Provenance(drs.text, label, template.source, words, auxiliary))


def units(drs: DRS) -> list[Unit]:
    """The parts of a sentence that template rules handle one at a time."""
    if drs.mood == "command":
        tasks = [c for c in drs.box.conditions if isinstance(c, Task)]
        positive = tuple(t for t in tasks if not t.negated)
        result = []
        if positive:
            result.append(Unit(drs.shape, "positive", positive, _component(drs, positive)))
        result.extend(Unit(drs.shape, "negative", (t,), _component(drs, (t,)))
                      for t in tasks if t.negated)
        return result
    # [minimal edit, flagged: manual] "only if A and B": a precondition per state
    count = sum(isinstance(c, Implication) for c in drs.box.conditions)
    shown = range(count) if drs.shape == "conditional/precondition" else range(1)
    return [Unit(drs.shape, _polarity(drs), anchored=_anchored(drs), implication=index)
            for index in shown]


def _polarity(drs: DRS) -> str:
    conditions = drs.box.conditions
    if drs.mood == "conditional":
        implication = next(c for c in conditions if isinstance(c, Implication))
        conditions = implication.consequent.conditions
    negated = any(isinstance(c, Negation) for c in conditions)
    claimed = any(isinstance(c, Atom) and c.claim for c in conditions)
    return "negative" if negated and not claimed else "positive"


def _anchored(drs: DRS) -> bool:
    """Whether something in the rule's body binds its time.

    True unless the sentence is a conditional whose if-clause states nothing positive
    that changes over time (then nothing in the body binds the rule's time).
    """
    if drs.mood != "conditional":
        return True
    implication = next(c for c in drs.box.conditions if isinstance(c, Implication))
    return any(isinstance(c, Happening) or isinstance(c, Atom) and c.kind == "relation"
               or isinstance(c, Atom) and c.kind == "adjective" and c.extra == "fluent"
               for c in implication.antecedent.conditions)


def _component(drs: DRS, tasks: tuple[Task, ...]) -> frozenset[str]:
    """The referents a group of tasks is about, and those linked to them."""
    start = {r for t in tasks for _, refs in t.roles for r in refs}
    links = [set(c.args) for c in drs.box.conditions if isinstance(c, Atom) and len(c.args) > 1]
    return frozenset(linked(start, links))


# --- slot expansion -------------------------------------------------------------------
def _slot(item: BodyItem | Lit) -> tuple[str, Term | None] | None:
    """(name, argument) when `item` is a slot literal such as ``_goals(lasttime)``."""
    if isinstance(item, Lit) and item.atom.name.startswith("_"):
        return item.atom.name, (item.atom.args[0] if item.atom.args else None)
    return None


def _fill(name: str, time: Term | None, interpretation: Interpretation) -> list[BodyItem]:
    if name == "_restrictions":
        return interpretation.restrictions()
    if name == "_describe":
        return interpretation.described()
    if name == "_procedure":
        return interpretation.procedure()
    assert time is not None, "slot arity is checked when the module loads"
    timed = {"_fact": interpretation.facts, "_conditions": interpretation.conditions,
             "_effect": interpretation.effects, "_goals": interpretation.goals,
             "_actions": interpretation.actions,
             "_occurs": interpretation.occurs, "_ended": interpretation.ended}  # actions12
    return timed[name](time)


def expand(statement: Rule, interpretation: Interpretation, template: TemplateRule) -> list[Rule]:
    """Fill a template statement's slots; a head slot gives one rule per literal."""
    if ANSWER in variables(statement):
        statement = substitute(statement, {ANSWER: interpretation.answer()})
    body: list[BodyItem] = []
    for item in statement.body:
        slot = _slot(item)
        if slot is None or not isinstance(item, Lit):
            body.append(item)
            continue
        filled = _fill(slot[0], slot[1], interpretation)
        if item.negated:
            if len(filled) != 1 or not isinstance(filled[0], Lit) or filled[0].negated:
                raise CompileError(f"{interpretation.drs.text}: {template.name}: 'not "
                                   f"{slot[0]}' needs exactly one positive literal")
            filled = [Lit(filled[0].atom, True)]
        body.extend(filled)
    head_slot = _slot(statement.head) if statement.head is not None else None
    if head_slot is None:
        return [Rule(statement.head, tuple(body))]
    rules = []
    for head in _fill(head_slot[0], head_slot[1], interpretation):
        if not isinstance(head, Lit) or head.negated:
            raise CompileError(f"{interpretation.drs.text}: {template.name} "
                               f"({template.source}) would put '{head}' in a rule head")
        rules.append(Rule(head, tuple(body)))
    return rules


# --- validation -----------------------------------------------------------------------
def validate(drs: DRS, rules: list[EmittedRule], validator: Validator) -> list[EmittedRule]:
    """Parse and ground the rules with clingo; an error names the rule that caused it."""
    messages = validator.check("\n".join(rule.text for rule in rules), drs.text)
    if messages:
        raise CompileError(_explain(drs, rules, messages))
    return rules


def _explain(drs: DRS, rules: list[EmittedRule], messages: list[str]) -> str:
    lines = [f"{drs.text}: the ASP is not valid clingo"]
    for index, rule in enumerate(rules):
        mine = [m for m in messages if m.startswith(f"<block>:{index + 1}:")]
        if not mine:
            continue
        lines.append(f"  {rule.text}")
        lines.append(f"  from {rule.provenance.rule} ({rule.provenance.source})")
        for message in mine:
            for part in message.strip().splitlines():
                if "is unsafe" in part:
                    name = part.split("'")[1]
                    lines.append(f"  variable {name} is unsafe: no positive literal in the body "
                                 "binds it (a variable under 'not', in the head or in a "
                                 "comparison must also occur in a positive body literal)")
                elif "error:" in part and "unsafe variables" not in part:
                    lines.append("  " + part.split("error:", 1)[1].strip())
    return "\n".join(lines)
