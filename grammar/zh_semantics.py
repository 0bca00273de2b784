"""The Chinese LSNL's meaning: each Chinese parse tree as the tree of its English sentence.

The English semantics (``grammar/semantics.py`` and ``_semantics_*``) builds the DRS from
the trees of ``lsnl.lark``. Here each rule of ``lsnl_zh.lark`` is turned into the tree the
English grammar gives the same sentence — 书在桌子上 into the tree of "The book is on the
table." — with the English lexicon words the Chinese words name and the Chinese words'
positions. So a Chinese sentence gets the same DRS (its referents' phrases and the
sentence's text are the Chinese words), the same ASP, plans and knowledge, and its errors
point at the Chinese characters.

Chinese says with word order and particles what English says with determiners and
prepositions: a bare noun is definite (书 the book), 一个 is 'a', 两罐 'two', 另一 'other'
('another' without an owner); 在 X 上 is 'on X', 在 X 里 'in X'; 把 X V puts the object
before the verb; 给 X Y is 'give X Y'; 从 X V Y 给 Z is 'V Z Y from X'.
"""

from __future__ import annotations

from collections.abc import Sequence

from lark import Token, Tree
from lark.tree import Meta

from kejia.grammar.errors import SemanticError, caret
from kejia.grammar.messages import said_in
from kejia.grammar.zh_actions import ZhActions
from kejia.grammar.zh_gpsr import GPSR_NPS, ZhGpsr
from kejia.grammar.zh_lexicon import ZhLexicon, ZhWord
from kejia.grammar.zh_names import ZhNames, latin_key

Node = Tree | Token


