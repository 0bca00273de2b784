"""Action descriptions: what an action does, what ends a state, when an action may be done.

The sentences of an appliance manual (issue 12), one method per rule alias of
``lsnl.lark``: the clause ``doing`` ("you press the start button", in an if-clause),
``stopping`` ("the microwave will stop heating", "… stops heating when you press …") and
``starting`` ("the microwave starts heating when you press …"); the sentences ``stops``
("Pressing the pause button stops the heating."), ``starts`` ("Pressing the start button
starts the heating."), ``precondition`` ("You can open the door of the microwave only if
the microwave is not heating [and the door is not locked].") and ``becomes`` ("Food in
the microwave becomes hot while the microwave is heating."); a prohibition with
``while`` ("Do not open the microwave while it is heating.") is a precondition too, and
a command with a purpose ("Press the pause button to stop heating.") an effect or an
end; ``Make the milk hot.`` is the task whose goal is that state (``made``).

An action in an if-clause is a task condition (the DRS's Task) in the antecedent; the
sentence's kind says which transformation rules of ``rules/transform/actions.yaml``
handle it: ``action`` (an effect, or with a negated conclusion a state ended),
``precondition`` (the action is forbidden in that state) and ``change`` (a state that
starts to hold after a step in which the if-clause held).
"""

from __future__ import annotations

from collections.abc import Sequence

from lark import Token, Tree

from kejia.grammar._semantics_boxes import Scope, Sentence, as_token, has_child, tokens_of
from kejia.grammar._semantics_clauses import Clauses
from kejia.grammar._semantics_nouns import NP_RULES
from kejia.grammar._semantics_tasks import Tasks
from kejia.grammar.drs import Atom, Box, Happening, Implication, Negation, Task
from kejia.grammar.lexicon import Sense, Verb


