"""Clauses, rules and norms: what the information sentences and their ``if`` rules say.

One method per rule alias of ``lsnl.lark``: the ``clause`` alternatives `Clauses.copular`
(with ``pred_pp``, ``pred_adj``, ``pred_np`` for its predicate), ``existential``,
``happening``, ``happening_not`` and ``norm``; the sentences ``statement``,
``rule_after`` and ``rule_before``. ``not`` and ``nothing`` build in a negated box;
``if`` builds an implication whose antecedent holds the rule's referents.
"""

from __future__ import annotations

from lark import Token, Tree

from kejia.grammar._semantics_boxes import Scope, Sentence, as_token, has_child, tokens_of
from kejia.grammar._semantics_nouns import NP_RULES, NounPhrases
from kejia.grammar.drs import Atom, Box, Happening, Implication, Negation, Task
from kejia.grammar.lexicon import Sense, Verb


class Clauses(NounPhrases):
    """Builds statements, conditionals and norms clause by clause."""

    # --- sentences ----------------------------------------------------------------------
    def statement(self, node: Tree) -> Sentence:
        """A clause claimed true; a norm (``Nothing may fall.``) is a rule at every time."""
        clause = node.children[0]
        if clause.data == "norm":
            self.norm(clause)
            return "conditional", "rule", None
        if clause.data == "stopping":
            raise self.fail(clause, "stopped_by_action")
        if clause.data == "starting":
            raise self.fail(clause, "started_by_action")
        self.clause(clause, claim=True)
        return "assertion", "existence" if clause.data == "existential" else "state", None

    def rule_after(self, node: Tree) -> Sentence:
        """``<clause> if <condition>``: an implication."""
        main, condition = node.children
        self.conditional(main, condition, ("main", "condition"))
        return "conditional", self.rule_kind(), None

    def rule_before(self, node: Tree) -> Sentence:
        """``If <condition>, then <clause>``: an implication."""
        condition, main = node.children
        self.conditional(main, condition, ("condition", "main"))
        return "conditional", self.rule_kind(), None

    def rule_kind(self) -> str:
        """``action`` when the if-clause names an action ("if you press …"), else ``rule``."""
        implication = next(c for c in reversed(self.scope.conditions)
                           if isinstance(c, Implication))
        acted = any(isinstance(c, Task) for c in implication.antecedent.conditions)
        return "action" if acted else "rule"

    def conditional(self, main: Tree, condition: Tree, order: tuple[str, str]) -> None:
        """Build a rule as an implication from its if-clauses to its main clause.

        The parts are built in the order said, so a pronoun refers back across them.
        """
        built: dict[str, Scope] = {}
        for part in order:
            with self.sub_box(negated=False) as scope:
                if part == "main":
                    self.clause(main, claim=True)
                else:
                    for clause in condition.children:
                        self.clause(clause, claim=False)
            built[part] = scope
        # DRT: the referents of a conditional, and what restricts them, live in the
        # antecedent; the consequent keeps only what the rule concludes.
        referents = built["condition"].referents + built["main"].referents
        concluding = built["main"].conditions
        restrictions = [c for c in concluding if isinstance(c, Atom) and not c.claim]
        concluded = [c for c in concluding if not (isinstance(c, Atom) and not c.claim)]
        antecedent = Box(tuple(referents), tuple(restrictions + built["condition"].conditions))
        self.add(Implication(antecedent, Box((), tuple(concluded))))

    def norm(self, node: Tree) -> None:
        """``Nothing may fall.`` / ``The can may not fall.``: it must never happen.

        Built as a conditional with an empty if-clause whose conclusion is negated, so
        the causal module's negative rule makes it a constraint over every time.
        """
        subject, *rest = node.children
        negated = has_child(rest, "negation")
        verb_token = as_token(rest[-1])
        verb = self.lexicon.verbs[verb_token.value]
        index, sense = _state_sense(verb)
        if sense is None:
            raise self.fail(verb_token, "task_not_happening", verb=verb.lemma)
        negative = self.negative_np(subject, negated)
        if negative == negated:
            raise self.fail(node, "may_only_negative")
        self.clause_start = len(self.order)
        with self.sub_box(negated=False) as scope:
            mention = self.noun_phrase(subject, core=True)
        restrictions = [c for c in scope.conditions if isinstance(c, Atom)]
        happenings = tuple(Happening(verb.lemma, index, n, sense.source) for n in mention.names)
        never = Negation(Box((), happenings))
        self.add(Implication(Box(tuple(scope.referents), tuple(restrictions)), Box((), (never,))))

    # --- clauses ------------------------------------------------------------------------
    def clause(self, node: Tree, claim: bool) -> None:
        """Build a clause by the method named as its rule; referents from here on are its own.

        `claim`: what the clause says is asserted (not just a restriction, as in an if-part).
        """
        if node.data == "norm":  # "X if nothing may fall": a norm is not for every time then
            raise self.fail(node, "norm_with_if")
        self.clause_start = len(self.order)
        getattr(self, node.data)(node, claim)

    def copular(self, node: Tree, claim: bool) -> None:
        """Build ``X is …``; negated, or with ``nothing`` as subject, in a negated box."""
        subject, *rest = node.children
        negated = has_child(rest, "negation")
        predicate = rest[-1]
        if self.negative_np(subject, negated):  # "nobody is near it": there is nobody near it
            # As for "there is nothing on …": the landmark belongs outside the negation
            # ("nothing is on the other end OF THE BOARD": the end is there).
            landmark = self.pp(predicate.children[0]) if predicate.data == "pred_pp" else None
            with self.negation(True):
                mention = self.noun_phrase(subject, core=True)
                if landmark is not None:
                    self.relate(landmark[0], mention.names, landmark[1], claim)
                else:
                    getattr(self, predicate.data)(predicate, mention.names, claim)
            return
        mention = self.noun_phrase(subject, core=True)
        with self.negation(negated):
            getattr(self, predicate.data)(predicate, mention.names, claim)

    def pred_pp(self, node: Tree, subjects: list[str], claim: bool) -> None:
        """``X is on the table``: a place."""
        prep, landmark = self.pp(node.children[0])
        self.relate(prep, subjects, landmark, claim)

    def pred_adj(self, node: Tree, subjects: list[str], claim: bool) -> None:
        """``X is red``, ``X is open``: adjectives."""
        for token in tokens_of(node.children):
            self.adjective_claim(token, subjects, claim)

    def pred_np(self, node: Tree, subjects: list[str], claim: bool) -> None:
        """``X is a (red) person``: a sort, maybe with adjectives."""
        words = [child for child in node.children if isinstance(child, Token)]
        *adjectives, head = words
        noun = self.lexicon.noun(head.value.lower())
        if noun is None or noun.sort is None:
            raise self.fail(head, "not_a_sort", word=head.value)
        for subject in subjects:
            self.add(Atom("noun", noun.word, (subject,), noun.source, claim))
        for token in adjectives:
            self.adjective_claim(token, subjects, claim)

    def adjective_claim(self, token: Token, subjects: list[str], claim: bool) -> None:
        """Claim an adjective of each subject; an error if the word is no adjective."""
        word = token.value.lower()
        adjective = self.lexicon.adjectives.get(word)
        if adjective is None:
            if self.lexicon.noun(word):
                raise self.fail(token, "noun_as_adjective", word=token.value, noun=word)
            raise self.fail(token, "not_adjective_here", word=token.value)
        for subject in subjects:
            self.add(Atom("adjective", word, (subject,), adjective.source, claim,
                          "fluent" if adjective.fluent else ""))

    def existential(self, node: Tree, claim: bool) -> None:
        """Build ``there is … <place>``; a negated one goes in a negated box."""
        rest = list(node.children)
        negated = has_child(rest, "negation")
        noun_phrase = next(c for c in rest if isinstance(c, Tree) and c.data in NP_RULES)
        pps = [c for c in rest if isinstance(c, Tree) and c.data == "pp"]
        if not pps:
            raise self.fail(node, "there_is_no_place")
        # Landmarks belong outside the negation: "nothing on the other end OF THE BOARD".
        landmarks = [self.pp(pp) for pp in pps]
        negative = self.negative_np(noun_phrase, negated)  # may refuse "not … nothing"
        with self.negation(negated or negative):
            mention = self.noun_phrase(noun_phrase, core=True)
            for prep, targets in landmarks:
                self.relate(prep, mention.names, targets, claim)
        if not (negated or mention.negative) and not mention.definite:
            self.new.extend(mention.names)  # "there is a can …" introduces a new can

    def happening(self, node: Tree, claim: bool, negated: bool | None = None) -> None:
        """Build ``X will (not) <verb>`` with the verb's state sense."""
        subject, *rest = node.children
        negated = has_child(rest, "negation") if negated is None else negated
        verb_token = as_token(rest[-1])
        if self.negative_np(subject, negated):
            raise self.fail(subject, "nothing_happens")
        mention = self.noun_phrase(subject, core=True)
        verb = self.lexicon.verbs[verb_token.value]
        index, sense = _state_sense(verb)
        if sense is None:
            raise self.fail(verb_token, "task_not_happening_rule", verb=verb.lemma)
        with self.negation(negated):
            for name in mention.names:
                self.add(Happening(verb.lemma, index, name, sense.source))

    def happening_not(self, node: Tree, claim: bool) -> None:
        """Build ``X does not <verb>``, a negated happening."""
        self.happening(node, claim, negated=True)


def _state_sense(verb: Verb) -> tuple[int, Sense | None]:
    for index, sense in enumerate(verb.senses):
        if sense.state:
            return index, sense
    return -1, None
