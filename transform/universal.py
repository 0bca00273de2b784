"""A task over every thing it names, as one goal ("Put every cup in the dishwasher.").

    goal :- not cup_not_in_dishwasher(lasttime).
    cup_not_in_dishwasher(T) :- cup(X), dishwasher(Y), time(T), not holds(in(X,Y),T).

The auxiliary holds at a time when some cup is not in the dishwasher; the goal, when
none is left out. The referents of the task (and what is linked to them: the dishwasher,
where each thing belongs, where the cans are now) are restricted in the auxiliary, not in
the goal; the semantics has already refused every 'every' whose companions are not one
thing each, so the auxiliary means "for all cups" and nothing more. The goal fluent is
read negated there, at the time of its own rule (``T``, which the planner's ``state(t)``
fixes), so the substrate's relevance needs marked ``negated: true`` offer the cups.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from kejia.grammar.drs import Atom, Box, Implication, Negation, Task, linked
from kejia.transform import terms
from kejia.transform.errors import CompileError
from kejia.transform.terms import BodyItem, Fn, Lit, Term, Var

if TYPE_CHECKING:
    from kejia.transform.interpret import Interpretation

_THING = "object"  # the world's things that may be moved (object/1): "everything"
_STEP = Var("T")   # the auxiliary's own time, as in the causal rules' auxiliaries


def names(interpretation: Interpretation) -> set[str]:
    """The universal referents of the sentence ("every cup")."""
    return {n for n, r in interpretation.drs.referents.items() if r.universal}


def is_universal(interpretation: Interpretation, task: Task) -> bool:
    """Whether a task acts on every thing of a description."""
    return bool(_roles(task) & names(interpretation))


def _roles(task: Task) -> set[str]:
    return {r for _, refs in task.roles for r in refs}


def scope(interpretation: Interpretation, task: Task) -> set[str]:
    """The task's referents and those linked to them (landmarks, where it belongs)."""
    links = [set(a.args) for a in interpretation.drs.box.conditions
             if isinstance(a, Atom) and len(a.args) > 1 and not a.claim]
    return linked(_roles(task), links)


def kept_apart(interpretation: Interpretation) -> set[str]:
    """Referents only universal tasks name: their restrictions go into the auxiliaries."""
    tasks = interpretation.unit.tasks
    universal = [scope(interpretation, t) for t in tasks if is_universal(interpretation, t)]
    other = [scope(interpretation, t) for t in tasks if not is_universal(interpretation, t)]
    return set().union(*universal) - set().union(*other)


def goal(interpretation: Interpretation, task: Task, time: Term) -> list[BodyItem]:
    """``not NAME(lasttime)``, with NAME's rules (one per goal fluent) made auxiliaries."""
    within = scope(interpretation, task)
    body = [*interpretation.restrictions(within), *things(interpretation, within)]
    bound = {v for item in body if isinstance(item, Lit) and not item.negated
             for v in terms.variables(item)}
    instances = list(interpretation.role_instances(task, interpretation.compiled.goals(task)))
    name = _name(interpretation, instances)
    for fluent, negated in instances:
        unbound = set(terms.variables(fluent)) - bound
        if unbound:
            raise CompileError(f"{interpretation.drs.text}: '{task.phrase}': nothing says what "
                               "the things it is about are; say e.g. 'every cup'")
        head = terms.literal(name, [_STEP])
        rule = terms.rule(head, [*body, terms.literal("time", [_STEP]),
                                 terms.holds(fluent, _STEP, not negated)])
        interpretation.universal_rules.append(rule)
    return [terms.literal(name, [time], negated=True)]


def things(interpretation: Interpretation, within: set[str]) -> list[BodyItem]:
    """``object(X)`` for a universal with no sort ("everything", "each thing")."""
    sorted_ones = {a.args[0] for a in _atoms(interpretation.drs.box)
                   if a.kind in ("noun", "name") and a.args
                   and interpretation.literals(a, terms.number(0))}
    return [terms.literal(_THING, [interpretation.term(n)])
            for n in sorted(names(interpretation) & within - sorted_ones)]


def _atoms(box: Box) -> list[Atom]:
    """The atoms of a box and of the boxes in it ("Every cup may not fall.")."""
    found: list[Atom] = []
    for condition in box.conditions:
        if isinstance(condition, Atom):
            found.append(condition)
        elif isinstance(condition, Negation):
            found += _atoms(condition.box)
        elif isinstance(condition, Implication):  # a norm is a rule at every time
            found += _atoms(condition.antecedent) + _atoms(condition.consequent)
    return found


def _name(interpretation: Interpretation, instances: list[tuple[Term, bool]]) -> str:
    """``cup_not_in_dishwasher``: read off the first goal fluent and its arguments."""
    fluent = instances[0][0] if instances else Fn("goal")
    label = "not"
    if isinstance(fluent, Fn):
        words = [interpretation.label(arg) for arg in fluent.args]
        first = words[0] if words and words[0] else "thing"
        label = "_".join([first, "not", fluent.name, *(w for w in words[1:2] if w)])
    taken = {r.head.atom.name for r in interpretation.universal_rules if r.head}
    taken |= {r.head.atom.name for r in interpretation.aux_rules if r.head}
    name, index = label, 1
    while name in taken:
        index += 1
        name = f"{label}_{index}"
    return name
