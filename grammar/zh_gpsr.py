"""The Chinese GPSR commands as the trees of their English ones (issue 13).

``lsnl_zh.lark``'s section "GPSR: …" parses what a RoboCup@home GPSR command says that
the sections before it do not; ``ZhGpsr`` (a part of ``zh_semantics.ToEnglish``) turns
each of its rules into the tree ``lsnl.lark`` gives the English command, so the English
semantics builds the same DRS and the same ASP:

- 告诉我现在几点 → Tell me what time is it (几点: the word 时间 means, the lexicon's);
  说明天是星期几 → Say what day is tomorrow; 告诉我星期几 → Tell me the day of the week;
- 说一些关于你自己的事 / 介绍一下你自己 → Tell something about yourself;
- 告诉我出口的人的名字 → Tell me the name of the person at the exit (an owner said with
  its place before 的: 出口的人); 告诉吉姆时间 → Tell Jim the time (two objects);
- 给吉姆讲一个笑话 / 给我拿可乐 → Tell Jim a joke / Fetch me the coke (给 whom, then the verb);
  给在餐桌的斯凯勒饼干 → Give to Skyler at the dining table the crackers;
- 对厨房里的人说时间 → Say the time to the person in the kitchen;
- 找到一个挥手的 → Find a waving (refused as the English is: a gesture is no one);
- 你的名字 → your name; 你的队伍的国家 → the country of your team;
- 从书架上拿薯片左边的东西给我 → Fetch me the object at the left of the pringles from
  the bookcase (左边: the lexicon's locative 'at the left of');
- 拿起书和杯子 → Pick up the book and the cup (things after a verb joined by 和);
  …，你可以在出口找到他 → …, you will find him at the exit;
- 什么都不要打开 → Do not open anything; 什么都拿给我 → Bring everything to me;
  什么都放回去 → Put everything back (first, or after a comma or 然后: the grammar's
  ``everything``); 每两个杯子 → every two cups (refused as in English);
- 你能把可乐拿给我吗 → Could you bring the coke to me; 能不能…, 可不可以… (a request too);
- 拿书和杯子给我 → Fetch me the book and the cup (给 whom after the things joined);
- 找到出口的人, 找到在出口的人, 对在出口的人说时间 → … the person at the exit (a person owned
  by a place is at it: ``owners_as_places``; 木板的一端, 厨房的门, 吉姆的名字 keep their owner).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from lark import Token, Tree
from lark.tree import Meta

import kejia.grammar.zh_semantics as zs
from kejia.grammar.messages import said_in
from kejia.grammar.zh_converter import ZhConverter

if TYPE_CHECKING:

    Node = Tree | Token

# The noun phrases of the GPSR section, built here (ToEnglish.np hands them over).
GPSR_NPS = ("np_your", "np_your_of", "np_every_number")


class ZhGpsr(ZhConverter):
    """The conversions of the section "GPSR" (mixed into ToEnglish)."""

    coordinated: list[Tree]

    # --- sentences ----------------------------------------------------------------------
    def commands_gpsr(self, node: Tree) -> Tree:
        """拿起书和杯子 → Pick up the book and the cup; …，你可以在出口找到他 (whereabouts)."""
        children: list[Node] = []
        for child in node.children:
            child = zs._t(child)
            if child.data == "command":
                children.append(self.command(child))
                children.extend(self.coordinated)
                self.coordinated.clear()
            elif child.data == "whereabouts":
                children.append(self.whereabouts(child))
            elif child.data == "given_to":
                self.given_to(children, zs._t(child))
            elif child.data in ("nothing_task", "everything_to", "everything_back"):
                # 去厨房，什么都拿给我: a task after a comma (lsnl_zh.lark: after_comma)
                children.append(self.command(zs._tree("command", [child], child)))
            else:  # a thing after 和: the object of the task before it
                children.append(self.np(child))
        return zs._tree("commands", children, node)

    def given_to(self, children: list[Node], node: Tree) -> None:
        """拿书和杯子给我 → fetch me the book and the cup: whom to, of the task before the things.

        The English says whom to after the verb (fetch me …), as 拿书给我 is said.
        """
        if not children or not isinstance(children[-1], Tree) or children[-1].data != "np":
            raise self.fail(node, *said_in(self.text, "zh_given_to_alone"))
        task = next(c for c in reversed(children) if isinstance(c, Tree) and c.data == "command")
        verb = next(i for i, c in enumerate(task.children)
                    if isinstance(c, Token) and c.type == "VERB")
        task.children.insert(verb + 1, self.np(zs._t(node.children[0])))

    def commands_could(self, node: Tree) -> Tree:
        """你能把可乐拿给我吗 → Could you bring the coke to me (a request, not a question)."""
        tree = self.commands_gpsr(zs._tree("commands", node.children, node))
        first = zs._t(tree.children[0])
        if not any(isinstance(c, Tree) and c.data == "polite" for c in first.children):
            first.children.insert(0, zs._tree("polite", [], node))
        return tree

    def whereabouts(self, node: Tree) -> Tree:
        """你可以在出口找到他 → you will find him at the exit (where someone is now)."""
        landmark, *loc, verb, found = node.children
        pp = self.pp(zs._t(landmark), zs._k(loc[0]) if loc else None, "在")
        return zs._tree("whereabouts", [self.verb(zs._k(verb)), self.np(zs._t(found)), pp],
                        node)

    # --- what one tells -----------------------------------------------------------------
    def t_tell_time_now(self, node: Tree) -> list[Node]:
        """告诉我现在几点 → tell me what time is it (几点 is the time: 时间's English word)."""
        verb, *rest = node.children
        what = zs._tree("what_it", [zs._borrow("WHAT", "what", node),
                                    self.lexical("时间", node),
                                    zs._borrow("PRONOUN", "it", node)], node)
        return [self.verb(zs._k(verb)), *self.objects(rest), what]

    def t_tell_day(self, node: Tree) -> list[Node]:
        """说明天是星期几 → say what day is tomorrow (告诉我今天星期几: tell me what day …)."""
        verb, *recipients, day = node.children
        head = zs._k(zs._t(day).children[-1])
        noun = self.zh.lexicon.nouns.get(self.entry(head).english) if head.type == "N" else None
        if len(zs._t(day).children) != 1 or noun is None or noun.term is None:
            said = self.text[zs._meta(day).start_pos:zs._meta(day).end_pos]
            raise self.fail(day, *said_in(self.text, "zh_no_day", word=said))
        what = zs._tree("what_is", [zs._borrow("WHAT", "what", day), self.lexical("天", day),
                                    self.word(head)], day)
        return [self.verb(zs._k(verb)), *(self.np(zs._t(r)) for r in recipients), what]

    def t_tell_weekday(self, node: Tree, of: str = "星期") -> list[Node]:
        """告诉我星期几 → tell me the day of the week; 说今天星期几 → say what day is today."""
        verb, *rest = node.children
        if rest and zs._t(rest[0]).data not in ("pronoun", "recipient") and not (
                zs._t(rest[0]).children and zs._k(zs._t(rest[0]).children[-1]).type == "NAME"):
            return self.t_tell_day(node)  # 今天星期几: a day, not whom to tell
        week = zs._tree("np", [self.determiner("the", zs._k(verb)), self.lexical(of, node)],
                        node)
        day = zs._tree("np", [self.determiner("the", zs._k(verb)), self.lexical("天", node),
                              zs._tree("of", [week], node)], node)
        return [self.verb(zs._k(verb)), *(self.np(zs._t(r)) for r in rest), day]

    def t_tell_monthday(self, node: Tree) -> list[Node]:
        """说几号 → tell the day of the month (说今天几号: say what day is today)."""
        return self.t_tell_weekday(node, "月份")

    def t_tell_about(self, node: Tree) -> list[Node]:
        """说一些关于你自己的事 → tell something about yourself."""
        verb, *recipients, pronoun = node.children
        return [self.verb(zs._k(verb)), *(self.np(zs._t(r)) for r in recipients),
                self.about(zs._k(pronoun), node)]

    def t_introduce(self, node: Tree) -> list[Node]:
        """介绍一下你自己 → tell something about yourself (给吉姆介绍…: tell Jim …)."""
        *recipients, pronoun = node.children
        return [self.grammar_verb("介绍", node), *(self.np(zs._t(r)) for r in recipients),
                self.about(zs._k(pronoun), node)]

    def about(self, pronoun: Token, at: Node) -> Tree:
        """关于你自己 → something about yourself."""
        return zs._tree("about", [zs._borrow("SOMETHING", "something", at),
                                  self.word(pronoun, "PRONOUN")], at)

    def t_verb_two(self, node: Tree) -> list[Node]:
        """告诉吉姆时间 → tell Jim the time; 告诉我出口的人的名字 → … the person at the exit."""
        verb, *rest = node.children
        return [self.verb(zs._k(verb)), *self.objects(rest)]

    def objects(self, nodes: list[Node]) -> list[Node]:
        """Noun phrases as the English ones, each place said before 的 a pp after its thing."""
        parts: list[Node] = []
        for child in nodes:
            child = zs._t(child)
            if child.data == "np_placed":  # 客厅里的人的性别 → the gender of the person in …
                thing, pp = self.placed(child)
                parts.extend([self.np(thing), pp])
            elif child.data == "np_of" and zs._t(child.children[0]).children and isinstance(
                    zs._t(child.children[0]).children[0], Tree) and zs._t(
                    child.children[0]).children[0].data == "owner":
                # 出口的人的名字: the owner's owner is where the owner is (the person at the exit)
                owner = zs._t(child.children[0])
                where = zs._t(owner.children[0])
                inner = zs._tree("owner", owner.children[1:], owner)
                thing = zs._tree("np_of", [inner, *child.children[1:]], child)
                parts.extend([self.np(thing), self.at(where)])
            else:
                parts.append(self.np(child))
        return parts

    def at(self, owner: Tree) -> Tree:
        """出口的人, 在出口的人: the place a person or thing is at (the English GPSR's 'at').

        A place said as an owner, or after a bare 在 before 的, has no locative word to say
        on or in: it is where the thing is, 'at the exit' as the English command says it.
        """
        return zs._tree("pp", [self.preposition("at", owner),
                               self.np(zs._tree("np", owner.children, owner))], owner)

    # --- people at a place said as their owner ------------------------------------------
    def owners_as_places(self, parts: list[Node]) -> list[Node]:
        """找到出口的人 → find the person at the exit; 找到在出口的人 (a bare 在 X before 的).

        A person owned by a place is the person at it ("the person of the exit" means
        nothing): the owner becomes 'at the exit' after the phrase, as the English command
        says it. An owner stays an owner where the head has an 'of' (木板的一端 *the end of
        the board*, 厨房的门) or is a term (吉姆的名字), or where the owner is a person or
        a name. 在出口的人 after a verb parses as a place (在 X, X = 出口的人): a bare 在 whose
        X is such a person is the thing of the task, not where it is done.
        """
        result: list[Node] = []
        for part in parts:
            if not isinstance(part, Tree) or part.data not in ("np", "pp"):
                result.append(part)
                continue
            phrase = part if part.data == "np" else part.children[-1]
            found = self.person_at(phrase) if isinstance(phrase, Tree) else None
            if found is None:
                result.append(part)
                continue
            person, place = found
            if part.data == "np":
                result.append(person)
            elif self.bare_zai(part):  # 找到在出口的人: the person is the object
                result.append(person)
            else:  # 把可乐给出口的人: to the person
                result.append(zs._tree("pp", [part.children[0], person], part))
            result.append(zs._tree("pp", [self.preposition("at", place), place], place))
        return result

    def person_at(self, phrase: Tree) -> tuple[Tree, Tree] | None:
        """(the phrase without its place, the place) when a person in it is owned by a place."""
        if phrase.data != "np" or not phrase.children:
            return None
        of = phrase.children[-1]
        if not isinstance(of, Tree) or of.data != "of" or not of.children:
            return None
        owner = of.children[0]
        if not isinstance(owner, Tree):
            return None
        if self.is_noun(phrase, person=True) and self.is_noun(owner, person=False):
            return zs._tree("np", phrase.children[:-1], phrase), owner
        inner = self.person_at(owner)  # 出口的人的名字: the name of the person at the exit
        if inner is None:
            return None
        return zs._tree("np", [*phrase.children[:-1], zs._tree("of", [inner[0]], of)],
                        phrase), inner[1]

    def is_noun(self, phrase: Tree, person: bool) -> bool:
        """Whether `phrase` is a plain np whose noun is (not) a person: no 'of', no term."""
        if phrase.data != "np":
            return False
        words = [c for c in phrase.children if isinstance(c, Token) and c.type == "WORD"]
        noun = self.zh.lexicon.nouns.get(str(words[-1].value)) if words else None
        return (noun is not None and noun.person == person and noun.of is None
                and noun.term is None)

    def bare_zai(self, pp: Tree) -> bool:
        """Whether a pp is a bare 在 X (its preposition stands where X does: no 上 or 里)."""
        prep, landmark = pp.children[0], pp.children[-1]
        return isinstance(prep, Token) and isinstance(landmark, Tree) \
            and prep.start_pos is not None and prep.start_pos == zs._meta(landmark).start_pos \
            and self.text[:prep.start_pos].endswith("在")

    # --- whom to, before the verb ------------------------------------------------------
    def t_give_before_verb(self, node: Tree) -> list[Node]:
        """给吉姆讲一个笑话 → tell Jim a joke; 给我拿可乐 → fetch me the coke."""
        recipient, verb, thing, *place = node.children
        return [self.verb(zs._k(verb)), self.np(zs._t(recipient)), *self.objects([thing]),
                *(self.place(zs._t(p)) for p in place)]

    def t_give_at(self, node: Tree) -> list[Node]:
        """给在餐桌的斯凯勒饼干 → give to Skyler at the dining table the crackers."""
        *where, recipient, thing = node.children
        return [self.grammar_verb("给", node), *self.recipient_at(where, zs._t(recipient)),
                *self.objects([thing])]

    def t_give_at_verb(self, node: Tree) -> list[Node]:
        """给在餐桌的斯凯勒拿饼干 → fetch to Skyler at the dining table the crackers."""
        verb_index = next(i for i, c in enumerate(node.children)
                          if isinstance(c, Token) and c.type == "V")
        *where, recipient = node.children[:verb_index]
        verb, thing, *place = node.children[verb_index:]
        return [self.verb(zs._k(verb)), *self.recipient_at(where, zs._t(recipient)),
                *self.objects([thing]), *(self.place(zs._t(p)) for p in place)]

    def recipient_at(self, where: list[Node], recipient: Tree) -> list[Node]:
        """在餐桌的斯凯勒 → to Skyler, at the dining table (where the one given to is now)."""
        landmark = zs._t(where[0])
        if landmark.data == "owner":  # 在餐桌的: a bare 在 X
            place = self.pp(zs._tree("np", landmark.children, landmark), None, "在")
        else:
            place = self.pp(landmark, zs._k(where[1]), "在")
        to = self.preposition("to", recipient)
        return [zs._tree("pp", [to, self.np(recipient)], recipient), place]

    def t_from_to(self, node: Tree) -> list[Node]:
        """跟着斯凯勒从床到厨房 → follow Skyler from the bed to the kitchen."""
        verb, thing, source, *rest = node.children
        return [self.verb(zs._k(verb)), self.np(zs._t(thing)),
                self.pp(zs._t(source), None, "从"), self.to_place(zs._t(rest[-1]))]

    def t_ba_from_to(self, node: Tree) -> list[Node]:
        """把可乐从厨房带到餐桌上 → bring the coke from the kitchen to the dining table."""
        thing, source, *rest = node.children
        verb, place = rest[-2:]
        return [self.verb(zs._k(verb)), self.np(zs._t(thing)),
                self.pp(zs._t(source), None, "从"), self.to_place(zs._t(place))]

    def to_place(self, node: Tree) -> Tree:
        """到餐桌上 after 从…: to the dining table (where to, whatever it is on); 在…: as said."""
        if node.data != "place_to":
            return self.place(node)
        landmark = zs._t(node.children[0])
        return self.pp(landmark, None, "到")

    def t_from_to_placed(self, node: Tree) -> list[Node]:
        """从边桌上拿饼干给在餐桌的斯凯勒 → V to Skyler at the dining table the crackers ….

        The English GPSR order: whom, where they are, what, where it comes from.
        """
        source, *rest = node.children
        verb_index = next(i for i, c in enumerate(rest) if isinstance(c, Token) and c.type == "V")
        verb, thing, *recipient = rest[verb_index:]
        to: list[Node]
        if len(recipient) == 1:  # 在餐桌旁边的斯凯勒, 餐桌旁边的斯凯勒
            whom, place = self.placed(zs._t(recipient[0]))
            to = [zs._tree("pp", [self.preposition("to", whom), self.np(whom)], whom), place]
        else:
            to = self.recipient_at(recipient[:1], zs._t(recipient[1]))
        return [self.verb(zs._k(verb)), *to, self.np(zs._t(thing)),
                self.pp(zs._t(source), None, "从")]

    def t_ba_to_at(self, node: Tree) -> list[Node]:
        """把它送给在床的玛丽 → deliver it to Mary at the bed."""
        thing, verb, owner, recipient = node.children
        parts = self.objects([thing])
        return [self.verb(zs._k(verb)), *parts, *self.recipient_at([owner], zs._t(recipient))]

    def t_say_to(self, node: Tree) -> list[Node]:
        """对厨房里的人说时间 → say the time to the person in the kitchen."""
        person, verb, thing = node.children
        told, *place = self.objects([person])
        to = self.preposition("to", told)
        return [self.verb(zs._k(verb)), self.np(zs._t(thing)),
                zs._tree("pp", [to, told], told), *place]

    def t_say_to_at(self, node: Tree) -> list[Node]:
        """对在餐桌的约翰说时间 → say the time to John at the dining table."""
        owner, recipient, verb, thing = node.children
        return [self.verb(zs._k(verb)), self.np(zs._t(thing)),
                *self.recipient_at([owner], zs._t(recipient))]

    def person_there(self, node: Tree) -> list[Node]:
        """在出口的人 (after 对, 给) → to the person, at the exit (where they are now)."""
        owner, *words = node.children
        person = self.np(zs._tree("np", words, node))
        return [zs._tree("pp", [self.preposition("to", person), person], node),
                self.at(zs._t(owner))]

    def t_say_to_person_at(self, node: Tree) -> list[Node]:
        """对在出口的人说时间 → say the time to the person at the exit."""
        person, verb, thing = node.children
        return [self.verb(zs._k(verb)), self.np(zs._t(thing)), *self.person_there(zs._t(person))]

    def t_ba_to_person_at(self, node: Tree) -> list[Node]:
        """把可乐拿给在书桌的人 → bring the coke to the person at the desk."""
        thing, verb, person = node.children
        return [self.verb(zs._k(verb)), *self.objects([thing]),
                *self.person_there(zs._t(person))]

    def t_verb_headless(self, node: Tree) -> list[Node]:
        """找到一个挥手的 → find a waving (the English refuses it: a gesture is no one)."""
        verb, *quantity, adjective = node.children
        determiner = "a" if quantity else "the"
        at = zs._k(adjective)
        phrase = Meta()  # 一个挥手的: from the quantity to 的, the end of the task
        start = zs._meta(quantity[0]) if quantity else zs._meta(at)
        for key in ("line", "column", "start_pos"):
            setattr(phrase, key, getattr(start, key))
        for key in ("end_line", "end_column", "end_pos"):
            setattr(phrase, key, getattr(node.meta, key))
        phrase.empty = False
        return [self.verb(zs._k(verb)),
                zs._tree("np", [self.determiner(determiner, at), self.word(at)], phrase)]

    def t_from_placed(self, node: Tree) -> list[Node]:
        """从书架上拿薯片左边的东西给我 → fetch me the object at the left of the pringles ….

        The place said before 的 after the thing, where it comes from (from the bookcase) last.
        """
        source, _loc, verb, thing, *recipients = node.children
        return [self.verb(zs._k(verb)), *(self.np(zs._t(r)) for r in recipients),
                *self.objects([thing]), self.pp(zs._t(source), None, "从")]

    # --- nothing and everything -----------------------------------------------------------
    def t_nothing_task(self, node: Tree) -> list[Node]:
        """什么都不要打开 → do not open anything."""
        what, verb = node.children
        anything = zs._tree("nothing", [zs._borrow("NOTHING", "anything", what)], what)
        return [zs._tree("prohibition", [], node), self.verb(zs._k(verb)), anything]

    def everything(self, what: Node) -> Tree:
        """什么都 (in a task) → everything."""
        return zs._tree("something", [zs._borrow("SOMETHING", "everything", what)], what)

    def t_everything_to(self, node: Tree) -> list[Node]:
        """什么都拿给我 → bring me everything (拿给: the verb's, to whom)."""
        what, verb, recipient = node.children
        to = self.preposition("to", recipient)
        return [self.verb(zs._k(verb)), self.everything(what),
                zs._tree("pp", [to, self.np(zs._t(recipient))], recipient)]

    def t_everything_back(self, node: Tree) -> list[Node]:
        """什么都放回去 → put everything back."""
        what, verb = node.children
        return [self.verb(zs._k(verb)), self.everything(what), zs._tree("back", [], node)]

    # --- noun phrases -------------------------------------------------------------------
    def gpsr_np(self, node: Tree) -> Tree:
        """你的名字 → your name; 你的队伍的国家 → the country of your team; 每两个杯子."""
        if node.data == "np_every_number":  # 每两个杯子 → every two cups (the English refuses)
            number = zs._k(node.children[0])
            count = int(number.value) if number.value.isdigit() else self.zh.numbers[number.value]
            words = [self.word(zs._k(c.children[0]) if isinstance(c, Tree) else zs._k(c))
                     for c in node.children[1:] if not (isinstance(c, Token) and c.type == "CL")]
            return zs._tree("counted", [zs._tree("determiner", [zs._borrow("EVERY", "every", node)],
                                                 node),
                                        zs._borrow("INT", str(count), number), *words], node)
        tokens = [zs._k(c.children[0]) if isinstance(c, Tree) else zs._k(c)
                  for c in node.children]
        your = zs._tree("determiner", [zs._borrow("YOUR", "your", node)], node)
        if node.data == "np_your_of":  # 你的队伍的国家: the country of your team
            owner, head = tokens
            return zs._tree("np", [self.determiner("the", head), self.word(head),
                                   zs._tree("of", [zs._tree("np", [your, self.word(owner)],
                                                            owner)], owner)], node)
        return zs._tree("np", [your, *(self.word(t) for t in tokens)], node)

    # --- words --------------------------------------------------------------------------
    def lexical(self, surface: str, at: Node) -> Token:
        """The English word of a Chinese lexicon word the grammar's words stand for (几点: 时间)."""
        entry = self.zh.words.get(surface)
        if entry is None:
            raise self.fail(at, *said_in(self.text, "zh_word_unlisted", word=surface))
        return zs._borrow("WORD", entry.english, at)
