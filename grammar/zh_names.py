"""A world's own names in Chinese sentences, and the refusals of the noun phrases English lacks.

In English a world's ids are words of the sentences about that world
(``workbench/world_words.py``: "Do not open the study door." with a door ``study_door``,
"ball 1" or "ball1" for ``ball1``). A Chinese sentence names them two ways:

- in Latin letters, as the world file spells them (``不要打开study_door。``, ``把ball1给我。``,
  ``把ball 1给我。``): the segmenter takes a run of Latin letters, digits and underscores as
  one word when it is a world's id (``latin_words``);
- a numbered id by its number: ``2号杯子`` and ``杯子2`` are ``cup2`` (``第二个杯子``, the
  ordinal, is ``grammar/zh_semantics.py``'s, as in English "the second cup").

A world's words are those ``transform.ruleset.with_world_words`` adds to the English
lexicon: their source says which id of the world they name, ``world.yaml (thing ball1)``.
The Chinese word then means that English word, so it has its sort and kind.
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from lark import Token, Tree
from lark.tree import Meta

from kejia.grammar.messages import said_in
from kejia.grammar.zh_converter import ZhConverter

if TYPE_CHECKING:
    from kejia.grammar.errors import SemanticError
    from kejia.grammar.lexicon import Lexicon
    from kejia.grammar.zh_lexicon import ZhWord

Node = Tree | Token

# The source with_world_words gives a world's word: "FILE (KIND ID)".
_WORLD_SOURCE = re.compile(r"\((?:place|person|thing) ([a-z][a-z0-9_]*)\)\Z")
# A run of Latin letters in a Chinese sentence: an id, maybe its number after a space (ball 1).
LATIN = re.compile(r"[A-Za-z][A-Za-z0-9_]*(?: +[0-9]+(?![0-9A-Za-z_]))?")


def latin_words(lexicon: Lexicon) -> dict[str, ZhWord]:
    """The world's ids the English lexicon holds, each as the Chinese word of its Latin spelling.

    ``study_door`` → the noun "study door" (N), ``zoe`` → the name "zoe" (NAME).
    """
    from kejia.grammar.zh_lexicon import ZhWord

    words: dict[str, ZhWord] = {}
    for table, category in ((lexicon.nouns, "N"), (lexicon.names, "NAME")):
        for english, entry in table.items():
            match = _WORLD_SOURCE.search(entry.source)
            if match is None or match[1] != english.replace(" ", "_"):
                continue  # the lexicon's own word, or "the second shelf" for shelf2
            words[match[1]] = ZhWord(match[1], category, english, entry.source)
    return words


def latin_key(run: str) -> str:
    """The id a Latin run spells: lower case, ``ball 1`` as ``ball1``."""
    return re.sub(r" +", "", run).lower()


def numbered_word(lexicon: Lexicon, noun: str, number: int) -> str | None:
    """The English word of the world's id numbered `number` of sort `noun` (cup, 2 → "cup2")."""
    for word in (f"{noun}{number}", f"{noun} {number}"):
        entry = lexicon.nouns.get(word)
        if entry is not None:
            return word
    return None


