"""From LSNL parse trees to DRSs: KeJia's semantic analysis.

The builder walks a sentence left to right, introducing a discourse referent for
each noun phrase and resolving, within the sentence, pronouns (``it`` → the last
thing named as an object) and definite descriptions (``the board`` → the board
already mentioned). ``not``, ``nothing`` and ``if`` open sub-boxes. Verbs fill
their roles by the frames in the lexicon.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field

from lark import Token, Tree

from kejia.grammar.drs import (
    DRS,
    Atom,
    AtomKind,
    Box,
    Condition,
    Happening,
    Implication,
    Negation,
    Referent,
)
from kejia.grammar.drs import Task as TaskCondition
from kejia.grammar.errors import KindMismatchError, MissingRoleError, SemanticError, caret
from kejia.grammar.lexicon import Lexicon, Name, Noun, Sense, Verb

_DEFINITE = {"the", "your", "my"}
MAX_REFERENTS = 60  # and a sentence must not make thousands of them by coordination
MAX_COUNT = 20  # "two cans" makes a referent per can; a sentence must not make millions
_NP_RULES = {"np", "counted", "other", "bare", "pronoun", "nothing", "something", "how_many",
             "what_is", "what_it", "about"}


@dataclass
class _Info:
    """What the builder knows of a referent, for anaphora and attachment."""

    name: str
    head: str | None
    person: bool = False
    core: bool = False
    term: bool = False
    adjectives: frozenset[str] = frozenset()
    of: str | None = None
    accessible: bool = True  # False under 'not'/'nothing' (DRT accessibility)
    gender: str | None = None


@dataclass
class _Scope:
    referents: list[Referent] = field(default_factory=list)
    conditions: list[Condition] = field(default_factory=list)

    def box(self) -> Box:
        return Box(tuple(self.referents), tuple(self.conditions))


@dataclass
class _Mention:
    """The referents one noun phrase denotes (several for "two cans")."""

    names: list[str]
    negative: bool = False  # "nothing", "no can"
    trailing: list[Token] = field(default_factory=list)
    definite: bool = True  # "the can", "Jim" (not "a can", "two cans": those are new)


class SentenceBuilder:
    """Builds the DRS of one sentence."""

    def __init__(self, lexicon: Lexicon, text: str, tree: Tree, start: int = 0) -> None:
        self.lexicon = lexicon
        self.text = text
        self.tree = tree
        self.infos: dict[str, _Info] = {}
        self.order: list[str] = []
        self.scopes: list[_Scope] = [_Scope()]
        self.referent_index: dict[str, Referent] = {}
        self.start = start
        self.new: list[str] = []
        self.clause_start = 0  # referents from here on belong to the clause being built
        self.groups: list[list[str]] = []  # things named together: "two cans", "X and Y"
        self.siblings: set[str] = set()  # conjuncts a definite must not resolve to
        self.indefinites: dict[str, list[str]] = {}  # head noun → its indefinite referents
        self.previous_theme: tuple[str, ...] = ()  # the theme of the task before
        self.mood = "command" if tree.data == "commands" else "other"

    # --- scopes -------------------------------------------------------------------
    @property
    def scope(self) -> _Scope:
        """The scope being built: the innermost open box."""
        return self.scopes[-1]

    @contextmanager
    def sub_box(self, negated: bool = True) -> Iterator[_Scope]:
        """Collect what is built inside into a new box (for not / nothing / if).

        Referents introduced under a negation are not accessible to later pronouns.
        """
        self.scopes.append(_Scope())
        first = len(self.order)
        try:
            yield self.scope
        finally:
            self.scopes.pop()
            if negated:
                for name in self.order[first:]:
                    self.infos[name].accessible = False

    @contextmanager
    def negation(self, negated: bool) -> Iterator[None]:
        """Build inside ``not`` when `negated` (the box becomes a Negation), else in place."""
        if not negated:
            yield
            return
        with self.sub_box() as inner:
            yield
        self.add(Negation(inner.box()))

    def relate(self, prep: str, subjects: list[str], targets: list[str], claim: bool) -> None:
        """``prep(subject, target)`` for each pair, e.g. on(can, table)."""
        source = self.lexicon.prepositions[prep].source
        for subject in subjects:
            for target in targets:
                self.add(Atom("relation", prep, (subject, target), source, claim))

    def add(self, condition: Condition) -> None:
        """Add a condition to the box being built."""
        self.scope.conditions.append(condition)

    def new_referent(self, phrase: str, head: str | None, definite: bool = False,
                     **info: object) -> str:
        """Introduce a fresh referent ``xN`` in the current box; return its name."""
        if len(self.order) >= MAX_REFERENTS:
            raise self.fail(self.tree, f"this sentence names more than {MAX_REFERENTS} things",
                            "split it into several sentences")
        name = f"x{len(self.order) + 1}"
        referent = Referent(name, phrase, definite)
        self.scope.referents.append(referent)
        self.referent_index[name] = referent
        self.infos[name] = _Info(name, head, **info)  # type: ignore[arg-type]
        self.order.append(name)
        return name

    # --- errors -------------------------------------------------------------------
    def fail(self, node: Tree | Token, message: str, hint: str = "") -> SemanticError:
        """A semantic error at the node, with its source line and a caret under its words."""
        line, column, width = _position(node)
        return SemanticError(message, line=line, column=column, hint=hint, width=width,
                             context=caret(self.text, line, column, width))

    def words_of(self, node: Tree | Token) -> str:
        """The words of the sentence a node covers, with spacing normalised."""
        if isinstance(node, Token):
            return str(node.value)
        meta = node.meta
        if getattr(meta, "empty", True):
            return ""
        return " ".join(self.text[meta.start_pos:meta.end_pos].split())

    # --- sentences ------------------------------------------------------------------
    def build(self) -> DRS:
        """The DRS of the sentence: its mood, kind, box and questioned referent."""
        node = self.tree
        kind, mood, questioned = "state", "assertion", None
        if node.data == "statement" and node.children[0].data == "norm":
            mood, kind = "conditional", "rule"  # a rule without 'if': at every time
            self.norm(node.children[0])
        elif node.data == "statement":
            clause = node.children[0]
            self.clause(clause, claim=True)
            if clause.data == "existential":
                kind = "existence"
        elif node.data in ("rule_after", "rule_before"):
            mood, kind = "conditional", "rule"
            self.conditional(node)
        elif node.data == "commands":
            mood, kind = "command", "task"
            self.commands(node)
        else:
            mood = "question"
            kind, questioned = self.question(node)
        line, column, _ = _position(node)
        return DRS(_sentence_text(self.text, node), mood, kind, self.scopes[0].box(),  # type: ignore[arg-type]
                   line, column, questioned, tuple(self.new), dict(self.referent_index))

    def conditional(self, node: Tree) -> None:
        """Build a rule as an implication from its if-clause to its main clause."""
        main, condition = node.children if node.data == "rule_after" else node.children[::-1]
        order = ("main", "condition") if node.data == "rule_after" else ("condition", "main")
        built: dict[str, _Scope] = {}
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
        main = built["main"].conditions
        restrictions = [c for c in main if isinstance(c, Atom) and not c.claim]
        concluded = [c for c in main if not (isinstance(c, Atom) and not c.claim)]
        antecedent = Box(tuple(referents), tuple(restrictions + built["condition"].conditions))
        self.add(Implication(antecedent, Box((), tuple(concluded))))

    def norm(self, node: Tree) -> None:
        """``Nothing may fall.`` / ``The can may not fall.``: it must never happen.

        Built as a conditional with an empty if-clause whose conclusion is negated, so
        the causal module's negative rule makes it a constraint over every time.
        """
        subject, *rest = node.children
        negated = _has(rest, "negation")
        verb_token = _token(rest[-1])
        verb = self.lexicon.verbs[verb_token.value]
        index, sense = _state_sense(verb)
        if sense is None:
            raise self.fail(verb_token, f"'{verb.lemma}' is a task, not something that happens",
                            "say 'Do not …' to forbid a task")
        negative = self.negative_np(subject, negated)
        if negative == negated:
            raise self.fail(node, "'may' is understood in 'may not' and 'nothing may' only",
                            "say what must never happen: 'Nothing may fall.'")
        self.clause_start = len(self.order)
        with self.sub_box(negated=False) as scope:
            mention = self.noun_phrase(subject, core=True)
        restrictions = [c for c in scope.conditions if isinstance(c, Atom)]
        happenings = tuple(Happening(verb.lemma, index, n, sense.source) for n in mention.names)
        never = Negation(Box((), happenings))
        self.add(Implication(Box(tuple(scope.referents), tuple(restrictions)), Box((), (never,))))

    # --- clauses --------------------------------------------------------------------
    def clause(self, node: Tree, claim: bool) -> None:
        """Build a clause by its kind; referents from here on belong to it."""
        self.clause_start = len(self.order)
        handler = getattr(self, f"clause_{node.data}")
        handler(node, claim)

    def clause_copular(self, node: Tree, claim: bool) -> None:
        """Build ``X is …``; negated, or with ``nothing`` as subject, in a negated box."""
        subject, *rest = node.children
        negated = _has(rest, "negation")
        predicate = rest[-1]
        if self.negative_np(subject, negated):  # "nobody is near it": there is nobody near it
            with self.negation(True):
                mention = self.noun_phrase(subject, core=True)
                self.predicate(predicate, mention.names, claim)
            return
        mention = self.noun_phrase(subject, core=True)
        with self.negation(negated):
            self.predicate(predicate, mention.names, claim)

    def predicate(self, node: Tree, subjects: list[str], claim: bool) -> None:
        """Claim a copular predicate of each subject: a place, adjectives or a sort."""
        if node.data == "pred_pp":
            prep, landmark = self.prepositional(node.children[0])
            self.relate(prep, subjects, landmark, claim)
        elif node.data == "pred_adj":
            for token in _tokens(node.children):
                self.adjective_claim(token, subjects, claim)
        else:
            words = [child for child in node.children if isinstance(child, Token)]
            *adjectives, head = words
            noun = self.lexicon.noun(head.value.lower())
            if noun is None or noun.sort is None:
                raise self.fail(head, f"'{head.value}' is not a sort of thing",
                                "say what it is: 'Jim is a person'")
            for subject in subjects:
                self.add(Atom("noun", noun.word, (subject,), noun.source, claim))
            for token in adjectives:
                self.adjective_claim(token, subjects, claim)

    def adjective_claim(self, token: Token, subjects: list[str], claim: bool) -> None:
        """Claim an adjective of each subject; an error if the word is no adjective."""
        word = token.value.lower()
        adjective = self.lexicon.adjectives.get(word)
        if adjective is None:
            kind = "a noun" if self.lexicon.noun(word) else "not an adjective"
            raise self.fail(token, f"'{token.value}' is {kind} here",
                            f"say 'is a {word}'" if kind == "a noun" else "")
        for subject in subjects:
            self.add(Atom("adjective", word, (subject,), adjective.source, claim,
                          "fluent" if adjective.fluent else ""))

    def clause_existential(self, node: Tree, claim: bool) -> None:
        """Build ``there is … <place>``; a negated one goes in a negated box."""
        rest = list(node.children)
        negated = _has(rest, "negation")
        noun_phrase = next(c for c in rest if isinstance(c, Tree) and c.data in _NP_RULES)
        pps = [c for c in rest if isinstance(c, Tree) and c.data == "pp"]
        if not pps:
            raise self.fail(node, "'there is …' needs a place", "say 'there is a can on the table'")
        # Landmarks belong outside the negation: "nothing on the other end OF THE BOARD".
        landmarks = [self.prepositional(pp) for pp in pps]
        negative = self.negative_np(noun_phrase, negated)  # may refuse "not … nothing"
        with self.negation(negated or negative):
            mention = self.noun_phrase(noun_phrase, core=True)
            for prep, targets in landmarks:
                self.relate(prep, mention.names, targets, claim)
        if not (negated or mention.negative) and not mention.definite:
            self.new.extend(mention.names)  # "there is a can …" introduces a new can

    def clause_happening(self, node: Tree, claim: bool, negated: bool | None = None) -> None:
        """Build ``X will (not) <verb>`` with the verb's state sense."""
        subject, *rest = node.children
        negated = _has(rest, "negation") if negated is None else negated
        verb_token = _token(rest[-1])
        if self.negative_np(subject, negated):
            raise self.fail(subject, "'no …' or 'nothing' cannot be the subject of what happens",
                            "say it of any one: 'A can will not fall if …'")
        mention = self.noun_phrase(subject, core=True)
        verb = self.lexicon.verbs[verb_token.value]
        index, sense = _state_sense(verb)
        if sense is None:
            raise self.fail(verb_token, f"'{verb.lemma}' is a task, not something that happens",
                            "a rule's main clause says what happens: 'an object will fall'")
        with self.negation(negated):
            for name in mention.names:
                self.add(Happening(verb.lemma, index, name, sense.source))

    def clause_happening_not(self, node: Tree, claim: bool) -> None:
        """Build ``X does not <verb>``, a negated happening."""
        self.clause_happening(node, claim, negated=True)

    # --- tasks ----------------------------------------------------------------------
    def commands(self, node: Tree) -> None:
        """Build each command with the noun phrases coordinated to it (``and …``)."""
        groups: list[tuple[Tree, list[Tree]]] = []
        for child in node.children:
            if child.data == "command":
                groups.append((child, []))
            else:
                groups[-1][1].append(child)
        for command, extra in groups:
            self.command(command, extra)

    def command(self, node: Tree, coordinated: list[Tree]) -> None:
        """Build a task: the verb sense whose frame the command's phrases fill."""
        self.clause_start = len(self.order)
        negated = _has(node.children, "prohibition")
        verb_token = next(c for c in _tokens(node.children, strict=False) if c.type == "VERB")
        verb = self.lexicon.verbs[verb_token.value]
        mentions: list[_Mention] = []
        phrases: list[tuple[tuple[str, list[str]], Tree]] = []
        preceding: dict[int, list[str]] = {}  # phrase index → the NP just before it
        last: list[str] = []
        for child in node.children:
            if isinstance(child, Tree) and child.data in _NP_RULES:
                mentions.append(self.noun_phrase(child, core=True))
                last = mentions[-1].names
            elif isinstance(child, Tree) and child.data == "pp":
                preceding[len(phrases)] = last
                phrases.append((self.prepositional(child), child))
                last = phrases[-1][0][1]
            elif isinstance(child, Tree) and child.data == "relative":
                if not last:
                    raise self.fail(child, "'which is …' needs a noun phrase before it")
                prep, landmark = self.prepositional(_tree(child.children[-1]))
                self.describe(last, prep, landmark)
        if coordinated:
            if not mentions:
                raise self.fail(coordinated[0], f"'{verb.lemma}' has no object to add this to")
            self.siblings = set(mentions[-1].names)  # "the red can and the can": two cans
            for extra in coordinated:
                names = self.noun_phrase(extra, core=True).names
                mentions[-1].names.extend(names)
                self.siblings.update(names)
            self.siblings = set()
            self.groups.append(list(mentions[-1].names))
        index, sense, roles, modifiers = self.choose_sense(verb, verb_token, mentions, phrases)
        self.check_kinds(verb, sense, roles, node)
        for modifier in modifiers:
            self.describe(preceding[phrases.index(modifier)], *modifier[0])
        phrase = self.words_of(node)
        self.add(TaskCondition(verb.lemma, index, roles, sense.source, negated, phrase))
        theme = dict(roles).get("theme", ())
        if theme and all(self.infos[n].core and not self.infos[n].term for n in theme):
            self.previous_theme = theme

    def choose_sense(
        self, verb: Verb, token: Token, mentions: list[_Mention],
        phrases: list[tuple[tuple[str, list[str]], Tree]],
    ) -> tuple[int, Sense, tuple[tuple[str, tuple[str, ...]], ...], list]:
        """The task sense whose frame the phrases fill, its roles and leftover phrases.

        When several senses fit, the one that uses most phrases wins, then the one whose
        phrases come first ("put the book in the box on the table": into the box, and the
        box is on the table).
        """
        fits = []
        for index, sense in enumerate(verb.senses):
            slots = [slot for slot in sense.frame if not slot.prep]
            if not sense.goals or len(slots) != len(mentions):
                continue
            unused = list(phrases)
            roles: dict[str, tuple[str, ...]] = {
                slot.role: tuple(m.names) for slot, m in zip(slots, mentions, strict=True)}
            used = []
            for slot in (s for s in sense.frame if s.prep):
                match = next((p for p in unused if p[0][0] == slot.prep), None)
                if match is None:
                    break
                used.append(phrases.index(match))
                unused.remove(match)
                roles[slot.role] = tuple(match[0][1])
            else:
                fits.append((sorted(used), index, sense, roles, unused))
        if fits:
            # Most phrases used, then the earliest ones, then the lexicon's order.
            _, index, sense, roles, unused = min(fits, key=lambda f: (-len(f[0]), f[0], f[1]))
            for role, words in sense.defaults:
                if role not in roles:
                    roles[role] = self.default_filler(words.split("|"))
            return index, sense, tuple(roles.items()), unused
        missing = self.missing_role(verb, mentions, phrases)
        if missing is not None:
            error = MissingRoleError(
                f"'{verb.lemma}' needs {missing[0]}: {missing[1]}", line=token.line or 0,
                column=token.column or 0, width=len(token.value),
                context=caret(self.text, token.line or 0, token.column or 0, len(token.value)),
                hint="say it in the sentence, or answer the question")
            error.question = missing[1]
            raise error
        frames = "; ".join(
            " ".join([verb.lemma, *(str(slot) for slot in s.frame)]) for s in verb.senses
            if s.goals) or "none (it is not a task)"
        raise self.fail(token, f"'{verb.lemma}' does not fit here: {len(mentions)} object(s)"
                        + (f" and {', '.join(p[0][0] for p in phrases)}" if phrases else ""),
                        f"the lexicon gives: {frames}")

    def check_kinds(self, verb: Verb, sense: Sense,
                    roles: tuple[tuple[str, tuple[str, ...]], ...], node: Tree) -> None:
        """Refuse a term where a role needs a thing in the world, naming the mismatch.

        "Find the waving": a gesture is no thing to find.
        """
        for role, names in roles:
            kinds = sense.kinds_of(role)
            for name in names:
                info = self.infos[name]
                if kinds and info.term and info.head not in self.lexicon.pronouns:
                    noun = self.lexicon.nouns.get(info.head or "")
                    what = (noun.term or "").split("(")[0] if noun else "a word"
                    need = " or ".join({"object": "a thing", "person": "a person",
                                        "place": "a place"}[k] for k in kinds)
                    line, column, width = _position(node)
                    raise KindMismatchError(
                        f"'{self.referent_index[name].phrase}' is a {what}, but "
                        f"'{verb.lemma}' needs {need} as its {role}", line=line, column=column,
                        width=width, context=caret(self.text, line, column, width))

    def missing_role(self, verb: Verb, mentions: list[_Mention],
                     phrases: list[tuple[tuple[str, list[str]], Tree]]
                     ) -> tuple[str, str] | None:
        """(what is missing, the question to ask) when a sense would fit with one more part."""
        given = {p[0][0] for p in phrases}
        for sense in verb.senses:
            objects = [slot for slot in sense.frame if not slot.prep]
            preps = [slot for slot in sense.frame if slot.prep]
            if not sense.goals or len(objects) < len(mentions):
                continue
            lacking = objects[len(mentions):] + [s for s in preps if s.prep not in given]
            if len(lacking) == 1:
                slot = lacking[0]
                it = " it" if mentions else ""
                ask = {"place": f"Where should I {verb.lemma}{it}?",
                       "recipient": f"Who should I {verb.lemma} it to?",
                       "theme": f"What should I {verb.lemma}?"}.get(slot.role, "")
                needed = {"place": "a place", "recipient": "someone to give it to",
                          "theme": "a thing"}.get(slot.role, slot.role)
                return needed, ask or f"What is the {slot.role}?"
        return None

    def describe(self, described: list[str], prep: str, landmark: list[str]) -> None:
        """A phrase the frame does not name says where the NP before it is, at time 0."""
        for name in described:
            target = self.attachment(name)
            for place in landmark:
                self.add(Atom("relation", prep, (target, place),
                              self.lexicon.prepositions[prep].source))

    def attachment(self, name: str) -> str:
        """The referent a modifier attaches to, following term referents to what they are of."""
        info = self.infos[name]
        while info.term and info.of:
            info = self.infos[info.of]
        return info.name

    def default_filler(self, choices: list[str]) -> tuple[str, ...]:
        """A left-out role: "previous" is the theme of the task before, else a fixed word."""
        for choice in choices:
            if choice == "previous":
                if self.previous_theme:
                    return self.previous_theme
                continue
            return (self.fixed_referent(choice),)
        return (self.fixed_referent(choices[-1]),)

    def fixed_referent(self, word: str) -> str:
        """The referent of a default role such as ``me``; shared within the sentence."""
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

    # --- questions --------------------------------------------------------------------
    def question(self, node: Tree) -> tuple[str, str | None]:
        """Build a where, what/who or yes/no question; return its kind and asked referent."""
        self.clause_start = 0  # a question is one clause: "What is on it?" has no antecedent
        children = list(node.children)
        if node.data != "what_q" and self.negative_np(children[0], False, question=True):
            raise self.fail(children[0], "a question cannot ask about 'nothing' or 'no …'",
                            "ask 'What is on the table?' or 'Is anything on the table?'")
        if node.data == "where_q":
            subject = self.noun_phrase(children[0], core=True)
            if "at" not in self.lexicon.prepositions:
                raise self.fail(node, "'where' needs the preposition 'at' in the lexicon")
            place = self.new_referent("where", None)
            self.relate("at", subject.names, [place], True)
            return "where", place
        if node.data == "what_q":
            wh = _token(children[0])
            person = wh.type == "WHO"
            asked = self.new_referent(str(wh.value).lower(), None, person=person, core=True)
            if person and "person" in self.lexicon.nouns:
                self.add(Atom("noun", "person", (asked,), self.lexicon.nouns["person"].source))
            prep, landmark = self.prepositional(children[-1])
            with self.negation(_has(children, "negation")):
                self.relate(prep, [asked], landmark, True)
            return "what", asked
        # yes/no: "Is the door open?" "Is the book on the table?" "Is anything on it?"
        pps = [c for c in children if isinstance(c, Tree) and c.data == "pp"]
        subject = self.noun_phrase(children[0], core=True, trailing_adjectives=not pps)
        after_not = [c for c in children if isinstance(c, Token)]
        if after_not:  # "Is the door not open?"
            subject.trailing = after_not
        with self.negation(_has(children, "negation")):
            if pps:
                prep, landmark = self.prepositional(pps[0])
                self.relate(prep, subject.names, landmark, True)
            elif subject.trailing:
                for token in subject.trailing:
                    self.adjective_claim(token, subject.names, True)
            else:
                raise self.fail(children[0], "a yes/no question needs what to check",
                                "ask 'Is the door open?' or 'Is the book on the table?'")
        return "yesno", None

    # --- noun phrases -----------------------------------------------------------------
    def prepositional(self, node: Tree) -> tuple[str, list[str]]:
        """The preposition of a prepositional phrase and its noun phrase's referents."""
        prep_token, noun_phrase = _token(node.children[0]), node.children[1]
        mention = self.noun_phrase(noun_phrase, core=False)
        if mention.negative:
            raise self.fail(noun_phrase, "'nothing' cannot follow a preposition here")
        return str(prep_token.value), mention.names

    def noun_phrase(self, node: Tree, core: bool, trailing_adjectives: bool = False) -> _Mention:
        """The mention of a noun phrase, built by the handler for its kind."""
        handler = getattr(self, f"np_{node.data}")
        if node.data in ("np", "counted", "other", "bare"):
            return handler(node, core, trailing_adjectives)
        return handler(node, core)

    def np_pronoun(self, node: Tree, core: bool) -> _Mention:
        """Resolve a pronoun: its fixed term, or the best accessible referent named before.

        A pronoun is never an argument of its own clause ("the box is on it"), agrees in
        gender where that is known, and 'them' takes the last things named together.
        """
        token = _token(node.children[0])
        pronoun = self.lexicon.pronouns[token.value.lower()]
        if pronoun.term is not None:
            return _Mention([self.fixed_referent(pronoun.word)])
        earlier = self.order[:self.clause_start]
        if pronoun.anaphor == "things":
            for group in reversed(self.groups):
                if all(n in earlier and self.infos[n].accessible for n in group):
                    return _Mention(list(group))
            raise self.fail(token, f"'{token.value}' needs several things named before it",
                            "name them, e.g. 'two cans' or 'the book and the cup'")
        person = pronoun.anaphor == "person"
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
                line, column, width = _position(token)
                raise KindMismatchError(
                    f"'{token.value}' needs a person, but "
                    f"'{self.referent_index[things[0].name].phrase}' is a thing",
                    line=line, column=column, width=width,
                    context=caret(self.text, line, column, width))
            raise self.fail(token, f"'{token.value}' has nothing to refer to before it in "
                            "this sentence", "name the " + (
                                "person, e.g. 'Jim'" if person else "thing, e.g. 'the book'"))
        return _Mention([candidates[0].name])

    def np_nothing(self, node: Tree, core: bool) -> _Mention:
        """A referent for ``nothing``/``nobody`` (negative: its box is negated)."""
        return self.quantified(node, core, negative=True)

    def np_something(self, node: Tree, core: bool) -> _Mention:
        """A referent for ``something``/``someone``."""
        return self.quantified(node, core, negative=False)

    def quantified(self, node: Tree, core: bool, negative: bool) -> _Mention:
        """A referent for a quantifier word; a person when the lexicon says so."""
        token = _token(node.children[0])
        quantifier = self.lexicon.quantifiers[token.value.lower()]
        name = self.new_referent(quantifier.word, None, person=quantifier.person, core=core)
        if quantifier.person and "person" in self.lexicon.nouns:
            self.add(Atom("noun", "person", (name,), self.lexicon.nouns["person"].source))
        return _Mention([name], negative=negative, definite=False)

    def negative_np(self, node: Tree, negated: bool, question: bool = False) -> bool:
        """Whether a noun phrase says 'none': nothing, nobody, no can, not … anything.

        'anything' asks for 'not' before it (or a question, where it means something).
        """
        if node.data == "nothing":
            token = _token(node.children[0])
            kind = self.lexicon.quantifiers[token.value.lower()].kind
            if kind == "any" and not negated and not question:
                raise self.fail(token, f"'{token.value}' needs 'not' before it",
                                f"say 'there is not {token.value} …' or 'there is something …'")
            if kind == "none" and negated:
                raise self.fail(token, f"'not' with '{token.value}' is a double negation",
                                "say it without 'not'")
            return kind == "none" or negated
        return _negative_np(node)

    def np_about(self, node: Tree, core: bool) -> _Mention:
        """A term referent for ``something about <pronoun>``, of the pronoun's referent."""
        _something, pronoun_token = _tokens(node.children)
        target = self.np_pronoun(Tree("pronoun", [pronoun_token]), core=False).names[0]
        name = self.new_referent(self.words_of(node), "about", term=True, core=core, of=target)
        self.add(Atom("about", "about", (name, target)))
        return _Mention([name])

    def np_what_is(self, node: Tree, core: bool) -> _Mention:
        """``what X is Y``: a referent for the noun X, of a referent for Y."""
        _what, head_token, of_token = _tokens(node.children)
        of = self.simple_noun(of_token, core=False)
        name = self.simple_noun(head_token, core=core, of=of)
        return _Mention([name])

    def np_what_it(self, node: Tree, core: bool) -> _Mention:
        """``what time is it``: the noun's term ("the time")."""
        _what, head_token, _it = _tokens(node.children)
        return _Mention([self.simple_noun(head_token, core=core)])

    def np_how_many(self, node: Tree, core: bool) -> _Mention:
        """A count term for ``how many <noun> are there <place>``, counted at each landmark."""
        *children, pp = node.children
        word_tokens = _tokens(children)
        words = " ".join(t.value.lower() for t in word_tokens)
        noun = self.lexicon.noun(words)
        if noun is None or noun.sort is None:
            raise self.fail(word_tokens[0], f"'how many {words}': '{words}' is not a sort of thing")
        prep, landmark = self.prepositional(pp)
        name = self.new_referent(self.words_of(node), "count", term=True, core=core)
        for place in landmark:
            self.add(Atom("count", noun.word, (name, place), noun.source, extra=prep))
        return _Mention([name])

    def simple_noun(self, token: Token, core: bool, of: str | None = None) -> str:
        """Introduce a referent for a one-word noun, maybe of another; return its name."""
        noun = self.lexicon.noun(token.value.lower())
        if noun is None:
            raise self.fail(token, f"'{token.value}' is not a noun")
        name = self.new_referent(token.value.lower(), noun.word, term=noun.term is not None,
                                 core=core, of=of)
        self.add(Atom("noun", noun.word, (name,), noun.source))
        if of is not None:
            self.add(Atom("of", noun.word, (name, of), noun.source))
        return name

    def np_np(self, node: Tree, core: bool, trailing: bool = False) -> _Mention:
        """A described noun phrase (also its counted, ``other`` and bare forms)."""
        return self.described(node, core, trailing)

    np_counted = np_other = np_bare = np_np

    def described(self, node: Tree, core: bool, trailing: bool) -> _Mention:
        """A noun phrase with determiner, number, 'other', adjectives, head and 'of'."""
        determiner, count, other = "", 1, False
        words: list[Token] = []
        of_node: Tree | None = None
        for child in node.children:
            if isinstance(child, Tree) and child.data == "determiner":
                determiner = _token(child.children[0]).value.lower()
            elif isinstance(child, Tree) and child.data == "of":
                of_node = child.children[0]
            elif not isinstance(child, Token):
                continue
            elif child.type in ("NUMBER", "INT"):
                count = _number(self.lexicon, child)
                if not 1 <= count <= MAX_COUNT:
                    raise self.fail(child, f"'{child.value}': a number of things must be from 1 "
                                    f"to {MAX_COUNT}", "name fewer things at a time")
            elif child.type in ("OTHER", "ANOTHER"):
                other = True
                determiner = determiner or "a"
            else:
                words.append(child)
        if node.data == "bare" and not determiner:
            determiner = "the"  # names and bare plurals are definite
        negative = determiner == "no"
        adjectives, head, trailing_words = self.split_words(words, node, trailing)
        of = None
        possessor = _possessor(words)
        if possessor is not None:
            of = self.possessor_referent(possessor)
        if of_node is not None:
            of_mention = self.noun_phrase(of_node, core=False)
            of = of_mention.names[0]
        elif determiner in ("your", "my") and possessor is None:
            of = self.owner(words, determiner)
        names = self.introduce(node, head, adjectives, determiner, count, other, core, of)
        if len(names) > 1:
            self.groups.append(list(names))
        definite = determiner in _DEFINITE and count == 1 and not other
        return _Mention(names, negative=negative, trailing=trailing_words, definite=definite)

    def owner(self, words: list[Token], determiner: str) -> str | None:
        """``your name`` is the name of you, ``my name`` of me, for nouns that need 'of'."""
        noun = self.lexicon.noun(" ".join(w.value.lower() for w in words))
        if noun is None or noun.term is None or "Of" not in noun.term:
            return None
        pronoun = "yourself" if determiner == "your" else "me"
        return self.fixed_referent(pronoun) if pronoun in self.lexicon.pronouns else None

    def possessor_referent(self, token: Token) -> str:
        """A referent for the possessor in ``X's``, read as a simple noun."""
        word = token.value.lower()[:-2]
        return self.simple_noun(Token.new_borrow_pos("WORD", word, token), core=False)

    def split_words(
        self, words: list[Token], node: Tree, trailing: bool
    ) -> tuple[list[Token], tuple[str, object, Token], list[Token]]:
        """Adjectives, the head (a noun or name, maybe several words), trailing adjectives."""
        words = [w for w in words if not w.value.lower().endswith("'s")]
        if not words:
            raise self.fail(node, "a noun is missing here")
        ends = [len(words)]
        if trailing:
            ends = list(range(len(words), 0, -1))
        for end in ends:
            for start in range(max(0, end - 4), end):
                phrase = " ".join(w.value.lower() for w in words[start:end])
                entry: object = self.lexicon.noun(phrase) or self.lexicon.names.get(phrase)
                if entry is not None:
                    adjectives, rest = words[:start], words[end:]
                    if rest and not all(w.value.lower() in self.lexicon.adjectives for w in rest):
                        continue
                    return adjectives, (phrase, entry, words[start]), rest
        last = words[-1]
        kind = ("an adjective" if last.value.lower() in self.lexicon.adjectives else
                "a verb" if last.value.lower() in self.lexicon.verbs else "not a noun")
        raise self.fail(last, f"'{last.value}' is {kind}; a noun phrase ends with a noun",
                        "e.g. 'the red can', 'Jim', 'the living room'")

    def introduce(
        self, node: Tree, head: tuple[str, object, Token], adjectives: list[Token],
        determiner: str, count: int, other: bool, core: bool, of: str | None,
    ) -> list[str]:
        """The referents of a described noun phrase: a definite antecedent, or new ones."""
        phrase_text, entry, head_token = head
        adjective_words = []
        for token in adjectives:
            word = token.value.lower()
            if word not in self.lexicon.adjectives:
                what = "a noun" if self.lexicon.noun(word) else "not an adjective"
                raise self.fail(token, f"'{token.value}' is {what}; it cannot describe "
                                f"'{phrase_text}'", f"add '{word} {phrase_text}' as a noun, or "
                                f"say 'the {phrase_text} in the {word}'")
            adjective_words.append(word)
        assert isinstance(entry, Noun | Name)
        is_noun = isinstance(entry, Noun)
        key = entry.word
        person = entry.person if isinstance(entry, Noun) else True
        term = isinstance(entry, Noun) and entry.term is not None
        if of is not None and not is_noun:
            raise self.fail(node, f"'{phrase_text} of …': a name takes no 'of'")
        if determiner in _DEFINITE and count == 1 and not other:
            existing = self.antecedent(key, adjective_words, of)
            if existing is not None:
                return [existing]
        antecedent = None
        if other:
            antecedent = self.antecedent(key, [], None, any_of=True)
            if antecedent is None:
                raise self.fail(node, f"'other {phrase_text}': no {phrase_text} was named "
                                "before it in this sentence")
        phrase = self.words_of(node)
        definite = determiner in _DEFINITE and count == 1 and not other
        names = []
        for _ in range(count):
            name = self.new_referent(phrase, key, definite=definite, person=person, core=core,
                                     term=term, adjectives=frozenset(adjective_words), of=of,
                                     gender=entry.gender)
            names.append(name)
            kind: AtomKind = "noun" if is_noun else "name"
            self.add(Atom(kind, key, (name,), entry.source))
            for word in adjective_words:
                adjective = self.lexicon.adjectives[word]
                self.add(Atom("adjective", word, (name,), adjective.source,
                              extra="fluent" if adjective.fluent else ""))
            if of is not None:
                self.add(Atom("of", key, (name, of), entry.source))
            if antecedent is not None:
                self.add(Atom("distinct", "other", (name, antecedent)))
            if not definite and self.mood == "command":
                # "Give Jim a beer and bring me a beer": two indefinites are two things.
                for earlier in self.indefinites.get(key, []):
                    self.add(Atom("distinct", "another", (name, earlier)))
        if not definite and self.mood == "command":
            self.indefinites.setdefault(key, []).extend(names)
        if len(names) > 1:
            self.add(Atom("ordered", str(count), tuple(names)))
        return names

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