class Actions(Clauses, Tasks):
    """Builds the sentences that describe actions (an appliance's manual)."""

    stopped_at: Tree | None = None  # the "… will stop heating" clause of the sentence
    started_at: Tree | None = None  # the "… starts heating" clause of the sentence

    # --- clauses ------------------------------------------------------------------------
    def doing(self, node: Tree, claim: bool) -> None:
        """``you press the start button``: an action, in an if-clause only."""
        if claim:
            raise self.fail(node, "action_claimed")
        verb = as_token(node.children[0])
        self.action(verb, list(node.children[1:]))

    def action(self, verb: Token, phrases: Sequence[Tree | Token]) -> None:
        """A task condition for the action `verb` with its noun phrases."""
        sense = self.lexicon.verbs[verb.value].senses
        if not any(s.action for s in sense):
            raise self.fail(verb, "no_action", verb=verb.value)
        self.command(Tree("command", [verb, *phrases]), [])

    def stopping(self, node: Tree, claim: bool) -> None:
        """``the microwave will stop heating``: the state ends (a negated happening)."""
        subject, word = node.children
        self.stopped_at = node  # rule_kind checks that the if-clause names an action
        verb, index, sense = self.state_of_gerund(as_token(word))
        mention = self.noun_phrase(subject, core=True)
        with self.negation(True):
            for name in mention.names:
                self.add(Happening(verb.lemma, index, name, sense.source))

    def starting(self, node: Tree, claim: bool) -> None:
        """``the microwave starts heating`` (when you press …): the state begins."""
        subject, word = node.children
        self.started_at = node  # rule_kind checks that the if-clause names an action
        verb, index, sense = self.state_of_gerund(as_token(word), "starts")
        mention = self.noun_phrase(subject, core=True)
        for name in mention.names:
            self.add(Happening(verb.lemma, index, name, sense.source))

    # --- sentences ----------------------------------------------------------------------
    def stops(self, node: Tree) -> Sentence:
        """``Pressing the pause button stops the heating.``: an action ends a state."""
        gerund, phrase, *rest = node.children
        gerund = as_token(gerund)
        if not gerund.value.lower().endswith("ing"):
            raise self.fail(gerund, "stops_not_gerund", word=gerund.value)
        word = as_token(rest[-1])
        with self.sub_box(negated=False) as condition:
            self.clause_start = len(self.order)
            self.action(gerund, [phrase])
        verb, index, sense = self.state_of_gerund(word)
        with self.sub_box(negated=False) as main:
            # what is heating: anything that is ("the heating" names no one thing)
            subject = self.new_referent(f"the {word.value}", None)
            with self.negation(True):
                self.add(Happening(verb.lemma, index, subject, sense.source))
        self.implication(condition, main)
        return "conditional", "action", None

    def precondition(self, node: Tree) -> Sentence:
        """A precondition: ``You can open the door … only if it is not heating``.

        Read as its contrapositive: the action is forbidden when the if-clause fails, so
        the if-clause is built with its 'not' taken away (or added).
        """
        modal, verb, phrase, *clauses = node.children
        if as_token(modal).value.lower() != "can":
            raise self.fail(modal, "only_if_modal", modal=str(modal))
        parts: list[int] = []  # where each state's conditions begin
        with self.sub_box(negated=False) as condition:
            self.clause_start = len(self.order)
            self.action(as_token(verb), [phrase])
            for clause in clauses:
                parts.append(len(condition.conditions))
                self.clause(_flipped(self, clause), claim=False)
        with self.sub_box(negated=False) as main:
            pass
        if len(clauses) == 1:
            self.implication(condition, main)
            return "conditional", "precondition", None
        # "only if A and B": forbidden when A fails, and when B fails; one rule each, with
        # the action and what names the things (the door, the microwave) in every one
        conditions = condition.conditions
        common = conditions[:parts[0]]
        spans = list(zip(parts, [*parts[1:], len(conditions)], strict=True))
        naming = [c for c in conditions[parts[0]:] if _static(c)]
        for start, end in spans:
            own = [c for c in conditions[start:end] if not _static(c)]
            used = {a for c in common + own for a in _arguments(c)}
            kept = [c for c in naming if set(_arguments(c)) <= used]
            self.add(Implication(Box(tuple(condition.referents), tuple(common + kept + own)),
                                 Box((), ())))
        return "conditional", "precondition", None

    def commands(self, node: Tree) -> Sentence:
        """Commands; one prohibition with ``while`` is a precondition (below)."""
        commands = [c for c in node.children if c.data == "command"]
        timed = [c for c in commands if has_child(c.children, "while")]
        if timed and len(node.children) > 1:
            raise self.fail(timed[0], "while_alone")
        if timed:
            return self.prohibition_while(timed[0])
        purposed = [c for c in commands if _purpose(c) is not None]
        if purposed and len(node.children) > 1:
            raise self.fail(purposed[0], "purpose_alone")
        if purposed:
            return self.purpose(purposed[0])
        return super().commands(node)

    def purpose(self, node: Tree) -> Sentence:
        """``Press the start button to start heating.``: what an action starts or stops.

        "to stop heating" ends the heating of whatever heats, as "Pressing the pause
        button stops the heating." does; "to start heating" starts the heating of the
        thing the button is a part of (the noun's ``of:`` in the lexicon: a start button
        is a control of its appliance, control_of(Button,Appliance)).
        """
        which, word = _purpose(node) or ("", node)
        word = as_token(word)
        if has_child(node.children, "prohibition"):
            raise self.fail(node, "purpose_prohibited")
        verb = next(c for c in tokens_of(node.children, strict=False) if c.type == "VERB")
        phrases = [c for c in node.children[:-1] if isinstance(c, Tree) and c.data in NP_RULES]
        if len(phrases) != 1 or len(node.children) != len(phrases) + 2:
            raise self.fail(node, "purpose_one_action")
        with self.sub_box(negated=False) as condition:
            self.clause_start = len(self.order)
            self.action(verb, phrases)
        state, index, sense = self.state_of_gerund(word, f"{which}s")
        task = next(c for c in condition.conditions if isinstance(c, Task))
        button = task.role("theme")[0] if task.role("theme") else ""
        with self.sub_box(negated=False) as main:
            if which == "stop":  # whatever is heating stops (as "… stops the heating")
                subject = self.new_referent(f"the {word.value}", None)
                with self.negation(True):
                    self.add(Happening(state.lemma, index, subject, sense.source))
            else:
                subject = self.started_by(button, word, "starter_unsaid_purpose")
                self.add(Happening(state.lemma, index, subject, sense.source))
        self.implication(condition, main)
        return "conditional", "action", None

    def started_by(self, button: str, word: Token, unsaid: str) -> str:
        """A referent for what `button` is a part of: what starts heating when it is pressed.

        The noun's ``of:`` in the lexicon names the relation (start button: control_of):
        "Press the start button to start heating" heats the appliance the button is on.
        `unsaid`: the message's key when the noun has none (how the sentence said it).
        """
        noun = self.lexicon.noun(self.infos[button].head or "") if button else None
        if noun is None or not noun.of:
            raise self.fail(word, unsaid, word=word.value)
        subject = self.new_referent(f"what the {noun.word} is of", None)
        self.add(Atom("of", noun.word, (button, subject), noun.source))
        return subject

    def starts(self, node: Tree) -> Sentence:
        """``Pressing the start button starts the heating.``: the button's appliance heats."""
        gerund, phrase, *rest = node.children
        gerund = as_token(gerund)
        if not gerund.value.lower().endswith("ing"):
            raise self.fail(gerund, "starts_not_gerund", word=gerund.value)
        word = as_token(rest[-1])
        with self.sub_box(negated=False) as condition:
            self.clause_start = len(self.order)
            self.action(gerund, [phrase])
        state, index, sense = self.state_of_gerund(word, "starts")
        task = next(c for c in condition.conditions if isinstance(c, Task))
        button = task.role("theme")[0] if task.role("theme") else ""
        with self.sub_box(negated=False) as main:
            subject = self.started_by(button, word, "starter_unsaid_starts")
            self.add(Happening(state.lemma, index, subject, sense.source))
        self.implication(condition, main)
        return "conditional", "action", None

    def prohibition_while(self, node: Tree) -> Sentence:
        """``Do not open the microwave while it is heating.``: forbidden in that state."""
        while_ = next(c for c in node.children if isinstance(c, Tree) and c.data == "while")
        if not has_child(node.children, "prohibition"):
            raise self.fail(while_, "while_without_prohibition")
        verb = next(c for c in tokens_of(node.children, strict=False) if c.type == "VERB")
        phrases = [c for c in node.children if isinstance(c, Tree) and c.data in NP_RULES]
        with self.sub_box(negated=False) as condition:
            self.clause_start = len(self.order)
            self.action(verb, phrases)
            self.clause(while_.children[0], claim=False)
        with self.sub_box(negated=False) as main:
            pass
        self.implication(condition, main)
        return "conditional", "precondition", None

    def becomes(self, node: Tree) -> Sentence:
        """A state over time: ``Food in the microwave becomes hot while …``.

        The state holds after a step in which the subject was there and the while-clause
        held: the conditions are of the step before.
        """
        subject, *rest = node.children
        clause = rest[-1]
        pps = [c for c in rest if isinstance(c, Tree) and c.data == "pp"]
        adjectives = [t for t in tokens_of(rest[:-1], strict=False)]
        with self.sub_box(negated=False) as condition:
            self.clause_start = len(self.order)
            mention = self.noun_phrase(subject, core=True)
            for pp in pps:
                prep, landmark = self.pp(pp)
                self.relate(prep, mention.names, landmark, False)
            self.clause(clause, claim=False)
        with self.sub_box(negated=False) as main:
            for token in adjectives:
                adjective = self.lexicon.adjectives.get(token.value.lower())
                if adjective is None or not adjective.fluent:
                    raise self.fail(token, "not_a_fluent", word=token.value)
                self.adjective_claim(token, mention.names, True)
        self.implication(condition, main)
        return "conditional", "change", None

    def procedure(self, node: Tree) -> Sentence:
        """A procedure: ``To heat food, open the door …, … and press the start button.``.

        The task named after 'to' (a verb whose goal says what it achieves, as "heat":
        hot(Theme)) is the antecedent; its steps, each a primitive action of the robot
        on the things named, the consequent in the order said. A step that is not one
        is refused with its word and its position.
        """
        to, verb, phrase, steps = node.children
        if as_token(to).value.lower() != "to":
            raise self.fail(to, "procedure_not_to", to=str(to), verb=str(verb))
        verb = as_token(verb)
        with self.sub_box(negated=False) as condition:
            self.clause_start = len(self.order)
            self.command(Tree("command", [verb, phrase]), [])
        task = next(c for c in condition.conditions if isinstance(c, Task))
        if self.lexicon.verbs[task.verb].senses[task.sense].action:
            raise self.fail(verb, "procedure_of_action", verb=verb.value)
        with self.sub_box(negated=False) as main:
            for number, step in enumerate(steps.children, 1):
                if not isinstance(step, Tree) or step.data != "command":
                    raise self.fail(step, "step_not_action", number=number)
                first = next(c for c in tokens_of(step.children, strict=False)
                             if c.type == "VERB")
                if has_child(step.children, "prohibition") or has_child(step.children,
                                                                        "while"):
                    raise self.fail(first, "step_forbids", number=number)
                before = len(self.scope.conditions)
                self.command(step, [])
                done = [c for c in self.scope.conditions[before:] if isinstance(c, Task)]
                sense = self.lexicon.verbs[done[-1].verb].senses[done[-1].sense]
                if not sense.action:
                    raise self.fail(first, "step_not_known", number=number, verb=first.value)
        self.implication(condition, main)
        return "conditional", "procedure", None

    def command(self, node: Tree, coordinated: list[Tree]) -> None:
        """A task; ``Make the milk hot.`` is the task whose goal is that state (below)."""
        verb_token = next(c for c in tokens_of(node.children, strict=False) if c.type == "VERB")
        senses = self.lexicon.verbs[verb_token.value].senses
        if any(s.result for s in senses):
            node = self.made(node, verb_token, coordinated)
        super().command(node, coordinated)

    def made(self, node: Tree, verb: Token, coordinated: list[Tree]) -> Tree:
        """``Make the milk hot.`` → the command ``heat the milk`` (heat: goal hot(Theme)).

        The adjective after the thing names the state wanted; the task is the verb of the
        lexicon whose one goal is that state of its theme, so what was taught for it (a
        procedure, the rules that make things hot) applies.
        """
        phrases = [c for c in node.children if isinstance(c, Tree) and c.data in NP_RULES]
        others = [c for c in node.children if isinstance(c, Tree)
                  and c.data not in NP_RULES and c.data not in ("polite", "prohibition")]
        if coordinated or len(phrases) != 1 or others:
            raise self.fail(verb, "make_one_thing", verb=verb.value)
        phrase = phrases[0]
        words = [c for c in phrase.children if isinstance(c, Token)]
        last = words[-1] if words else None
        adjective = self.lexicon.adjectives.get(last.value.lower()) if last is not None else None
        if last is None or adjective is None or len(words) < 2 \
                or self.lexicon.noun(last.value.lower()) is not None:
            raise self.fail(phrase, "make_needs_state", verb=verb.value)
        if not adjective.fluent:
            raise self.fail(last, "make_not_fluent", word=last.value)
        wanted = (f"{adjective.predicate}(Theme)",)
        found = next(((lemma, index) for lemma, other in self.lexicon.verbs.items()
                      for index, sense in enumerate(other.senses)
                      if sense.goals == wanted and [s.role for s in sense.frame] == ["theme"]),
                     None)
        if found is None:
            raise self.fail(last, "make_no_task", word=last.value, goal=wanted[0])
        lemma, _ = found
        kept = [c for c in phrase.children if c is not last]
        children = [Token.new_borrow_pos("VERB", lemma, verb) if c is verb else
                    Tree(phrase.data, kept, phrase.meta) if c is phrase else c
                    for c in node.children]
        return Tree(node.data, children, node.meta)

    # --- parts --------------------------------------------------------------------------
    def rule_kind(self) -> str:
        """As a conditional's, and only an action ends a state ("… will stop heating")."""
        kind = super().rule_kind()
        if self.stopped_at is not None and kind != "action":
            raise self.fail(self.stopped_at, "stopped_by_action")
        if self.started_at is not None and kind != "action":
            raise self.fail(self.started_at, "started_by_action")
        return kind

    def state_of_gerund(self, word: Token, what: str = "stops") -> tuple[Verb, int, Sense]:
        """``heating`` → the verb heat and its state sense (heating(Subject))."""
        text = word.value.lower()
        stem = text[:-3] if text.endswith("ing") else ""
        for lemma in (stem, stem + "e", stem[:-1] if stem[-2:-1] == stem[-1:] else ""):
            verb = self.lexicon.verbs.get(lemma)
            if lemma and verb is not None:
                for index, sense in enumerate(verb.senses):
                    if sense.state:
                        return verb, index, sense
        raise self.fail(word, f"gerund_no_state_{what}", word=word.value)

    def implication(self, condition: Scope, main: Scope) -> None:
        """The rule: referents and restrictions in the antecedent (as conditionals do)."""
        referents = condition.referents + main.referents
        restrictions = [c for c in main.conditions if isinstance(c, Atom) and not c.claim]
        concluded = [c for c in main.conditions if not (isinstance(c, Atom) and not c.claim)]
        antecedent = Box(tuple(referents), tuple(restrictions + condition.conditions))
        self.add(Implication(antecedent, Box((), tuple(concluded))))