class ZhNames(ZhConverter):
    """The conversions of ``ToEnglish`` for the world's names and the refused noun phrases.

    Mixed into ``grammar.zh_semantics.ToEnglish``, which gives ``zh``, ``text``, ``np``,
    ``word``, ``entry``, ``determiner`` and ``fail``.
    """

    def numbered(self, node: Tree, number: Token, head: Token, described: bool) -> Tree:
        """2号杯子, 杯子2 → cup2: the world's id of that sort and number ("the cup2")."""
        count = int(number.value) if number.value.isdigit() else self.zh.numbers[number.value]
        noun = self.entry(head).english
        said = self.said(node)
        word = numbered_word(self.zh.lexicon, noun, count)
        if word is None or described:
            ident = f"{noun.replace(' ', '_')}{count}"
            key = "zh_numbered_unknown" if word is None else "zh_numbered_described"
            raise self.fail(node, *said_in(self.text, key, said=said, ident=ident,
                                           head=head.value, count=count))
        return Tree("np", [self.determiner("the", number),
                           Token.new_borrow_pos("WORD", word, head)], node.meta)

    def said(self, node: Node) -> str:
        """The Chinese characters a node spans."""
        if isinstance(node, Token):
            return str(node.value)
        return self.text[node.meta.start_pos:node.meta.end_pos]

    # --- noun phrases English has no counterpart of ------------------------------------
    def c_relative_claim(self, node: Tree, children: list[Node]) -> Tree:
        """桌子上的罐子是红色的, 在厨房里的人是吉姆, 我给你的书在桌子上: refused.

        The English LSNL refuses "The can which is on the table is red.": a relative clause
        is said in a task only ("Put the can which is on the table on the shelf.").
        """
        subject = children[0]
        assert isinstance(subject, Tree)
        if subject.data == "np_done":
            raise self.done(subject)
        thing = subject.children[-1]
        assert isinstance(thing, Tree)
        place = self.said(subject)[:-len(self.said(thing))].rstrip("的")
        place = place[1:] if place.startswith("在") else place
        raise self.fail(subject, *said_in(self.text, "zh_relative_claim",
                                          said=self.said(subject), noun=self.noun_of(thing),
                                          thing=self.said(thing), place=place))

    def relative_claim(self, node: Tree) -> Tree:
        """在厨房里的人是吉姆 said as a sentence of its own: refused as c_relative_claim."""
        return self.c_relative_claim(node, list(node.children))

    def done(self, node: Tree) -> SemanticError:
        """我给你的书 (the book I gave you): a thing named by what was done with it."""
        thing = self.said(node).rsplit("的", 1)[-1]
        return self.fail(node, *said_in(self.text, "zh_relative_done", said=self.said(node),
                                        thing=thing))

    def t_relative_task(self, node: Tree) -> list[Node]:
        """把我给你的书放在桌子上, 拿我给你的书: refused (see done)."""
        done = next(c for c in node.children if isinstance(c, Tree) and c.data == "np_done")
        raise self.done(done)

    def noun_of(self, node: Tree) -> str:
        """The English noun of a Chinese noun phrase's head (for messages)."""
        head = node.children[-1]
        if isinstance(head, Token) and head.type in ("N", "NAME"):
            return self.entry(head).english
        return "thing"

    def t_give_noun(self, node: Tree) -> list[Node]:
        """给女人一个瓶子 → give the woman a bottle; 给桌子一个瓶子: refused, say 把…放在桌子上."""
        noun, thing = node.children
        assert isinstance(noun, Token) and isinstance(thing, Tree)
        entry = self.zh.lexicon.noun(self.entry(noun).english)
        if entry is not None and entry.person:
            from kejia.grammar.zh_semantics import _tree

            return [self.grammar_verb("给", node), self.np(_tree("np", [noun], noun)),
                    self.np(thing)]
        raise self.fail(noun, *said_in(self.text, "zh_give_noun", noun=noun.value,
                                       thing=self.said(thing), english=self.entry(noun).english))

    # --- none of a kind ----------------------------------------------------------------
    def no_np(self, node: Tree) -> Tree:
        """罐子 after 没有 → no can; 人 → no person (nobody): only a noun, bare."""
        english = self.np(node, definite=False)
        if english.data != "np" or node.data != "np" or any(
                isinstance(c, Tree) and c.data in ("number", "ordinal", "numbered", "other")
                for c in node.children):
            raise self.fail(node, *said_in(self.text, "zh_none_of_kind", said=self.said(node)))
        determiner = english.children[0]
        assert isinstance(determiner, Tree)
        at = determiner.children[0]
        assert isinstance(at, Token)
        return Tree("np", [self.determiner("no", at), *english.children[1:]], english.meta)

    def c_exists_no(self, node: Tree, children: list[Node]) -> Tree:
        """桌子上没有罐子 → There is no can on the table. 厨房里没有人: nobody."""
        place, loc, thing = children
        assert isinstance(place, Tree) and isinstance(loc, Token) and isinstance(thing, Tree)
        return Tree("existential", [self.no_np(thing), self.pp(place, loc, "在")], node.meta)

    def c_none_is(self, node: Tree, children: list[Node]) -> Tree:
        """没有人在厨房里 → Nobody is in the kitchen. 没有罐子是红色的 → No can is red."""
        thing, *rest = children
        assert isinstance(thing, Tree)
        if len(rest) == 1 and isinstance(rest[0], Token):  # 是…的
            adjective = rest[0]
            predicate = Tree("pred_adj", [self.word(adjective)], _meta_of(adjective))
        else:
            landmark = rest[0]
            assert isinstance(landmark, Tree)
            loc = rest[1] if len(rest) > 1 else None
            pp = self.pp(landmark, loc if isinstance(loc, Token) else None, "在")
            predicate = Tree("pred_pp", [pp], pp.meta)
        return Tree("copular", [self.no_np(thing), predicate], node.meta)

    def c_none_may(self, node: Tree, children: list[Node]) -> Tree:
        """没有罐子能掉下来 → No can may fall."""
        thing, verb = children
        assert isinstance(thing, Tree) and isinstance(verb, Token)
        return Tree("norm", [self.no_np(thing), self.word(verb, "VERB")], node.meta)

    def c_none_will(self, node: Tree, children: list[Node]) -> Tree:
        """没有罐子会掉下来 → No can will fall."""
        thing, verb = children
        assert isinstance(thing, Tree) and isinstance(verb, Token)
        return Tree("happening", [self.no_np(thing), self.word(verb, "VERB")], node.meta)

    def c_nothing_is(self, node: Tree, children: list[Node]) -> Tree:
        """什么都不在桌子上 → Nothing is on the table."""
        what, _negation, landmark, *loc = children
        assert isinstance(what, Token) and isinstance(landmark, Tree)
        place = loc[0] if loc and isinstance(loc[0], Token) else None
        pp = self.pp(landmark, place, "在")
        nothing = Tree("nothing", [Token.new_borrow_pos("NOTHING", "nothing", what)],
                       _meta_of(what))
        return Tree("copular", [nothing, Tree("pred_pp", [pp], pp.meta)], node.meta)


def _meta_of(token: Token) -> Meta:
    """A tree's meta spanning one token (its line, column and position)."""
    meta = Meta()
    meta.line, meta.column = token.line or 0, token.column or 0
    meta.end_line, meta.end_column = token.end_line or 0, token.end_column or 0
    meta.start_pos, meta.end_pos = token.start_pos or 0, token.end_pos or 0
    meta.empty = False
    return meta
