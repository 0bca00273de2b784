"""Noun phrases: the referents a phrase introduces or names again, with their restrictions.

One method per alternative of the grammar's ``np`` and ``object`` rules, named as the
rule's alias in ``lsnl.lark``: `NounPhrases.np` (also ``counted``, ``other``, ``bare``),
``pronoun`` (in ``_semantics_referents``), ``nothing``, ``something``, ``how_many``,
``what_is``, ``what_it``, ``about``; and ``pp`` for ``pp: PREP np``. A definite
(``the can``) names the can mentioned before if there is one, else a new referent.
"""

from __future__ import annotations

from lark import Token, Tree

from kejia.grammar._semantics_boxes import Mention, as_token, as_tree, tokens_of
from kejia.grammar._semantics_referents import Referents
from kejia.grammar.drs import Atom, AtomKind
from kejia.grammar.lexicon import Lexicon, Name, Noun

MAX_COUNT = 20  # "two cans" makes a referent per can; a sentence must not make millions
_DEFINITE = {"the", "your", "my"}
_DESCRIBED = ("np", "counted", "other", "bare")
# The rules whose tree is a noun phrase (an argument of a verb or a copula).
NP_RULES = {*_DESCRIBED, "pronoun", "nothing", "something", "how_many", "how_many_are",
            "which_np", "what_is", "what_it", "about"}


