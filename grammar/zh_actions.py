"""The Chinese manual's sentences as the trees of their English ones (issue 12, in Chinese).

``lsnl_zh.lark``'s section "actions and manuals" parses what an appliance's manual says;
``ZhActions`` (a part of ``zh_semantics.ToEnglish``) turns each of its rules into the
tree ``lsnl.lark`` gives the English sentence, so ``_semantics_actions`` builds the same
DRS and ``rules/transform/actions.yaml`` / ``procedures.yaml`` give the same ASP:

- 微波炉在加热 / 微波炉加热（的时候）/ 微波炉不在加热 → the microwave is (not) heating
  (the verb's state in the lexicon: heat → heating(Subject));
- 微波炉就会停止加热 / 开始加热 → the microwave will stop / starts heating;
- 按暂停键会停止加热。 → Pressing the pause button stops the heating. (开始: starts);
- 只有 A（并且 B）的时候，你才能 V X。 → You can V X only if A (and B).
- A 的时候不要 V 它。 → Do not V X while it is …  (X, the subject of A, is what 它 names);
- A 的时候，X 里的 Y 会变 ADJ。 → Y in X becomes ADJ while A.
- 要/为了 V X，步骤，…，然后 步骤。 → To V X, step, … and step. (V X 的步骤：…, V 步骤：… with
  the thing the steps put somewhere, 如何 V X：… the same);
- 按开始键，微波炉就会加热 → If you press the start button, the microwave will heat. (一按…就…,
  …后; A 的时候按…，… → If you press … when A, …);
- 时, 过程中 say 的时候 (当 may open the clause); 请勿, 切勿 say 不要; 将 says 把.
- 把食物放进微波炉 → put the food in the microwave; 使牛奶变热 → Make the milk hot.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from lark import Token, Tree

import kejia.grammar.zh_semantics as zs
from kejia.grammar.messages import said_in
from kejia.grammar.zh_converter import ZhConverter

if TYPE_CHECKING:

    Node = Tree | Token


class ZhActions(ZhConverter):
    """The conversions of the section "actions and manuals" (mixed into ToEnglish)."""

    # --- clauses ------------------------------------------------------------------------
    def c_progressive(self, node: Tree, children: list[Node], negated: bool = False) -> Tree:
        """微波炉在加热 → The microwave is heating. (微波炉加热的时候: while it is heating)."""
        subject, verb = zs._t(children[0]), zs._k(children[-1])
        negation = [zs._tree("negation", [], verb)] if negated else []
        return zs._tree("copular", [self.np(subject), *negation,
                                    zs._tree("pred_adj", [self.state_word(verb)], verb)], node)

    def c_progressive_not(self, node: Tree, children: list[Node]) -> Tree:
        """微波炉不在加热 / 没有在加热 → The microwave is not heating."""
        return self.c_progressive(node, children, negated=True)

    def c_stopping(self, node: Tree, children: list[Node]) -> Tree:
        """微波炉就会停止加热 → the microwave will stop heating."""
        subject, verb = zs._t(children[0]), zs._k(children[-1])
        return zs._tree("stopping", [self.np(subject), self.state_word(verb)], node)

    def c_starting(self, node: Tree, children: list[Node]) -> Tree:
        """微波炉会开始加热 → the microwave starts heating."""
        subject, verb = zs._t(children[0]), zs._k(children[-1])
        return zs._tree("starting", [self.np(subject), self.state_word(verb)], node)

    # --- sentences ----------------------------------------------------------------------
    def zh_stops(self, node: Tree, rule: str = "stops") -> Tree:
        """按暂停键会停止加热 → Pressing the pause button stops the heating."""
        action, thing, state = node.children
        action = zs._k(action)
        return zs._tree(rule, [self.gerund(action), self.np(zs._t(thing)),
                               _determiner("the", zs._k(state)), self.state_word(zs._k(state))],
                        node)

    def zh_starts(self, node: Tree) -> Tree:
        """按开始键会开始加热 → Pressing the start button starts the heating."""
        return self.zh_stops(node, "starts")

    def zh_precondition(self, node: Tree) -> Tree:
        """只有 A（并且 B）的时候，你才能 V X → You can V X only if A (and B)."""
        *clauses, verb, thing = node.children
        verb = zs._k(verb)
        can = zs._borrow("WORD", "can", verb)
        return zs._tree("precondition", [can, self.verb(verb), self.np(zs._t(thing)),
                                         *(self.clause(zs._t(c)) for c in clauses)], node)

    def zh_while(self, node: Tree) -> Tree:
        """微波炉加热的时候不要打开它 → Do not open the microwave while it is heating.

        Chinese names the thing in the while-clause and refers back to it in the command
        (它); English the other way round: the two noun phrases change places, so the
        referent is introduced where the English sentence introduces it.
        """
        clause, prohibition, verb, thing = node.children
        state = self.clause(zs._t(clause))
        subject, obj = zs._t(state.children[0]), self.np(zs._t(thing))
        if obj.data == "pronoun" and subject.data != "pronoun":
            pronoun = zs._k(obj.children[0])
            obj, subject = subject, zs._tree("pronoun", [pronoun], pronoun)
        state = zs._tree(state.data, [subject, *state.children[1:]], state.meta)
        command = zs._tree("command", [zs._tree("prohibition", [], zs._t(prohibition)),
                                       self.verb(zs._k(verb)), obj,
                                       zs._tree("while", [state], zs._t(clause))], node)
        return zs._tree("commands", [command], node)

    def zh_becomes(self, node: Tree) -> Tree:
        """微波炉加热的时候，微波炉里的食物会变热 → Food in the microwave becomes hot while …."""
        clause, place, loc, *rest = node.children
        *modifiers, head, adjective = rest
        words = [self.word(zs._k(zs._t(m).children[0])) for m in modifiers]
        subject = zs._tree("bare", [*words, self.word(zs._k(head))], zs._k(head))
        pp = zs._tree("pp", [self.word(zs._k(loc), "PREP"), self.np(zs._t(place))],
                      zs._t(place))
        return zs._tree("becomes", [subject, pp, self.word(zs._k(adjective)),
                                    self.clause(zs._t(clause))], node)

    def zh_procedure(self, node: Tree) -> Tree:
        """要加热食物，打开…，…，然后按开始键 → To heat food, open …, … and press …."""
        verb, thing, steps = node.children
        verb = zs._k(verb)
        phrase = zs._t(thing)
        task = self.np(phrase)
        if phrase.data == "np" and len(phrase.children) == 1:  # 食物: a kind, 'food'
            task = zs._tree("bare", [self.word(zs._k(phrase.children[0]))], phrase)
        return zs._tree("procedure", [zs._borrow("PREP", "to", node), self.verb(verb), task,
                                      self.commands(zs._t(steps))], node)

    def zh_steps(self, node: Tree) -> Tree:
        """加热（食物的）步骤：打开…，…，然后按开始键 → To heat food, open …, … and press ….

        A heading that names the steps of a task (步骤, 方法) says the verb and, when it
        has one, the thing; without one (加热步骤：) the thing is the one the steps put
        somewhere (把食物放进微波炉: the food), what the task is done to.
        """
        verb, *thing, steps = node.children
        if not thing:
            thing = [self.steps_thing(zs._k(verb), zs._t(steps))]
        return self.zh_procedure(zs._tree(node.data, [verb, *thing, steps], node))

    def steps_thing(self, verb: Token, steps: Tree) -> Tree:
        """The thing a procedure's steps put somewhere (把食物放进微波炉 → 食物)."""
        for command in steps.children:
            for task in zs._t(command).children:
                task = zs._t(task)
                if task.data in ("ba_into", "ba_task") and len(task.children) > 2:
                    thing: Tree = zs._t(task.children[0])
                    return thing
        raise self.fail(verb, *said_in(self.text, "zh_steps_no_thing", verb=verb.value))

    def zh_effect(self, node: Tree) -> Tree:
        """按开始键，微波炉就会加热 → If you press the start button, the microwave will heat.

        一按…，…就… (as soon as you press …) says the same rule.
        """
        *soon, command, consequent = node.children
        if soon and zs._k(soon[0]).value != "一":
            raise self.fail(soon[0], *said_in(self.text, "zh_before_action",
                                              word=zs._k(soon[0]).value))
        return self.effect(node, [], zs._t(command), zs._t(consequent))

    def zh_effect_when(self, node: Tree) -> Tree:
        """门关着的时候按开始键，微波炉就会加热 → If you press … when the door is closed, …."""
        state, command, consequent = (zs._t(c) for c in node.children)
        return self.effect(node, [state], command, consequent)

    def effect(self, node: Tree, states: list[Tree], command: Tree, consequent: Tree) -> Tree:
        """The rule of an action said as a command (按开始键) and what then comes about."""
        task = zs._t(command.children[-1])
        if len(command.children) != 1 or task.data != "verb_task" or len(task.children) != 2 \
                or zs._t(task.children[1]).data in ("place_at", "place_to"):
            raise self.fail(command, *said_in(self.text, "zh_effect_one_action"))
        if consequent.data not in ("happening", "happening_not", "stopping", "starting"):
            raise self.fail(consequent, *said_in(self.text, "zh_effect_what_comes"))
        verb, thing = task.children
        doing = zs._tree("doing", [self.verb(zs._k(verb)), self.np(zs._t(thing))], command)
        condition = [*(self.clause(s) for s in states), doing]
        return zs._tree("rule_before", [zs._tree("condition", condition, zs._span(
            [*states, command])), self.clause(consequent)], node)

    # --- tasks --------------------------------------------------------------------------
    def t_ba_into(self, node: Tree) -> list[Node]:
        """把食物放进微波炉 → put the food in the microwave (放进: put, object 'in')."""
        thing, verb, landmark, *loc = node.children
        verb = zs._k(verb)
        prep = self.entry(verb).object_prep
        if loc:
            prep_token = self.word(zs._k(loc[0]), "PREP")
        elif prep is not None:
            prep_token = zs._borrow("PREP", prep, zs._t(landmark))
        else:
            raise self.fail(verb, *said_in(self.text, "zh_ba_where_unsaid", verb=verb.value))
        return [self.verb(verb), self.np(zs._t(thing)),
                zs._tree("pp", [prep_token, self.np(zs._t(landmark))], zs._t(landmark))]

    def t_make_task(self, node: Tree) -> list[Node]:
        """使牛奶变热 → Make the milk hot (the task whose goal is that state)."""
        cause, thing, adjective = node.children
        cause = zs._k(cause)
        phrase = self.np(zs._t(thing))
        kept = zs._tree(phrase.data, [*phrase.children, self.word(zs._k(adjective))], phrase)
        return [self.grammar_verb(str(cause.value), cause), kept]

    def given_back(self, verb: Token, rest: list[Node]) -> bool:
        """Whether a task is V 给 X with no thing (拿给我): 给 right after the verb."""
        if len(rest) != 1 or not isinstance(rest[0], Tree) or rest[0].data in (
                "place_at", "place_to"):
            return False
        between = self.text[verb.end_pos or 0:rest[0].meta.start_pos]
        return "".join(between.split()) == "给"

    def t_given_back(self, verb: Token, recipient: Tree) -> list[Node]:
        """把牛奶加热，然后拿给我 → …, then bring it to me: the thing dropped is 它 (it).

        Chinese leaves out the thing an earlier task named; English says 'it', which the
        English semantics resolves to the thing named before (or refuses when none was).
        """
        it = zs._tree("pronoun", [zs._borrow("PRONOUN", "it", verb)], verb)
        to = zs._borrow("PREP", "to", recipient)
        return [self.verb(verb), it, zs._tree("pp", [to, self.np(recipient)], recipient)]

    # --- words --------------------------------------------------------------------------
    def state_word(self, verb: Token) -> Token:
        """加热 → 'heating': the English word of the state the verb's lexicon entry names."""
        state = self.states().get(self.entry(verb).english)
        if state is None:
            raise self.fail(verb, *said_in(self.text, "zh_verb_no_state", verb=verb.value))
        return zs._borrow("WORD", state, verb)

    def gerund(self, verb: Token) -> Token:
        """按 → 'pushing': the English verb said as an action ('Pressing … stops …')."""
        english = self.entry(verb).english
        for form in (english + "ing", english[:-1] + "ing"):
            if form in self.verb_words():
                return zs._borrow("VERB", form, verb)
        raise self.fail(verb, *said_in(self.text, "zh_verb_no_gerund", verb=verb.value,
                                        english=english))

    def states(self) -> dict[str, str]:
        """Each English verb with a state sense → the word of that state (heat → heating)."""
        lexicon = self.zh.lexicon
        found: dict[str, str] = {}
        for lemma, verb in lexicon.verbs.items():
            for sense in verb.senses:
                name = (sense.state or "").partition("(")[0]
                if name and name in lexicon.adjectives:
                    found.setdefault(lemma, name)
        return found

    def verb_words(self) -> set[str]:
        """The English lexicon's verbs (with their forms: pressing)."""
        return set(self.zh.lexicon.verbs)


def _determiner(word: str, at: Token) -> Tree:
    return zs._tree("determiner", [Token.new_borrow_pos(word.upper(), word, at)], at)