def _purpose(command: Tree) -> tuple[str, Token] | None:
    """("stop", heating) for "… to stop heating", ("start", heating) for "… to start heating".

    'stop' is a keyword (the grammar's ``purpose``); 'start' is a noun's word too ("the
    start button"), so "to start heating" parses as a place, read here.
    """
    last = command.children[-1] if command.children else None
    if isinstance(last, Tree) and last.data == "purpose":
        return "stop", as_token(last.children[-1])
    if not (isinstance(last, Tree) and last.data == "pp"):
        return None
    prep, phrase = last.children
    words = list(tokens_of(phrase.children, strict=False)) if isinstance(phrase, Tree) else []
    if as_token(prep).value.lower() == "to" and isinstance(phrase, Tree) \
            and phrase.data == "bare" and len(words) == 2 \
            and words[0].value.lower() == "start" and words[1].value.lower().endswith("ing"):
        return "start", words[1]
    return None


def _static(condition: object) -> bool:
    """Whether a condition names what a thing is (a sort, a part), not a state at a time."""
    return isinstance(condition, Atom) and not condition.claim and condition.kind != "relation" \
        and not (condition.kind == "adjective" and condition.extra == "fluent")


def _arguments(condition: object) -> tuple[str, ...]:
    """The referents a condition is about."""
    if isinstance(condition, Atom):
        return condition.args
    if isinstance(condition, Happening):
        return (condition.subject,)
    if isinstance(condition, Task):
        return tuple(r for _, refs in condition.roles for r in refs)
    if isinstance(condition, Negation):
        return tuple(a for c in condition.box.conditions for a in _arguments(c))
    return ()


def _flipped(builder: Actions, clause: Tree) -> Tree:
    """The clause with its 'not' taken away, or given one: "only if X is not heating"."""
    if clause.data not in ("copular", "happening"):
        raise builder.fail(clause, "only_if_one_state")
    children = list(clause.children)
    if has_child(children, "negation"):
        return Tree(clause.data, [c for c in children
                                  if not (isinstance(c, Tree) and c.data == "negation")],
                    clause.meta)
    return Tree(clause.data, [children[0], Tree("negation", []), *children[1:]], clause.meta)


__all__ = ["Actions"]
