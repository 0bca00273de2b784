"""Which referent a phrase names: pronouns, fixed terms and definite antecedents.

Grammar rule: ``np: PRONOUN -> pronoun`` (method `Referents.pronoun`). What a pronoun
agrees with is lexicon data (``pronouns`` in ``rules/lexicon/core.yaml``): a fixed term
(``me`` → the user), one thing, one person of a gender, or the things named together.
"""

from __future__ import annotations

from lark import Tree

from kejia.grammar._semantics_boxes import BoxBuilder, Mention, as_token
from kejia.grammar.drs import Atom


class Referents(BoxBuilder):
    """Resolves pronouns and definites against the referents named before."""

    def pronoun(self, node: Tree, core: bool) -> Mention:
        """Resolve a pronoun: its fixed term, or the best accessible referent named before.

        A pronoun is never an argument of its own clause ("the box is on it"), agrees in
        gender where that is known, and a plural one ('them') takes the last things named
        together.
        """
        token = as_token(node.children[0])
        pronoun = self.lexicon.pronouns[token.value.lower()]
        if pronoun.term is not None:
            return Mention([self.fixed_referent(pronoun.word)])
        earlier = self.order[:self.clause_start]
        if pronoun.plural:
            for group in reversed(self.groups):
                if all(n in earlier and self.infos[n].accessible for n in group):
                    return Mention(list(group))
            raise self.fail(token, "plural_unresolved", word=token.value)
        person = pronoun.person
        candidates = [self.infos[n] for n in reversed(earlier)
                      if not self.infos[n].term and self.infos[n].person == person
                      and self.infos[n].accessible
                      and self.infos[n].gender in (None, pronoun.gender)]
        candidates.sort(key=lambda info: not info.core)  # objects before places, then latest
        if not candidates:
            things = [self.infos[n] for n in reversed(earlier) if not self.infos[n].term
                      and self.infos[n].accessible and self.infos[n].person != person]
            things.sort(key=lambda info: not info.core)  # objects before places
            if things and person:  # "find a can and follow her": a can is no person
                raise self.mismatch(token, "pronoun_not_person", word=token.value,
                                    thing=self.referent_index[things[0].name].phrase)
            verb = self.left_out_at(token)
            if verb is not None:  # 拿给我: 'it' is not said, 拿 stands for it
                raise self.fail(token, "no_antecedent_left_out", word=token.value,
                                verb=verb.value)
            raise self.fail(token, "no_antecedent_person" if person else "no_antecedent_thing",
                            word=token.value)
        return Mention([candidates[0].name])

    def fixed_referent(self, word: str) -> str:
        """The referent of a fixed term (``me``) or a default name; shared in the sentence."""
        for name in self.order:
            if self.infos[name].head == word and self.infos[name].term:
                return name
        pronoun = self.lexicon.pronouns.get(word)
        if pronoun is not None:
            name = self.new_referent(word, word, term=True)
            self.add(Atom("pronoun", word, (name,), pronoun.source))
            return name
        entry = self.lexicon.names[word]
        name = self.new_referent(entry.word, word, person=True)
        self.add(Atom("name", word, (name,), entry.source))
        return name

    def antecedent(self, key: str, adjectives: list[str], of: str | None,
                   any_of: bool = False) -> str | None:
        """The latest accessible referent with this head (and these adjectives)."""
        for name in reversed(self.order):
            info = self.infos[name]
            if info.head != key or not set(adjectives) <= info.adjectives:
                continue
            if not info.accessible or name in self.siblings:
                continue
            if any_of or of is None or info.of == of:
                return name
        return None