class ToEnglish(ZhActions, ZhGpsr, ZhNames):  # manuals, GPSR, world names: zh_*.py
    """Turns the trees of one Chinese text into the trees of lsnl.lark."""

    def __init__(self, zh: ZhLexicon, text: str) -> None:
        self.zh = zh
        self.text = text
        self.coordinated: list[Tree] = []  # 把书和杯子…: the things after the first

    # --- sentences ----------------------------------------------------------------------
    def start(self, node: Tree) -> Tree:
        """The text: each sentence as the English grammar's."""
        return _tree("start", [self.sentence(_t(child)) for child in node.children], node)

    def sentence(self, node: Tree) -> Tree:
        """One sentence, by the rule that parsed it."""
        if node.data == "statement":
            return _tree("statement", [self.clause(_t(node.children[0]))], node)
        handler = getattr(self, node.data, None)
        if handler is None:
            raise self.fail(node, *said_in(self.text, "zh_no_counterpart"))
        result: Tree = handler(node)
        return result

    def rule_before(self, node: Tree) -> Tree:
        """如果 A 并且 B，那么 C → If A and B, then C."""
        *conditions, consequent = (_t(child) for child in node.children)
        clauses: list[Node] = [self.clause(condition) for condition in conditions]
        return _tree("rule_before", [_tree("condition", clauses, _span(conditions)),
                                     self.clause(consequent)], node)

    # --- clauses ------------------------------------------------------------------------
    def clause(self, node: Tree) -> Tree:
        """A clause of information, a norm or a happening."""
        handler = getattr(self, "c_" + node.data)
        result: Tree = handler(node, list(node.children))
        return result

    def c_located(self, node: Tree, children: list[Node]) -> Tree:
        """书在桌子上 → The book is on the table. (书不在桌子上: is not)."""
        subject, *rest = children
        negation = [self.negation(c) for c in rest if isinstance(c, Tree)
                    and c.data == "negation"]
        landmark, loc = _np_and_loc([c for c in rest if not (isinstance(c, Tree)
                                                             and c.data == "negation")])
        pp = self.pp(landmark, loc, "在")
        return _tree("copular", [self.np(_t(subject)), *negation,
                                 _tree("pred_pp", [pp], pp)], node)

    def c_exists(self, node: Tree, children: list[Node]) -> Tree:
        """桌子上有一个红色的罐子 → There is a red can on the table."""
        place, loc, thing = children
        return _tree("existential", [self.np(_t(thing)), self.pp(_t(place), _k(loc), "在")],
                     node)

    def c_exists_none(self, node: Tree, children: list[Node]) -> Tree:
        """另一端上什么都没有 → there is nothing on the other end."""
        place, loc, what = children
        return _tree("existential", [self.nothing(_k(what)), self.pp(_t(place), _k(loc), "在")],
                     node)

    def c_is_np(self, node: Tree, children: list[Node]) -> Tree:
        """吉姆是一个人 → Jim is a person."""
        subject, predicate = (_t(child) for child in children)
        english = self.np(predicate, definite=False)
        if english.data not in ("np",):
            raise self.fail(predicate, *said_in(self.text, "zh_is_what_kind"))
        return _tree("copular", [self.np(subject), _tree("pred_np", english.children,
                                                         predicate)], node)

    def c_is_adj(self, node: Tree, children: list[Node], negated: bool = False) -> Tree:
        """瓶子是红色的 → The bottle is red. 门开着 → The door is open."""
        subject, *rest = children
        adjective = _k(next(c for c in rest if isinstance(c, Token)))
        negation = [_tree("negation", [], adjective)] if negated else []
        return _tree("copular", [self.np(_t(subject)), *negation,
                                 _tree("pred_adj", [self.word(adjective)], adjective)], node)

    def c_is_not_adj(self, node: Tree, children: list[Node]) -> Tree:
        """门不是开着的 → The door is not open."""
        return self.c_is_adj(node, children, negated=True)

    c_is_state = c_is_adj
    c_is_not_state = c_is_not_adj

    def c_happening(self, node: Tree, children: list[Node], negated: bool = False) -> Tree:
        """它会掉下来 → it will fall."""
        subject, verb = children
        negation = [_tree("negation", [], node)] if negated else []
        return _tree("happening", [self.np(_t(subject)), *negation, self.verb(_k(verb))], node)

    def c_happening_not(self, node: Tree, children: list[Node]) -> Tree:
        """它不会掉下来 → it will not fall."""
        return self.c_happening(node, children, negated=True)

    def c_norm_not(self, node: Tree, children: list[Node]) -> Tree:
        """红色的罐子不能掉下来 → The red can may not fall."""
        subject, verb = children
        return _tree("norm", [self.np(_t(subject)), _tree("negation", [], _k(verb)),
                              self.verb(_k(verb))], node)

    def c_norm_none(self, node: Tree, children: list[Node]) -> Tree:
        """什么都不能掉下来 → Nothing may fall."""
        what, verb = (_k(child) for child in children)
        return _tree("norm", [self.nothing(what), self.verb(verb)], node)

    def c_doing(self, node: Tree, children: list[Node]) -> Tree:
        """你按开始键 → you press the start button (an action in an if-clause)."""
        verb, thing = children
        return _tree("doing", [self.verb(_k(verb)), self.np(_t(thing))], node)

    def negation(self, node: Tree) -> Tree:
        """不 → not."""
        return _tree("negation", [], node)

    # --- tasks --------------------------------------------------------------------------
    def commands(self, node: Tree) -> Tree:
        """Tasks joined by ，, 然后, 再, 和, each with the things coordinated to it (把书和杯子)."""
        children: list[Node] = []
        for child in node.children:
            children.append(self.command(_t(child)))
            children.extend(self.coordinated)
            self.coordinated.clear()
        return _tree("commands", children, node)

    def command(self, node: Tree) -> Tree:
        """请 (please), 不要/别 (do not), and the task."""
        parts: list[Node] = []
        for child in node.children:
            child = _t(child)
            if child.data == "polite":
                parts.append(_tree("polite", [], child))
            elif child.data == "prohibition":
                parts.append(_tree("prohibition", [], child))
            else:
                parts.extend(getattr(self, "t_" + child.data)(child))
        return _tree("command", self.owners_as_places(parts), node)  # [zhgaps] zh_gpsr.py

    def t_ba_task(self, node: Tree) -> list[Node]:
        """把绿色的罐子放在桌子上 → put the green can on the table."""
        thing, verb, *place = node.children
        return [self.verb(_k(verb)), self.np(_t(thing)), *(self.place(_t(p)) for p in place)]

    def t_ba_give(self, node: Tree) -> list[Node]:
        """把红色的瓶子给吉姆 → give the red bottle to Jim."""
        thing, recipient = (_t(child) for child in node.children)
        to = self.preposition("to", recipient)
        give = self.grammar_verb("给", node)
        return [give, self.np(thing), _tree("pp", [to, self.np(recipient)], recipient)]

    def t_give_task(self, node: Tree) -> list[Node]:
        """给吉姆一个红瓶子 → give Jim a red bottle."""
        recipient, thing = (_t(child) for child in node.children)
        return [self.grammar_verb("给", node), self.np(recipient), self.np(thing)]

    def t_from_task(self, node: Tree) -> list[Node]:
        """从餐厅拿两罐啤酒给我 → fetch me two beers from the dining room."""
        place, verb, thing, *recipient = node.children
        source = self.pp(_t(place), None, "从")
        return [self.verb(_k(verb)), *(self.np(_t(r)) for r in recipient), self.np(_t(thing)),
                source]

    def t_verb_task(self, node: Tree) -> list[Node]:
        """打开门 → open the door; 去厨房 → go to the kitchen; 拿书给我 → fetch me the book."""
        verb_token, *rest = node.children
        verb = _k(verb_token)
        entry = self.entry(verb)
        if self.given_back(verb, rest):  # [zhmanual] 拿给我: the thing before, to me
            return self.t_given_back(verb, _t(rest[0]))
        thing = next((_t(c) for c in rest if isinstance(c, Tree) and c.data not in
                      ("place_at", "place_to")), None)
        places = [self.place(_t(c)) for c in rest if isinstance(c, Tree)
                  and c.data in ("place_at", "place_to")]
        recipients = [self.np(_t(c)) for c in rest if isinstance(c, Tree)
                      and c.data not in ("place_at", "place_to") and c is not thing]
        parts: list[Node] = [self.verb(verb), *recipients]
        if thing is not None and entry.object_prep is not None:  # 去厨房: go to the kitchen
            to = self.preposition(entry.object_prep, thing)
            parts.append(_tree("pp", [to, self.np(thing)], thing))
        elif thing is not None:
            parts.append(self.np(thing))
        return [*parts, *places]

    def place(self, node: Tree) -> Tree:
        """在桌子上 → on the table; 到厨房 → to the kitchen."""
        landmark, loc = _np_and_loc(list(node.children))
        return self.pp(landmark, loc, "在" if node.data == "place_at" else "到")

    # --- questions ----------------------------------------------------------------------
    def where_q(self, node: Tree) -> Tree:
        """书在哪里 → Where is the book?"""
        return _tree("where_q", [self.np(_t(node.children[0]))], node)

    def what_q(self, node: Tree) -> Tree:
        """桌子上有什么 → What is on the table?  (有谁: who)."""
        place, loc, what = node.children
        word = Token.new_borrow_pos("WHO" if _k(what).type == "SHEI" else "WHAT",
                                    "who" if _k(what).type == "SHEI" else "what", _k(what))
        return _tree("what_q", [word, self.pp(_t(place), _k(loc), "在")], node)

    who_q = what_q

    def who_in_q(self, node: Tree) -> Tree:
        """谁在厨房里 → Who is in the kitchen?"""
        who, *rest = node.children
        landmark, loc = _np_and_loc(rest)
        return _tree("what_q", [Token.new_borrow_pos("WHO", "who", _k(who)),
                                self.pp(landmark, loc, "在")], node)

    def yesno_q(self, node: Tree) -> Tree:
        """书在桌子上吗 → Is the book on the table?  门开着吗 → Is the door open?"""
        clause = self.clause(_t(node.children[0]))
        subject, *rest = clause.children
        if clause.data == "copular" and rest and _t(rest[-1]).data == "pred_pp":
            return _tree("yesno_q", [subject, *rest[:-1], _t(rest[-1]).children[0]], node)
        if clause.data == "copular" and rest and _t(rest[-1]).data == "pred_adj":
            adjective = _k(_t(rest[-1]).children[0])
            if len(rest) > 1:  # 门不是开着的吗 → Is the door not open?
                return _tree("yesno_q", [subject, rest[0], adjective], node)
            described = _t(subject)
            return _tree("yesno_q", [_tree(described.data, [*described.children, adjective],
                                           described)], node)
        if clause.data == "existential" and _t(node.children[0]).data == "exists":
            return self.exists_q(node)  # 桌子上有罐子吗 (questions, issue 13)
        raise self.fail(node, *said_in(self.text, "zh_ma_question"))

    # --- quantifiers, places before 的, questions of a task ------------------------------
    def every(self, node: Tree, kind: str = "") -> Tree:
        """每个杯子 → every cup; 所有的罐子 → all the cans; with kind 'no' (都不): no cup."""
        adjectives = [_k(c.children[0]) for c in node.children
                      if isinstance(c, Tree) and c.data == "modifier"]
        head = _k(node.children[-1])
        if kind == "no":
            determiner = _tree("determiner", [_borrow("NO", "no", node)], node)
        elif node.data == "np_every":
            determiner = _tree("determiner", [_borrow("EVERY", "every", node)], node)
        else:
            determiner = _tree("determiner", [_borrow("ALL", "all", node),
                                              _borrow("THE", "the", node)], node)
        return _tree("np", [determiner, *(self.word(a) for a in adjectives), self.word(head)],
                     node)

    def c_none_located(self, node: Tree, children: list[Node]) -> Tree:
        """每个杯子都不在桌子上 → No cup is on the table. (都不: not one of them)."""
        subject, _negation, *rest = children
        landmark, loc = _np_and_loc(rest)
        pp = self.pp(landmark, loc, "在")
        return _tree("copular", [self.every(_t(subject), "no"), _tree("pred_pp", [pp], pp)],
                     node)

    def c_none_adj(self, node: Tree, children: list[Node]) -> Tree:
        """每个杯子都不是红色的 → No cup is red."""
        subject, adjective = _t(children[0]), _k(children[1])
        return _tree("copular", [self.every(subject, "no"),
                                 _tree("pred_adj", [self.word(adjective)], adjective)], node)

    def ordinal(self, node: Tree, quantity: Tree, head: Token, described: bool) -> Tree:
        """第二个架子 → the second shelf: a world's id shelf2, the noun "second shelf"."""
        number = _k(quantity.children[0])
        count = int(number.value) if number.value.isdigit() else self.zh.numbers[number.value]
        english = {n: w for w, n in self.zh.lexicon.ordinals.items()}.get(count)
        if english is None:
            raise self.fail(quantity, *said_in(self.text, "zh_no_ordinal", number=number.value))
        noun = f"{english} {self.entry(head).english}"
        if described or noun not in self.zh.lexicon.nouns:
            raise self.fail(node, *said_in(
                self.text, "zh_ordinal_unknown", head=head.value, noun=noun,
                said=self.text[_meta(node).start_pos:_meta(node).end_pos],
                ident=f"{self.entry(head).english.replace(' ', '_')}{count}",
                sort=self.entry(head).english))
        return _tree("np", [self.determiner("the", number), self.word_as(noun, head)], node)

    def word_as(self, english: str, at: Token) -> Token:
        """An English word at a Chinese word's position."""
        return Token.new_borrow_pos("WORD", english, at)

    def placed(self, node: Tree) -> tuple[Tree, Tree]:
        """桌子上的罐子 → the can, and its place: on the table (the thing's place now)."""
        landmark, loc, thing = node.children
        return _t(thing), self.pp(_t(landmark), _k(loc), "在")

    def _with_place(self, node: Tree, convert: str) -> list[Node]:
        """A task whose object is 桌子上的罐子: the bare object's task, 'which is on …' after it.

        English: "Put the can which is on the table on the shelf."
        """
        children = list(node.children)
        index = next(i for i, c in enumerate(children)
                     if isinstance(c, Tree) and c.data == "np_placed")
        thing, pp = self.placed(_t(children[index]))
        children[index] = thing
        parts: list[Node] = getattr(self, "t_" + convert)(_tree(convert, children, node))
        after = next(i for i, part in enumerate(parts)
                     if isinstance(part, Tree) and part.meta is thing.meta) + 1
        return [*parts[:after], _tree("relative", [pp], pp), *parts[after:]]

    def t_ba_placed(self, node: Tree) -> list[Node]:
        """把桌子上的罐子放在架子上 → put the can which is on the table on the shelf."""
        return self._with_place(node, "ba_task")

    def t_ba_placed_give(self, node: Tree) -> list[Node]:
        """把桌子上的罐子给吉姆 → give the can which is on the table to Jim."""
        return self._with_place(node, "ba_give")

    def t_verb_placed(self, node: Tree) -> list[Node]:
        """拿桌子上的罐子给我 → fetch me the can which is on the table."""
        return self._with_place(node, "verb_task")

    def t_ba_give_placed(self, node: Tree) -> list[Node]:
        """把水果给在卧室里的弗朗西斯 → give the fruits to Francis which is in the bedroom."""
        thing, recipient = (_t(child) for child in node.children)
        inner, pp = self.placed(recipient)
        to = self.preposition("to", inner)
        return [self.grammar_verb("给", node), self.np(thing),
                _tree("pp", [to, self.np(inner)], inner), _tree("relative", [pp], pp)]

    def t_place_first(self, node: Tree) -> list[Node]:
        """在厨房里找到一个人 → find a person in the kitchen (the place said before the verb)."""
        place, verb, thing = node.children
        return [self.verb(_k(verb)), self.np(_t(thing)), self.place(_t(place))]

    def t_ba_both(self, node: Tree) -> list[Node]:
        """把书和杯子都放在桌子上 → put the book on the table, and the cup (coordinated).

        The English coordinates objects after the command ("Bring me the book and the
        cup."): the first thing is the command's, the others follow it (see commands).
        """
        return self._both(node, "ba_task")

    def t_ba_both_give(self, node: Tree) -> list[Node]:
        """把书和杯子给我 → give the book to me, and the cup."""
        return self._both(node, "ba_give")

    def t_ba_both_to(self, node: Tree) -> list[Node]:
        """把书和杯子拿给我 → fetch the book to me, and the cup."""
        return self._both(node, "ba_to")

    def commands_addressed(self, node: Tree) -> Tree:
        """机器人，请把可乐拿给我 → Robot please bring the coke to me."""
        robot, *commands = node.children
        tree = self.commands(_tree("commands", commands, node))
        first = _t(tree.children[0])
        polite = _tree("polite", [self.word(_k(robot))], robot)
        first.children.insert(0, polite)
        return tree

    def _both(self, node: Tree, convert: str) -> list[Node]:
        things: list[Tree] = []  # the noun phrases before the verb (or before 给 whom)
        for child in node.children:
            if not isinstance(child, Tree) or child.data in ("place_at", "place_to"):
                break
            things.append(child)
        others = things[1:-1] if convert == "ba_give" else things[1:]  # ba_give: …给 whom
        children = [c for c in node.children if not any(c is o for o in others)]
        self.coordinated.extend(self.np(o) for o in others)
        parts: list[Node] = getattr(self, "t_" + convert)(_tree(convert, children, node))
        return parts

    def t_verb_back(self, node: Tree) -> list[Node]:
        """带领他回去 → guide him back (to where he was met); 把书放回去 → put the book back."""
        verb, thing = (node.children[0], node.children[1]) if isinstance(
            node.children[0], Token) else (node.children[1], node.children[0])
        return [self.verb(_k(verb)), self.np(_t(thing)), _tree("back", [], node)]

    t_ba_back = t_verb_back

    def exists_q(self, node: Tree) -> Tree:
        """桌子上有罐子吗 → Is a can on the table?  (a thing there, not the one named before)."""
        place, loc, thing = _t(node.children[0]).children
        return _tree("yesno_q", [self.np(_t(thing), definite=False),
                                 self.pp(_t(place), _k(loc), "在")], node)

    def t_ba_to(self, node: Tree) -> list[Node]:
        """把它拿给我 → fetch it to me; 把桌子上的书带给吉姆 → bring the book … to Jim."""
        thing, verb, recipient = node.children
        relative: list[Node] = []
        if _t(thing).data == "np_placed":
            inner, pp = self.placed(_t(thing))
            thing, relative = inner, [_tree("relative", [pp], pp)]
        after: list[Node] = []
        if _t(recipient).data == "np_placed":  # …带给在卧室里的弗朗西斯: Francis which is in …
            inner, pp = self.placed(_t(recipient))
            recipient, after = inner, [_tree("relative", [pp], pp)]
        to = self.preposition("to", recipient)
        return [self.verb(_k(verb)), self.np(_t(thing)), *relative,
                _tree("pp", [to, self.np(_t(recipient))], recipient), *after]

    def t_from_on_task(self, node: Tree) -> list[Node]:
        """从边桌上拿可乐给我 → fetch me the coke from the side table (上 said with 从)."""
        children = [c for c in node.children if not (isinstance(c, Token) and c.type == "LOC")]
        return self.t_from_task(_tree("from_task", children, node))

    def t_tell_how_many(self, node: Tree) -> list[Node]:
        """告诉我桌子上有几个罐子 → tell me how many cans there are on the table.

        告诉我厨房里有几个人坐着 → tell me how many people in the kitchen are sitting.
        """
        verb, recipient, place, loc, counted = node.children
        tokens = [_k(c.children[0]) if isinstance(c, Tree) else _k(c)
                  for c in _t(counted).children]
        tokens = [t for t in tokens if t.type != "CL"]
        state = [tokens.pop()] if tokens[-1].type == "STATE" else []
        pp = self.pp(_t(place), _k(loc), "在")
        words = [self.word(t) for t in tokens]
        if state:
            question = _tree("how_many_are", [*words, pp, self.word(state[0])], counted)
        else:
            question = _tree("how_many", [*words, pp], counted)
        return [self.verb(_k(verb)), self.np(_t(recipient)), question]

    def t_tell_what(self, node: Tree) -> list[Node]:
        """告诉我客厅里最重的东西是什么 → tell me what's the heaviest thing in the living room."""
        verb, recipient, target, _what = node.children
        place: list[Node] = []
        if _t(target).data == "np_placed":
            target, pp = self.placed(_t(target))
            place = [pp]
        which = _tree("which_np", [self.np(_t(target))], target)
        return [self.verb(_k(verb)), self.np(_t(recipient)), which, *place]

    def how_many_q(self, node: Tree) -> Tree:
        """桌子上有几个罐子？ has no English question: say it as a task."""
        raise self.fail(node, *said_in(self.text, "zh_how_many_task",
                                        said=self.text[_meta(node).start_pos:_meta(node).end_pos]))

    # --- noun phrases -------------------------------------------------------------------
    def np(self, node: Tree, definite: bool = True) -> Tree:
        """A noun phrase as the English grammar's np, counted, other, bare or pronoun."""
        if node.data in ("np_every", "np_all"):  # 每个杯子, 所有的罐子 (quantifiers)
            return self.every(node)
        if node.data in GPSR_NPS:  # 你的名字, 每两个杯子 (grammar/zh_gpsr.py)
            return self.gpsr_np(node)
        if node.data in ("pronoun", "recipient"):
            token = _k(node.children[0])
            if token.type == "NAME":
                return _tree("bare", [self.word(token)], node)
            return _tree("pronoun", [self.word(token, "PRONOUN")], node)
        children = list(node.children)
        if node.data == "np_numbered":  # 杯子2 → cup2 (zh_names)
            return self.numbered(node, _k(children[1]), _k(children[0]), False)
        owner: Tree | None = None
        if node.data == "np_of_adj":  # 木板伸出的一端: the owner is before the adjective
            cut = next(i for i, c in enumerate(children) if isinstance(c, Token)
                       and c.type in ("ADJ", "STATE"))
            owned, children = children[:cut], children[cut:]
            owner = _tree("owner", owned, _span_nodes(owned))
        quantity: Tree | None = None
        adjectives: list[Token] = []
        head: Token | None = None
        for child in children:
            if isinstance(child, Tree) and child.data == "owner":
                owner = child
            elif isinstance(child, Tree) and child.data in ("number", "other", "ordinal",
                                                            "numbered"):
                quantity = child
            elif isinstance(child, Tree) and child.data == "modifier":
                adjectives.append(_k(child.children[0]))
            elif isinstance(child, Token) and child.type in ("ADJ", "STATE"):
                adjectives.append(child)  # 木板伸出的一端: the owner's adjective
            elif isinstance(child, Token):
                head = child
        assert head is not None
        words: list[Node] = [*(self.word(a) for a in adjectives), self.word(head)]
        of = [_tree("of", [self.np(_owner_np(owner))], owner)] if owner is not None else []
        said_with = self.zh.words.get(str(head.value))
        if not of and said_with is not None and said_with.owner:  # 炉门: of the microwave
            of = [_tree("of", [_tree("np", [self.determiner("the", head),
                                            _borrow("WORD", said_with.owner, head)], head)],
                        head)]
        if quantity is not None and quantity.data == "ordinal":  # 第二个架子 → the second shelf
            return self.ordinal(node, quantity, head, bool(adjectives or of))
        if quantity is not None and quantity.data == "numbered":  # 2号杯子 → cup2 (zh_names)
            return self.numbered(node, _k(quantity.children[0]), head, bool(adjectives or of))
        if quantity is not None and quantity.data == "other":
            marker = _k(quantity.children[0]) if quantity.children else head
            if owner is not None:  # 木板的另一端 → the other end of the board
                return _tree("other", [self.determiner("the", marker),
                                       Token.new_borrow_pos("OTHER", "other", marker),
                                       *words, *of], node)
            return _tree("other", [Token.new_borrow_pos("ANOTHER", "another", marker), *words],
                         node)
        if quantity is not None:
            number = _k(quantity.children[0])
            count = int(number.value) if number.value.isdigit() else self.zh.numbers[number.value]
            if count != 1:
                return _tree("counted", [Token.new_borrow_pos("INT", str(count), number),
                                         *words, *of], node)
            return _tree("np", [self.determiner("a", number), *words, *of], node)
        if head.type == "NAME" and not adjectives and owner is None:
            return _tree("bare", [self.word(head)], node)
        return _tree("np", [self.determiner("the" if definite else "a", head), *words, *of],
                     node)

    def nothing(self, token: Token) -> Tree:
        """什么 (都没有, 都不能) → nothing."""
        return _tree("nothing", [Token.new_borrow_pos("NOTHING", "nothing", token)], token)

    def determiner(self, word: str, at: Token) -> Tree:
        """An English determiner at a Chinese word's position."""
        kind = word.upper()
        return _tree("determiner", [Token.new_borrow_pos(kind, word, at)], at)

    def pp(self, landmark: Tree, loc: Token | None, marker: str) -> Tree:
        """A place: 在 X 上 → on X; 在 X → the lexicon's preposition for a bare 在 X."""
        if loc is not None:
            prep = self.word(loc, "PREP")
        else:
            english = "from" if marker == "从" else self.zh.place.get(marker)
            if english is None:
                raise self.fail(landmark, *said_in(self.text, "zh_place_needs_loc", marker=marker))
            prep = self.preposition(english, landmark)
        return _tree("pp", [prep, self.np(landmark)], landmark)

    def preposition(self, english: str, at: Node) -> Token:
        """An English preposition token at the position of a Chinese node."""
        return _borrow("PREP", english, at)

    # --- words --------------------------------------------------------------------------
    def entry(self, token: Token) -> ZhWord:
        """The lexicon entry of a Chinese word (a world's id in Latin letters: zh_names)."""
        word = self.zh.words.get(str(token.value))
        return word if word is not None else self.zh.latin[latin_key(str(token.value))]

    def word(self, token: Token, kind: str = "WORD") -> Token:
        """The English word a Chinese word means, at the Chinese word's position."""
        return Token.new_borrow_pos(kind, self.entry(token).english, token)

    def verb(self, token: Token) -> Token:
        """A Chinese verb as the English verb it means."""
        return self.word(token, "VERB")

    def grammar_verb(self, surface: str, at: Node) -> Token:
        """The verb a word of the grammar means (给: give), from the lexicon."""
        entry = self.zh.words.get(surface)
        if entry is None or entry.category != "V":
            raise self.fail(at, *said_in(self.text, "zh_verb_unlisted", word=surface))
        return _borrow("VERB", entry.english, at)

    def fail(self, node: Node, message: str, hint: str = "") -> SemanticError:
        """An error at a Chinese node, with a caret under its characters."""
        line, column, width = _position(node)
        return SemanticError(message, line=line, column=column, hint=hint, width=width,
                             context=caret(self.text, line, column, width))


