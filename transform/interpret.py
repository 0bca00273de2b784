"""Interpretation: a DRS's words, read through the lexicon, as substrate literals.

This applies the paper's interpretation rules: nouns, names and adjectives become
sorts and attributes of the world model; prepositions become fluents; verbs the
goals and actions the lexicon defines for them in the substrate language;
``not``/``nothing`` negation as failure. What it produces fills a template's slots.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

from kejia.grammar.drs import DRS, Atom, Box, Condition, Happening, Implication, Negation, Task
from kejia.grammar.lexicon import Lexicon
from kejia.transform import ranking, terms, universal
from kejia.transform.errors import CompileError
from kejia.transform.lexicon_terms import CompiledLexicon
from kejia.transform.terms import BodyItem, Fn, Lit, Rule, Term, Var


@dataclass
class Unit:
    """The part of a sentence one template rule turns into ASP."""

    shape: str
    polarity: str
    tasks: tuple[Task, ...] = ()
    referents: frozenset[str] | None = None  # None: all of the sentence's
    anchored: bool = True  # the if-clause names a positive state, which binds its time
    # [minimal edit, flagged: manual] which implication of the sentence: "You can open the
    # door only if A and B" is one rule per state (grammar/_semantics_actions.py)
    implication: int = 0


@dataclass
class Interpretation:
    """Everything a template's slots can draw on, for one unit of one sentence."""

    drs: DRS
    unit: Unit
    lexicon: Lexicon
    compiled: CompiledLexicon
    mode: str = "fluent"
    skolem: bool = False
    bindings: dict[str, str] = field(default_factory=dict)  # referent → world id
    aux_rules: list[Rule] = field(default_factory=list)
    universal_rules: list[Rule] = field(default_factory=list)  # "every": transform/universal.py
    words: dict[str, str] = field(default_factory=dict)
    _terms: dict[str, Term] = field(default_factory=dict)
    _fresh_time: int = 0
    _atoms_about: dict[str, list[Atom]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for atom in _all_atoms(self.drs.box):
            self._atoms_about.setdefault(atom.args[0], []).append(atom)

    # --- referents as terms -----------------------------------------------------
    def term(self, referent: str) -> Term:
        """The ASP term of a referent: a variable, or a fixed term (me → user)."""
        if referent not in self._terms:
            self._terms[referent] = self._make_term(referent)
        return self._terms[referent]

    def _make_term(self, referent: str) -> Term:
        if referent in self.bindings:  # the user said which one ("the red one")
            return terms.const(self.bindings[referent])
        for atom in self._atoms_about.get(referent, ()):
            if atom.kind == "pronoun":
                pronoun = self.lexicon.pronouns[atom.word]
                self.words[atom.word] = pronoun.source
                return self.compiled.pronoun_term(atom.word)
            if atom.kind == "about":
                return terms.fun("about", [self.term(atom.args[1])])
            if atom.kind == "count":
                sort = self.lexicon.nouns[atom.word].sort or atom.word
                fluent = self.lexicon.prepositions[atom.extra].fluent
                return terms.fun("how_many", [terms.const(sort), terms.const(fluent),
                                             self.term(atom.args[1])])
            if atom.kind == "noun" and self.lexicon.nouns[atom.word].term is not None:
                return self._noun_term(referent, atom)
        if self.skolem and referent in self.drs.new:
            return terms.const(self._skolem_name(referent))
        return terms.var(f"R__{referent[1:]}")

    def _noun_term(self, referent: str, atom: Atom) -> Term:
        noun = self.lexicon.nouns[atom.word]
        self.words[noun.word] = noun.source
        of = next((a.args[1] for a in self._atoms_about.get(referent, ()) if a.kind == "of"),
                  None)
        template = self.compiled.noun_term(noun.word)
        needs_of = "Of" in terms.variables(template)
        if needs_of and of is None:
            raise CompileError(f"{self.drs.text}: '{noun.word}' needs 'of …' (the {noun.word} "
                               f"of what?) [{noun.source}]")
        return terms.substitute(template, {"Of": self.term(of)} if of else {})

    def _skolem_name(self, referent: str) -> str:
        """``red_can_1``: the description and the referent's place among the new ones.

        Predictable, so a person can write it in a golden file; two sentences that each
        introduce "a red can" name it alike (a knowledge base that gathers sentences must rename).
        """
        stem = self._skolem_stem(referent)
        same = [r for r in self.drs.new if self._skolem_stem(r) == stem]
        return f"{stem}_{same.index(referent) + 1}"

    def _skolem_stem(self, referent: str) -> str:
        atoms = self._atoms_about.get(referent, ())
        words = [self.lexicon.adjectives[a.word].predicate for a in atoms
                 if a.kind == "adjective"]
        words += [self.lexicon.nouns[a.word].sort or "thing" for a in atoms if a.kind == "noun"]
        return "_".join(words) or "thing"

    # --- literals -----------------------------------------------------------------
    def literals(self, atom: Atom, time: Term, mode: str | None = None) -> list[BodyItem]:
        """The literals one DRS atom stands for (none for atoms that only make terms)."""
        mode = mode or self.mode
        t = [self.term(arg) for arg in atom.args]
        if atom.kind in ("pronoun", "about", "count"):
            return []
        if atom.kind == "noun":
            noun = self.lexicon.nouns[atom.word]
            self.words[noun.word] = noun.source
            return [] if noun.sort is None or noun.term else [terms.literal(noun.sort, t)]
        if atom.kind == "name":
            name = self.lexicon.names[atom.word]
            self.words[name.word] = name.source
            return [terms.literal(name.sort, t)]
        if atom.kind == "adjective":
            adjective = self.lexicon.adjectives[atom.word]
            self.words[adjective.word] = adjective.source
            if adjective.ranks:  # a superlative: ranked within its own description
                return ranking.ranked(self, atom, list(_all_atoms(self.drs.box)))
            if adjective.fluent:
                return [terms.holds(terms.fun(adjective.predicate, t), time)]
            return [terms.literal(adjective.predicate, t)]
        if atom.kind == "of":
            noun = self.lexicon.nouns[atom.word]
            if noun.term is not None:
                return []
            if noun.of is None:
                raise CompileError(f"{self.drs.text}: '{noun.word} of …': the lexicon gives "
                                   f"'{noun.word}' no 'of' relation [{noun.source}]")
            return [terms.literal(noun.of, t)]
        if atom.kind == "relation":
            prep = self.lexicon.prepositions[atom.word]
            self.words[prep.word] = prep.source
            fluent = prep.locative if mode == "locative" else prep.fluent
            return [terms.holds(terms.fun(fluent, t), time)]
        if atom.kind == "belongs":  # where the world puts it back: belongs(O,F)
            return [terms.literal(atom.word, t)]
        if atom.kind == "distinct":
            return [terms.compare(t[0], "!=", t[1])]
        if atom.kind == "ordered":
            return [terms.compare(a, "<", b) for a, b in zip(t, t[1:], strict=False)]
        raise CompileError(f"{self.drs.text}: no interpretation for {atom}")

    def happening(self, happening: Happening, time: Term) -> Lit:
        """The ``holds`` literal of a verb's state for the happening's subject at `time`."""
        verb = self.lexicon.verbs[happening.verb]
        self.words[verb.lemma] = happening.source
        state = self.compiled.state(verb.lemma, happening.sense)
        fluent = terms.substitute(state, {"Subject": self.term(happening.subject)})
        return terms.holds(fluent, time)

    def is_static(self, atom: Atom) -> bool:
        """True for atoms no action changes (sorts, attributes, parts); false for fluents."""
        if atom.kind == "relation":
            return False
        if atom.kind == "adjective":
            return not self.lexicon.adjectives[atom.word].fluent
        return True

    # --- slots ----------------------------------------------------------------------
    def in_unit(self, atom: Atom) -> bool:
        """Whether all the atom's referents belong to the unit (all do in a whole sentence)."""
        return self.unit.referents is None or set(atom.args) <= self.unit.referents

    def restrictions(self, within: set[str] | None = None) -> list[BodyItem]:
        """Static literals of the unit's referents, and time-0 descriptions.

        `within`: of those referents only (a universal task's auxiliary); else without
        the referents only universal tasks name, which their auxiliaries restrict.
        """
        result: list[BodyItem] = []
        apart = universal.kept_apart(self) if within is None and self.unit.tasks else set()
        for atom in self._restriction_atoms():
            if not self.in_unit(atom) or (set(atom.args) <= apart if apart else False):
                continue
            if within is not None and not set(atom.args) <= within:
                continue
            if self.skolem and set(atom.args) <= set(self.drs.new):
                continue
            mode = "locative" if atom.kind == "relation" else None
            result.extend(self.literals(atom, terms.number(0), mode))
        if within is None:  # "Everything is red.": every thing that may be moved, object(X)
            ours = {n for n in universal.names(self) - apart
                    if self.unit.referents is None or n in self.unit.referents}
            result.extend(universal.things(self, ours))
        return _dedupe(result)

    def _restriction_atoms(self) -> Iterable[Atom]:
        box = self.drs.box
        for condition in box.conditions:
            if isinstance(condition, Atom) and not condition.claim:
                yield condition
            elif isinstance(condition, Implication) and \
                    condition is _implication(self.drs, self.unit.implication):
                yield from (c for c in condition.antecedent.conditions
                            if isinstance(c, Atom) and self.is_static(c))
            elif isinstance(condition, Negation) and self.unit.polarity == "negative" \
                    and self.drs.mood != "conditional":
                yield from (c for c in condition.box.conditions
                            if isinstance(c, Atom) and not c.claim)

    def described(self) -> list[BodyItem]:
        """Facts about the individuals an existential introduces (Skolem constants)."""
        facts: list[BodyItem] = []
        for atom in _all_atoms(self.drs.box):
            if not atom.claim and set(atom.args) <= set(self.drs.new) \
                    and atom.kind not in ("ordered", "distinct"):
                facts.extend(self.literals(atom, terms.number(0)))
        return facts

    def facts(self, time: Term) -> list[BodyItem]:
        """What the sentence claims: for a negative sentence, what it denies."""
        conditions = self._denied_or_claimed(self.drs.box.conditions)
        result: list[BodyItem] = []
        for condition in conditions:
            if isinstance(condition, Atom) and condition.claim:
                result.extend(self.literals(condition, time))
            elif isinstance(condition, Happening):
                result.append(self.happening(condition, time))
        return result

    def conditions(self, time: Term) -> list[BodyItem]:
        """The if-clause: fluents at `time`, negation as failure for 'not'/'nothing'."""
        antecedent = _implication(self.drs, self.unit.implication).antecedent
        result: list[BodyItem] = []
        for condition in antecedent.conditions:
            if isinstance(condition, Atom) and not self.is_static(condition):
                result.extend(self.literals(condition, time))
            elif isinstance(condition, Happening):
                result.append(self.happening(condition, time))
            elif isinstance(condition, Negation):
                result.append(self.negation(condition.box, time))
        return result

    def effects(self, time: Term) -> list[BodyItem]:
        """What a conditional concludes (for a negative one, what must not hold)."""
        implication = _implication(self.drs, self.unit.implication)
        conditions = self._denied_or_claimed(implication.consequent.conditions)
        result: list[BodyItem] = []
        for condition in conditions:
            if isinstance(condition, Happening):
                result.append(self.happening(condition, time))
            elif isinstance(condition, Atom):
                result.extend(self.literals(condition, time))
        return result

    # [minimal edit, flagged: actions12] action descriptions (rules/transform/actions.yaml)
    def occurs(self, time: Term) -> list[BodyItem]:
        """The actions an if-clause names ("if you press the button"), as occurs/2."""
        result: list[BodyItem] = []
        for task in _implication(self.drs, self.unit.implication).antecedent.conditions:
            if not isinstance(task, Task):
                continue
            action = self.compiled.action(task)
            self.words[task.verb] = task.source
            if action is None:
                raise CompileError(f"{self.drs.text}: '{task.verb}' names no primitive action "
                                   f"[{task.source}]")
            for term, _negated in self._role_instances(task, [(action, False)]):
                result.append(terms.literal("occurs", [term, time]))
        return result

    def procedure(self) -> list[BodyItem]:
        """A procedure as one fact: ``procedure(heat(X),steps(open(Y),…),achieves(hot(X)))``.

        The task is the verb after 'To' over its roles; the steps the primitive actions of
        the step verbs, in the order said, with their roles filled; what it achieves the
        task verb's goal (rules/transform/procedures.yaml; planner/macros.py reads it).
        """
        implication = _implication(self.drs, self.unit.implication)
        heading = next(c for c in implication.antecedent.conditions if isinstance(c, Task))
        self.words[heading.verb] = heading.source
        frame = self.lexicon.verbs[heading.verb].senses[heading.sense].frame
        task = terms.fun(heading.verb, [terms.var(s.role.capitalize()) for s in frame])
        goals = [g for g, negated in self._role_instances(heading,
                                                          self.compiled.goals(heading))
                 if not negated]
        steps: list[Term] = []
        for number, step in enumerate((c for c in implication.consequent.conditions
                                       if isinstance(c, Task)), 1):
            action = self.compiled.action(step)
            self.words[step.verb] = step.source
            if action is None:
                raise CompileError(f"{self.drs.text}: step {number}, '{step.verb}', names no "
                                   f"primitive action [{step.source}]")
            steps.extend(t for t, _ in self._role_instances(step, [(action, False)]))
        return [terms.literal("procedure", [t, terms.fun("steps", steps),
                                            terms.fun("achieves", goals)])
                for t, _ in self._role_instances(heading, [(task, False)])]

    def ended(self, time: Term) -> list[BodyItem]:
        """The fluents the conclusion names, as ``ends(F,T)``: what an action ends."""
        return [terms.literal("ends", [item.atom.args[0], time]) for item in self.effects(time)
                if isinstance(item, Lit) and item.atom.name == "holds"]

    def _denied_or_claimed(self, conditions: Iterable[Condition]) -> list[Condition]:
        """The conditions themselves, or for a negative unit those under its 'not'."""
        if self.unit.polarity != "negative":
            return list(conditions)
        return [c for n in conditions if isinstance(n, Negation) for c in n.box.conditions]

    def goals(self, time: Term) -> list[BodyItem]:
        """Each positive task's goal fluents, with its roles filled."""
        result: list[BodyItem] = []
        for task in self.unit.tasks:
            sense = self.lexicon.verbs[task.verb].senses[task.sense]
            self.words[task.verb] = task.source
            if universal.is_universal(self, task):  # "every cup": a goal over all of them
                result.extend(universal.goal(self, task, time))
                continue
            own_time = time
            if sense.time == "any":
                self._fresh_time += 1
                own_time = terms.var(f"T__{self._fresh_time}")
            for fluent, negated in self._role_instances(task, self.compiled.goals(task)):
                result.append(terms.holds(fluent, time if negated else own_time, negated))
        return _dedupe(result)

    def actions(self, time: Term) -> list[BodyItem]:
        """The primitive action a prohibition forbids; the goal state when there is none."""
        result: list[BodyItem] = []
        for task in self.unit.tasks:
            action = self.compiled.action(task)
            self.words[task.verb] = task.source
            if action is None:
                result.extend(terms.holds(fluent, time, negated)
                              for fluent, negated in self._role_instances(
                                  task, self.compiled.goals(task)))
                continue
            for term, _negated in self._role_instances(task, [(action, False)]):
                result.append(terms.literal("occurs", [term, time]))
        return _dedupe(result)

    def label(self, term: Term) -> str:
        """A referent's term in words for a name: ``red_cup``, ``user``; "" if nothing says."""
        if isinstance(term, Fn) and not term.args:
            return term.name
        referent = next((r for r, t in self._terms.items() if t == term), None)
        atoms = self._atoms_about.get(referent or "", [])
        words = [self.lexicon.adjectives[a.word].predicate for a in atoms
                 if a.kind == "adjective" and len(a.args) == 1]
        words += [self.lexicon.nouns[a.word].sort or "thing" for a in atoms
                  if a.kind == "noun" and len(a.args) == 1 and a.args[0] == referent]
        words += [self.lexicon.names[a.word].sort for a in atoms
                  if a.kind == "name" and a.args[0] == referent]
        return "_".join(words)

    def role_instances(self, task: Task, templates: list[tuple[Term, bool]]):  # noqa: ANN201
        """Each goal or action template with the task's roles filled, and its polarity."""
        return self._role_instances(task, templates)

    def _role_instances(self, task: Task, templates: list[tuple[Term, bool]]):  # noqa: ANN202
        combos: list[dict[str, Term]] = [{}]
        for role, referents in task.roles:
            combos = [{**c, role.capitalize(): self.term(r)} for c in combos for r in referents]
        for template, negated in templates:
            for combo in combos:
                yield terms.substitute(template, combo), negated

    def answer(self) -> Term:
        """The term an answer names: the questioned referent, or ``yes`` for yes/no."""
        if self.drs.questioned is None:
            return terms.const("yes")
        return self.term(self.drs.questioned)

    # --- negation as failure ------------------------------------------------------
    def negation(self, box: Box, time: Term) -> Lit:
        """``not`` over a sub-box; an auxiliary predicate keeps local variables safe."""
        literals: list[BodyItem] = []
        fluent_names: list[str] = []
        for condition in box.conditions:
            if isinstance(condition, Atom):
                literals.extend(self.literals(condition, time))
                if condition.kind == "relation":
                    fluent_names.append(self.lexicon.prepositions[condition.word].fluent)
                elif condition.kind == "adjective":
                    fluent_names.append(self.lexicon.adjectives[condition.word].predicate)
            elif isinstance(condition, Happening):
                literals.append(self.happening(condition, time))
                fluent_names.append(condition.verb)
            else:
                raise CompileError(f"{self.drs.text}: a nested 'not' or 'if' under 'not' is not "
                                   "supported")
        if not box.referents and len(literals) == 1:
            return _negate(literals[0])
        local = {term.name for r in box.referents if isinstance(term := self.term(r.name), Var)}
        shared = [v for v in terms.variables(terms.rule(None, literals)) if v not in local]
        args = [terms.var(v) for v in shared]
        name = self._aux_name(box, fluent_names)
        self.aux_rules.append(terms.rule(terms.literal(name, args), literals))
        return terms.literal(name, args, negated=True)

    def _aux_name(self, box: Box, fluents: list[str]) -> str:
        """A name read off the negated content: ``something_on(U,T)``, ``on_table(X,T)``.

        Different content never shares a name, across sentences too (``red_can_on``).
        """
        local = {r.name: r for r in box.referents}
        atoms = [a for a in box.conditions if isinstance(a, Atom)]

        def label(referent: str) -> str:
            words = [self.lexicon.adjectives[a.word].predicate for a in atoms
                     if a.kind == "adjective" and a.args[0] == referent]
            words += [self.lexicon.nouns[a.word].sort or "thing" for a in atoms
                      if a.kind == "noun" and a.args[0] == referent]
            quantifier = self.lexicon.quantifiers.get(local[referent].phrase)
            if not words:
                words = ["someone" if quantifier and quantifier.person else "something"]
            return "_".join(words)

        parts = []
        for atom in atoms:
            if atom.kind == "relation":
                fluent = self.lexicon.prepositions[atom.word].fluent
                first, second = atom.args
                if first in local:
                    parts.append(f"{label(first)}_{fluent}")
                elif second in local:
                    parts.append(f"{fluent}_{label(second)}")
                else:
                    parts.append(fluent)
            elif atom.kind == "adjective" and atom.args[0] not in local:
                parts.append(self.lexicon.adjectives[atom.word].predicate)
        parts += [c.verb for c in box.conditions if isinstance(c, Happening)]
        base = "_and_".join(dict.fromkeys(parts)) or "_".join(dict.fromkeys(fluents)) or "holds"
        taken = {r.head.atom.name for r in self.aux_rules if r.head}
        name, index = base, 1
        while name in taken:
            index += 1
            name = f"{base}_{index}"
        return name


def _negate(literal: BodyItem) -> Lit:
    if not isinstance(literal, Lit):
        raise CompileError("cannot negate a comparison")
    return Lit(literal.atom, True)


def _implication(drs: DRS, index: int = 0) -> Implication:
    found = [c for c in drs.box.conditions if isinstance(c, Implication)]
    if len(found) > index:
        return found[index]
    raise CompileError(f"{drs.text}: this sentence has no 'if'")


def _all_atoms(box: Box) -> Iterable[Atom]:
    for condition in box.conditions:
        if isinstance(condition, Atom):
            yield condition
        elif isinstance(condition, Negation):
            yield from _all_atoms(condition.box)
        elif isinstance(condition, Implication):
            yield from _all_atoms(condition.antecedent)
            yield from _all_atoms(condition.consequent)


def _dedupe(literals: list[BodyItem]) -> list[BodyItem]:
    seen: set[str] = set()
    result = []
    for literal in literals:
        key = str(literal)
        if key not in seen:
            seen.add(key)
            result.append(literal)
    return result