class NounPhrases(Referents):
    """Builds the mention of each noun phrase, by the rule that parsed it."""

    def noun_phrase(self, node: Tree, core: bool, trailing_adjectives: bool = False) -> Mention:
        """The mention of a noun phrase, built by the method named as its rule.

        `core` phrases are what the sentence is about (not a landmark after a preposition).
        """
        handler = getattr(self, node.data)
        if node.data in _DESCRIBED:
            return handler(node, core, trailing_adjectives)
        return handler(node, core)

    def pp(self, node: Tree) -> tuple[str, list[str]]:
        """The preposition of a prepositional phrase and its noun phrase's referents."""
        prep_token, noun_phrase = as_token(node.children[0]), node.children[1]
        mention = self.noun_phrase(noun_phrase, core=False)
        if mention.negative:
            raise self.fail(noun_phrase, "nothing_after_prep")
        return str(prep_token.value), mention.names

    # --- quantifier words ---------------------------------------------------------------
    def nothing(self, node: Tree, core: bool) -> Mention:
        """A referent for ``nothing``/``nobody`` (negative: its box is negated)."""
        return self.quantified(node, core, negative=True)

    def something(self, node: Tree, core: bool) -> Mention:
        """A referent for ``something``/``someone``."""
        return self.quantified(node, core, negative=False)

    def quantified(self, node: Tree, core: bool, negative: bool) -> Mention:
        """A referent for a quantifier word; a person when the lexicon says so."""
        token = as_token(node.children[0])
        quantifier = self.lexicon.quantifiers[token.value.lower()]
        name = self.new_referent(quantifier.word, None, person=quantifier.person, core=core)
        if quantifier.person and "person" in self.lexicon.nouns:
            self.add(Atom("noun", "person", (name,), self.lexicon.nouns["person"].source))
        if quantifier.kind == "every":  # "everything": each thing
            self.universal(node, token.value, core, [name])
        return Mention([name], negative=negative, definite=False)

    def universal(self, node: Tree, word: str, core: bool, names: list[str]) -> None:
        """Mark the referents of "every cup", "all the cans", "everything" as each of them.

        Only what a task acts on or a claim is about may be every one; "the cup on every
        table" or "every two cans" has no reading the planner could be given.
        """
        if not core:
            raise self.fail(node, "universal_not_core", word=word)
        if len(names) != 1:
            raise self.fail(node, "universal_counted", word=word)
        for name in names:
            self.make_universal(name, node)

    def universal_word(self, determiner: str) -> bool:
        """Whether a determiner means each of them (every, each, all: lexicon kind every)."""
        quantifier = self.lexicon.quantifiers.get(determiner)
        return quantifier is not None and quantifier.kind == "every"

    def negative_np(self, node: Tree, negated: bool, question: bool = False) -> bool:
        """Whether a noun phrase says 'none': nothing, nobody, no can, not … anything.

        'anything' asks for 'not' before it (or a question, where it means something).
        """
        if node.data == "nothing":
            token = as_token(node.children[0])
            kind = self.lexicon.quantifiers[token.value.lower()].kind
            if kind == "any" and not negated and not question:
                raise self.fail(token, "any_needs_not", word=token.value)
            if kind == "none" and negated:
                raise self.fail(token, "double_negation", word=token.value)
            return kind == "none" or negated
        return any(isinstance(c, Tree) and c.data == "determiner"
                   and as_token(c.children[0]).value.lower() == "no" for c in node.children)

    # --- terms to talk about ------------------------------------------------------------
    def about(self, node: Tree, core: bool) -> Mention:
        """A term referent for ``something about <pronoun>``, of the pronoun's referent."""
        _something, pronoun_token = tokens_of(node.children)
        target = self.pronoun(Tree("pronoun", [pronoun_token]), core=False).names[0]
        name = self.new_referent(self.words_of(node), "about", term=True, core=core, of=target)
        self.add(Atom("about", "about", (name, target)))
        return Mention([name])

    def what_is(self, node: Tree, core: bool) -> Mention:
        """``what X is Y``: a referent for the noun X, of a referent for Y."""
        _what, head_token, of_token = tokens_of(node.children)
        of = self.simple_noun(of_token, core=False)
        name = self.simple_noun(head_token, core=core, of=of)
        return Mention([name])

    def what_it(self, node: Tree, core: bool) -> Mention:
        """``what time is it``: the noun's term ("the time")."""
        _what, head_token, _it = tokens_of(node.children)
        return Mention([self.simple_noun(head_token, core=core)])

    def how_many(self, node: Tree, core: bool) -> Mention:
        """A count term for ``how many <noun> are there <place>``, counted at each landmark."""
        *children, pp = node.children
        word_tokens = tokens_of(children)
        words = " ".join(t.value.lower() for t in word_tokens)
        noun = self.lexicon.noun(words)
        if noun is None or noun.sort is None:
            raise self.fail(word_tokens[0], "how_many_not_sort", words=words)
        prep, landmark = self.pp(pp)
        name = self.new_referent(self.words_of(node), "count", term=True, core=core)
        for place in landmark:
            self.add(Atom("count", noun.word, (name, place), noun.source, extra=prep))
        return Mention([name])

    def how_many_are(self, node: Tree, core: bool) -> Mention:
        """``how many people in the kitchen are women|sitting``: count those of the sort.

        The words after the copula name the sort counted (a plural noun, or a pose such
        as 'sitting' that the lexicon also lists as a noun); the words before it say what
        they are among (people), and must be a sort too.
        """
        pp_index = next(i for i, c in enumerate(node.children)
                        if isinstance(c, Tree) and c.data == "pp")
        among = tokens_of(node.children[:pp_index])
        counted = tokens_of(node.children[pp_index + 1:])
        words = " ".join(t.value.lower() for t in counted)
        noun = self.lexicon.noun(words)
        among_words = " ".join(t.value.lower() for t in among)
        if self.lexicon.noun(among_words) is None:
            raise self.fail(among[0], "how_many_not_sort", words=among_words)
        if noun is None or noun.sort is None:
            raise self.fail(counted[0], "count_not_sort", words=words)
        prep, landmark = self.pp(as_tree(node.children[pp_index]))
        name = self.new_referent(self.words_of(node), "count", term=True, core=core)
        for place in landmark:
            self.add(Atom("count", noun.word, (name, place), noun.source, extra=prep))
        return Mention([name])

    def which_np(self, node: Tree, core: bool) -> Mention:
        """``what's the biggest object``, ``which are the three biggest objects``: the things.

        Telling which things they are is telling the things themselves.
        """
        return self.noun_phrase(as_tree(node.children[-1]), core)

    def simple_noun(self, token: Token, core: bool, of: str | None = None) -> str:
        """Introduce a referent for a one-word noun, maybe of another; return its name."""
        noun = self.lexicon.noun(token.value.lower())
        if noun is None:
            raise self.fail(token, "not_a_noun", word=token.value)
        name = self.new_referent(token.value.lower(), noun.word, term=noun.term is not None,
                                 core=core, of=of)
        self.add(Atom("noun", noun.word, (name,), noun.source))
        if of is not None:
            self.add(Atom("of", noun.word, (name, of), noun.source))
        return name

    # --- described noun phrases ---------------------------------------------------------
    def np(self, node: Tree, core: bool, trailing: bool = False) -> Mention:
        """A noun phrase with determiner, number, 'other', adjectives, head and 'of'.

        Also the ``counted``, ``other`` and ``bare`` forms. `trailing` lets adjectives
        follow the head ("Is the door open?").
        """
        determiner, count, other = "", 1, False
        words: list[Token] = []
        of_node: Tree | None = None
        for child in node.children:
            if isinstance(child, Tree) and child.data == "determiner":
                determiner = as_token(child.children[0]).value.lower()
            elif isinstance(child, Tree) and child.data == "of":
                of_node = child.children[0]
            elif not isinstance(child, Token):
                continue
            elif child.type in ("NUMBER", "INT"):
                count = _number(self.lexicon, child)
                if not 1 <= count <= MAX_COUNT:
                    raise self.fail(child, "count_out_of_range", number=child.value,
                                    most=MAX_COUNT)
            elif child.type in ("OTHER", "ANOTHER"):
                other = True
                determiner = determiner or "a"
            else:
                words.append(child)
        if node.data == "bare" and not determiner:
            determiner = "the"  # names and bare plurals are definite
        adjectives, head, trailing_words = self.split_words(words, node, trailing)
        of = self.possessor(words, determiner, of_node)
        names = self.introduce(node, head, adjectives, determiner, count, other, core, of)
        if self.universal_word(determiner):
            self.universal(node, determiner, core, names if not other else [*names, ""])
        if len(names) > 1:
            self.groups.append(list(names))
        definite = determiner in _DEFINITE and count == 1 and not other
        return Mention(names, negative=determiner == "no", trailing=trailing_words,
                       definite=definite)

    counted = other = bare = np

    def possessor(self, words: list[Token], determiner: str, of_node: Tree | None) -> str | None:
        """The referent a noun phrase is of: ``X's``, ``of X``, or ``your``/``my``."""
        of = None
        possessive = next((t for t in words if t.value.lower().endswith("'s")), None)
        if possessive is not None:
            word = possessive.value.lower()[:-2]
            of = self.simple_noun(Token.new_borrow_pos("WORD", word, possessive), core=False)
        if of_node is not None:
            of = self.noun_phrase(of_node, core=False).names[0]
        elif determiner in ("your", "my") and possessive is None:
            of = self.owner(words, determiner)
        return of

    def owner(self, words: list[Token], determiner: str) -> str | None:
        """``your name`` is the name of you, ``my name`` of me, for nouns that need 'of'."""
        noun = self.lexicon.noun(" ".join(w.value.lower() for w in words))
        if noun is None or noun.term is None or "Of" not in noun.term:
            return None
        pronoun = "yourself" if determiner == "your" else "me"
        return self.fixed_referent(pronoun) if pronoun in self.lexicon.pronouns else None

    def split_words(
        self, words: list[Token], node: Tree, trailing: bool
    ) -> tuple[list[Token], tuple[str, object, Token], list[Token]]:
        """Adjectives, the head (a noun or name, maybe several words), trailing adjectives.

        The head whose preceding words are all adjectives wins ("the waving person", where
        'waving' is a noun too). Adjectives the lexicon marks ``after`` may follow the head
        ("a person waving"); with `trailing` (a question) any adjective may, and is returned
        apart as the predicate ("Is the door open?").
        """
        words = self.merge_adjectives([w for w in words if not w.value.lower().endswith("'s")])
        if not words:
            raise self.fail(node, "noun_missing")
        fallback = None
        for end in range(len(words), 0, -1):
            for start in range(max(0, end - 4), end):
                phrase = " ".join(w.value.lower() for w in words[start:end])
                entry: object = self.lexicon.noun(phrase) or self.lexicon.names.get(phrase)
                adjectives, rest = words[:start], words[end:]
                if entry is None or not all(self.may_follow(w, trailing) for w in rest):
                    continue
                head = (phrase, entry, words[start])
                if all(w.value.lower() in self.lexicon.adjectives for w in adjectives):
                    return (adjectives, head, rest) if trailing else (adjectives + rest, head, [])
                fallback = fallback or (adjectives, head, rest)
        if fallback is not None:
            return fallback  # the adjective check names the word that is not one
        described = self.lexicon.adjectives.get(" ".join(w.value.lower() for w in words))
        if described is not None and described.after:  # "find the pointing to the left"
            phrase = " ".join(w.value for w in words)
            raise self.mismatch(words[0], "manner_not_who", phrase=phrase)
        last = words[-1]
        kind = ("adjective" if last.value.lower() in self.lexicon.adjectives else
                "verb" if last.value.lower() in self.lexicon.verbs else "not_noun")
        raise self.fail(last, f"phrase_ends_{kind}", word=last.value)

    def may_follow(self, token: Token, trailing: bool) -> bool:
        """Whether a word may come after the head noun of a phrase."""
        adjective = self.lexicon.adjectives.get(token.value.lower())
        return adjective is not None and (trailing or adjective.after)

    def merge_adjectives(self, words: list[Token]) -> list[Token]:
        """Adjectives of several words ("left most", "raising their left arm") as one token."""
        merged: list[Token] = []
        index = 0
        while index < len(words):
            for size in range(min(5, len(words) - index), 1, -1):
                window = words[index:index + size]
                phrase = " ".join(w.value.lower() for w in window)
                if phrase in self.lexicon.adjectives:
                    merged.append(Token.new_borrow_pos("WORD", phrase, window[0]))
                    index += size
                    break
            else:
                merged.append(words[index])
                index += 1
        return merged

    def introduce(
        self, node: Tree, head: tuple[str, object, Token], adjectives: list[Token],
        determiner: str, count: int, other: bool, core: bool, of: str | None,
    ) -> list[str]:
        """The referents of a described noun phrase: a definite antecedent, or new ones."""
        phrase_text, entry, _head_token = head
        adjective_words = [self.attributive(token, phrase_text) for token in adjectives]
        assert isinstance(entry, Noun | Name)
        if of is not None and not isinstance(entry, Noun):
            raise self.fail(node, "name_of", phrase=phrase_text)
        definite = determiner in _DEFINITE and count == 1 and not other
        if definite:
            existing = self.antecedent(entry.word, adjective_words, of)
            if existing is not None:
                return [existing]
        antecedent = None
        if other:
            antecedent = self.antecedent(entry.word, [], None, any_of=True)
            if antecedent is None:
                raise self.fail(node, "other_unnamed", phrase=phrase_text,
                                said=self.words_of(node))
        phrase = self.words_of(node)
        names = [self.described_referent(phrase, entry, definite, core, adjective_words, of,
                                         antecedent) for _ in range(count)]
        if not definite and self.mood == "command":
            self.indefinites.setdefault(entry.word, []).extend(names)
        if len(names) > 1:
            self.add(Atom("ordered", str(count), tuple(names)))
        return names

    def attributive(self, token: Token, phrase_text: str) -> str:
        """The adjective before a head noun; an error if the word is no adjective."""
        word = token.value.lower()
        if word not in self.lexicon.adjectives:
            what = "noun" if self.lexicon.noun(word) else "not_adjective"
            raise self.fail(token, f"attributive_{what}", word=token.value, lemma=word,
                            phrase=phrase_text)
        return word

    def described_referent(self, phrase: str, entry: Noun | Name, definite: bool, core: bool,
                           adjectives: list[str], of: str | None, other: str | None) -> str:
        """One new referent of a described noun phrase, with its restrictions."""
        key = entry.word
        is_noun = isinstance(entry, Noun)
        name = self.new_referent(phrase, key, definite=definite,
                                 person=entry.person if isinstance(entry, Noun) else True,
                                 core=core, term=isinstance(entry, Noun) and entry.term is not None,
                                 adjectives=frozenset(adjectives), of=of, gender=entry.gender)
        kind: AtomKind = "noun" if is_noun else "name"
        self.add(Atom(kind, key, (name,), entry.source))
        for word in adjectives:
            adjective = self.lexicon.adjectives[word]
            self.add(Atom("adjective", word, (name,), adjective.source,
                          extra="fluent" if adjective.fluent else ""))
        if of is not None:
            self.add(Atom("of", key, (name, of), entry.source))
        if other is not None:
            self.add(Atom("distinct", "other", (name, other)))
        if not definite and self.mood == "command":
            # "Give Jim a beer and bring me a beer": two indefinites are two things.
            for earlier in self.indefinites.get(key, []):
                self.add(Atom("distinct", "another", (name, earlier)))
        return name


def _number(lexicon: Lexicon, token: Token) -> int:
    value = token.value.lower()
    if value.isdigit():
        return int(value) if len(value) <= 6 else MAX_COUNT + 1  # not a count anyone means
    return lexicon.numbers[value]