# --- trees ------------------------------------------------------------------------------

def _t(node: Node) -> Tree:
    assert isinstance(node, Tree), node
    return node


def _k(node: Node) -> Token:
    assert isinstance(node, Token), node
    return node


def _np_and_loc(children: list[Node]) -> tuple[Tree, Token | None]:
    """The landmark of a place and its locative word (上, 里), if any."""
    landmark = _t(children[0])
    loc = _k(children[1]) if len(children) > 1 else None
    return landmark, loc


def _span_nodes(nodes: list[Node]) -> Meta:
    """The meta from the first of `nodes` to the last (tokens or trees)."""
    return _span([_tree("_", [], node) for node in nodes])


def _owner_np(owner: Tree) -> Tree:
    """The owner of 木板的另一端 as a noun phrase of its own."""
    return Tree("np", list(owner.children), owner.meta)


def _meta(node: Node | Meta) -> Meta:
    if isinstance(node, Meta):
        return node
    meta = Meta()
    if isinstance(node, Token):
        meta.line, meta.column = node.line or 0, node.column or 0
        meta.end_line, meta.end_column = node.end_line or 0, node.end_column or 0
        meta.start_pos, meta.end_pos = node.start_pos or 0, node.end_pos or 0
        meta.empty = False
        return meta
    return node.meta


def _span(nodes: list[Tree]) -> Meta:
    """The meta of several nodes in a row, from the first's start to the last's end."""
    first, last = nodes[0].meta, nodes[-1].meta
    meta = Meta()
    meta.line, meta.column, meta.start_pos = first.line, first.column, first.start_pos
    meta.end_line, meta.end_column, meta.end_pos = last.end_line, last.end_column, last.end_pos
    meta.empty = False
    return meta


def _tree(data: str, children: Sequence[Node], at: Node | Meta) -> Tree:
    return Tree(data, list(children), _meta(at))


def _borrow(kind: str, value: str, at: Node) -> Token:
    meta = _meta(at)
    if getattr(meta, "empty", True):
        return Token(kind, value)
    return Token(kind, value, meta.start_pos, meta.line, meta.column, meta.end_line,
                 meta.end_column, meta.end_pos)


def _position(node: Node) -> tuple[int, int, int]:
    meta = _meta(node)
    if getattr(meta, "empty", True):
        return 0, 0, 0
    width = meta.end_column - meta.column if meta.end_line == meta.line else 1
    return meta.line, meta.column, width
