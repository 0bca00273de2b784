"""Every, each, all: which sentences can say them, and "where it belongs".

"Put every cup in the dishwasher." is a goal over all the cups; "Every cup is on the table."
a claim about each. A universal reading is given only where it is one thing to plan or to
know: the other things the sentence names with it must be one thing each (``the table``,
``me``, ``the kitchen``) or fixed by it (where *it* belongs). Everything else is refused
here, at the words, with what to say instead: an indefinite beside it ("every cup on a
table": one table, or one each?), a question, an if-rule, a prohibition, a negated claim
("Every cup is not on the table": none, or not all?), and verbs whose goal holds at some
time only ("Grasp every cup").
"""

from __future__ import annotations

from lark import Token, Tree

from kejia.grammar._semantics_boxes import BoxBuilder, as_token, has_child
from kejia.grammar.drs import Atom, Task

_BELONGS = "belongs"  # the atom of a thing and its place: belongs(O,F) in the world


class Universals(BoxBuilder):
    """Checks where 'every' may stand, and builds the place a thing belongs at."""

    def belongs_place(self, node: Tree | Token, things: list[str]) -> list[str]:
        """``where it belongs`` (or ``back`` for a thing): the place the world gives it."""
        if len(things) != 1:
            raise self.fail(node, "belongs_one_thing")
        pronouns = [c for c in getattr(node, "children", ()) if isinstance(c, Token)]
        if pronouns and pronouns[0].value.lower() not in ("it",):
            raise self.fail(pronouns[0], "belongs_pronoun", word=pronouns[0].value)
        place = self.new_referent("where it belongs", None)
        self.add(Atom("belongs", _BELONGS, (things[0], place)))
        return [place]

    def check_universals(self, mood: str) -> None:
        """Refuse a sentence whose 'every' has no reading (see the module docstring)."""
        if not self.universals:
            return
        name, node = next(iter(self.universals.items()))
        word = self._word(node)
        if mood == "question":
            raise self.fail(node, "universal_question", word=word)
        clause = self.tree.children[0] if self.tree.children else self.tree
        norm = isinstance(clause, Tree) and clause.data == "norm"  # "Every cup may not fall."
        if mood == "conditional" and not norm:
            raise self.fail(node, "universal_rule", word=word)
        if norm:
            self._check_companions(name, node, claims=True)
            return
        if mood == "command":
            self._check_tasks()
            return
        if isinstance(clause, Tree) and clause.data == "existential":
            raise self.fail(node, "universal_there_is", word=word,
                            capitalised=word.capitalize())
        if isinstance(clause, Tree) and clause.data == "copular" \
                and has_child(clause.children, "negation"):
            raise self.fail(node, "universal_not", word=word)
        self._check_companions(name, node, claims=True)

    def _check_tasks(self) -> None:
        tasks = [c for c in self.scope.conditions if isinstance(c, Task)]
        for name, node in self.universals.items():
            word = self._word(node)
            mine = [t for t in tasks if name in {r for _, refs in t.roles for r in refs}]
            if any(t.negated for t in mine):
                raise self.fail(node, "universal_prohibition", word=word)
            for task in mine:
                sense = self.lexicon.verbs[task.verb].senses[task.sense]
                if sense.time == "any":
                    raise self.fail(node, "universal_any_time", verb=task.verb, word=word)
            self._check_companions(name, node, claims=False)

    def _check_companions(self, name: str, node: Tree | Token, claims: bool) -> None:
        """The things named with a universal are one thing each, or fixed by it."""
        word = self._word(node)
        links = [c for c in self.scope.conditions if isinstance(c, Atom) and len(c.args) > 1
                 and (claims or not c.claim)]
        tasks = [c for c in self.scope.conditions if isinstance(c, Task)
                 and name in {r for _, refs in c.roles for r in refs}]
        reached = {name} | {r for t in tasks for _, refs in t.roles for r in refs}
        changed = True
        while changed:
            changed = False
            for link in links:
                if set(link.args) & reached and not set(link.args) <= reached:
                    reached |= set(link.args)
                    changed = True
        fixed = {a.args[1] for a in links if a.kind == _BELONGS}
        for other in sorted(reached - {name} - fixed):
            referent = self.referent_index[other]
            if other in self.universals:
                raise self.fail(node, "universal_two", word=word)
            if not referent.definite and not self.infos[other].term:
                phrase = self.words_of(node)
                raise self.fail(node, "universal_companion", phrase=referent.phrase,
                                said=phrase, noun=referent.phrase.split()[-1])

    def _word(self, node: Tree | Token) -> str:
        """The quantifier word of a universal phrase: every, each, all, everything."""
        if isinstance(node, Token):
            return str(node.value).lower()
        for child in node.children:
            if isinstance(child, Tree) and child.data == "determiner":
                return str(as_token(child.children[0]).value).lower()
            if isinstance(child, Token):
                return str(child.value).lower()
        return "every"