def _token(node: Tree | Token) -> Token:
    """A parse-tree child the grammar guarantees to be a token."""
    assert isinstance(node, Token), node
    return node


def _tree(node: Tree | Token) -> Tree:
    """A parse-tree child the grammar guarantees to be a subtree."""
    assert isinstance(node, Tree), node
    return node


def _tokens(nodes: list, strict: bool = True) -> list[Token]:
    """The token children (all of them must be tokens unless `strict` is False)."""
    if strict:
        return [_token(node) for node in nodes]
    return [node for node in nodes if isinstance(node, Token)]


def _negative_np(node: Tree) -> bool:
    if node.data == "nothing":
        return True
    return any(isinstance(c, Tree) and c.data == "determiner"
               and _token(c.children[0]).value.lower() == "no" for c in node.children)


def _has(children: list, rule: str) -> bool:
    return any(isinstance(c, Tree) and c.data == rule for c in children)


def _state_sense(verb: Verb) -> tuple[int, Sense | None]:
    for index, sense in enumerate(verb.senses):
        if sense.state:
            return index, sense
    return -1, None


def _number(lexicon: Lexicon, token: Token) -> int:
    value = token.value.lower()
    if value.isdigit():
        return int(value) if len(value) <= 6 else MAX_COUNT + 1  # not a count anyone means
    return lexicon.numbers[value]


def _possessor(words: list[Token]) -> Token | None:
    for token in words:
        if token.value.lower().endswith("'s"):
            return token
    return None


def _position(node: Tree | Token) -> tuple[int, int, int]:
    if isinstance(node, Token):
        return node.line or 0, node.column or 0, len(str(node.value))
    meta = node.meta
    if getattr(meta, "empty", True):
        return 0, 0, 0
    width = meta.end_column - meta.column if meta.end_line == meta.line else 1
    return meta.line, meta.column, width


def _sentence_text(text: str, node: Tree) -> str:
    meta = node.meta
    if getattr(meta, "empty", True):
        return text.strip()
    end = meta.end_pos
    rest = text[end:].lstrip()
    tail = rest[0] if rest[:1] in (".", "?", "!") else ""
    return " ".join(text[meta.start_pos:end].split()) + tail


def build_drs(lexicon: Lexicon, text: str, tree: Tree) -> list[DRS]:
    """The DRS of every sentence in a parsed text."""
    return [SentenceBuilder(lexicon, text, sentence).build() for sentence in tree.children]
