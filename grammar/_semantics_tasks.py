"""Tasks: a command's verb sense, chosen by the frame its phrases fill, and its roles.

Methods named as the rules of ``lsnl.lark``: `Tasks.commands`, ``command`` (with its
``prohibition``) and ``relative`` ("Francis which is in the bedroom"). The verb frames
are lexicon data (``rules/lexicon/verbs.yaml``); a phrase no frame slot takes says where
the thing before it is.
"""

from __future__ import annotations

from lark import Token, Tree

from kejia.grammar._semantics_boxes import (
    Mention,
    Sentence,
    as_tree,
    has_child,
    tokens_of,
)
from kejia.grammar._semantics_nouns import NP_RULES, NounPhrases
from kejia.grammar._semantics_universal import Universals
from kejia.grammar.drs import Atom
from kejia.grammar.drs import Task as TaskCondition
from kejia.grammar.errors import MissingRoleError
from kejia.grammar.lexicon import Sense, Verb
from kejia.grammar.messages import WORDS

# A prepositional phrase built: (preposition, its landmark referents), and its tree.
Phrase = tuple[tuple[str, list[str]], Tree]
Roles = tuple[tuple[str, tuple[str, ...]], ...]
# A part a task leaves out: its role, what it needs, the question back, what it names.
Missing = tuple[str, str, str, str]


class Tasks(NounPhrases, Universals):
    """Builds the tasks of a command sentence, one per verb."""

    def commands(self, node: Tree) -> Sentence:
        """Build each command with the noun phrases coordinated to it (``and …``)."""
        groups: list[tuple[Tree, list[Tree]]] = []
        whereabouts = [c for c in node.children if c.data == "whereabouts"]
        for child in node.children:
            if child.data == "command":
                groups.append((child, []))
            elif child.data != "whereabouts":
                groups[-1][1].append(child)
        for command, extra in groups:
            self.command(command, extra)
        for clause in whereabouts:
            self.whereabouts(clause)
        return "command", "task", None

    def whereabouts(self, node: Tree) -> None:
        """``…, you can find him at the exit``: where that person is at time 0."""
        modal = next((t for t in tokens_of(node.children, strict=False) if t.type == "WORD"),
                     None)
        if modal is not None and modal.value.lower() != "can":
            raise self.fail(modal, "whereabouts_modal", modal=modal.value)
        *_, found, phrase = node.children
        self.clause_start = len(self.order)
        names = self.noun_phrase(as_tree(found), core=False).names
        prep, landmark = self.pp(as_tree(phrase))
        self.describe(names, prep, landmark)

    def command(self, node: Tree, coordinated: list[Tree]) -> None:
        """Build a task: the verb sense whose frame the command's phrases fill."""
        self.clause_start = len(self.order)
        negated = has_child(node.children, "prohibition")
        verb_token = next(c for c in tokens_of(node.children, strict=False) if c.type == "VERB")
        verb = self.lexicon.verbs[verb_token.value]
        mentions: list[Mention] = []
        phrases: list[Phrase] = []
        preceding: dict[int, list[str]] = {}  # phrase index → the NP just before it
        last: list[str] = []
        for child in node.children:
            if isinstance(child, Tree) and child.data in NP_RULES:
                mentions.append(self.noun_phrase(child, core=True))
                last = mentions[-1].names
            elif isinstance(child, Tree) and child.data == "pp":
                preceding[len(phrases)] = last
                phrases.append((self.pp(child), child))
                last = phrases[-1][0][1]
            elif isinstance(child, Tree) and child.data == "relative":
                self.relative(child, last)
            elif isinstance(child, Tree) and child.data == "belongs":
                phrases.append((("to", self.belongs_place(child, last)), child))
            elif isinstance(child, Tree) and child.data == "back" and self.a_thing(mentions):
                # "Put the cup back": where it belongs, as a thing has no place it was met at
                phrases.append((("to", self.belongs_place(child, mentions[0].names)), child))
            elif isinstance(child, Tree) and child.data == "back":
                phrases.append((("to", self.met_at(child, mentions)), child))
        if coordinated:
            self.coordinate(verb, mentions, coordinated)
        first = next((c for c in node.children if isinstance(c, Tree) and c.data in NP_RULES),
                     None)
        words = [t.value.lower() for t in tokens_of(first.children, strict=False)] \
            if first is not None else []
        index, sense, roles, modifiers = self.choose_sense(verb, verb_token, mentions, phrases,
                                                           words in (["her"], ["him"]))
        self.check_kinds(verb, sense, roles, node)
        self.check_adds_something(verb, verb_token, sense, roles, mentions, phrases)
        for modifier in modifiers:
            self.describe(preceding[phrases.index(modifier)], *modifier[0])
        phrase = self.words_of(node)
        self.add(TaskCondition(verb.lemma, index, roles, sense.source, negated, phrase))
        self.found_where_sent(sense, roles)
        if not any(node.data == "back" for _, node in phrases):  # back: after moving away
            self.check_goes_somewhere(verb, verb_token, sense, roles)
        theme = dict(roles).get("theme", ())
        if theme and all(self.infos[n].core and not self.infos[n].term for n in theme):
            self.previous_theme = theme

    def check_adds_something(self, verb: Verb, token: Token, sense: Sense, roles: Roles,
                             mentions: list[Mention], phrases: list[Phrase]) -> None:
        """"Get the apple from the counter and take it": taking it again adds nothing.

        A task that wants just what the task before it wants, of the same things, must
        have meant one part more (where to take it): that part is asked back.
        """
        wanted = (sense.goals, dict(roles).get("theme", ()))
        before, self.last_wanted = self.last_wanted, wanted
        if before != wanted or not wanted[1]:
            return
        missing = self.missing_role(verb, token, mentions, phrases)
        if missing is not None:
            raise self.missing_error(verb, token, missing)

    def check_goes_somewhere(self, verb: Verb, token: Token, sense: Sense, roles: Roles
                             ) -> None:
        """"Lead Michael from the exit to the exit": he is there, so where to was misheard.

        A task that takes someone or something to a place the command says they are at
        already asks for nothing: where to is asked back, naming the place said twice.
        """
        if "samelocation(Theme,Place)" not in sense.goals:
            return
        filled = dict(roles)
        places = set(filled.get("place", ()))
        for name in filled.get("theme", ()):
            target = self.attachment(name)
            said = [c.args[1] for c in self.scope.conditions if isinstance(c, Atom)
                    and c.kind == "relation" and c.args[0] == target and c.args[1] in places]
            if said:
                it, named = self.named([name])
                pronoun = named if named in ("it", "him", "her", "them") else ""
                subject = self.word(f"subject_{pronoun}") if pronoun else \
                    self.word("subject_name", name=it)
                place = self.referent_index[said[0]].phrase
                question = self.say(token, "ask_elsewhere", verb=verb.lemma, it=it,
                                    place=f"{place[:1].upper()}{place[1:]}",
                                    subject=subject)[0]
                raise self.missing_error(verb, token, ("place", self.word("needs_elsewhere"),
                                                       question, named))

    def found_where_sent(self, sense: Sense, roles: Roles) -> None:
        """"Go to the bookcase, locate the drink": the drink is looked for at the bookcase.

        A role the sense marks `sent`, with no phrase saying where it is, is described as
        at the place the last going task sent the robot to; that task sends it from here on.
        """
        filled = dict(roles)
        for name in (n for role in sense.sent for n in filled.get(role, ())):
            target = self.attachment(name)
            said = any(isinstance(c, Atom) and c.kind == "relation" and c.args[0] == target
                       for c in self.scope.conditions)
            if self.sent_to is not None and not said and not self.infos[target].term:
                self.add(Atom("relation", "at", (target, self.sent_to), sense.source,
                              extra="sent"))
        if "samelocation(agent,Place)" in sense.goals and filled.get("place"):
            self.sent_to = filled["place"][-1]

    def a_thing(self, mentions: list[Mention]) -> bool:
        """Whether a command's first object is a thing, not a person (put it back, or guide)."""
        return bool(mentions) and not any(self.infos[n].person for n in mentions[0].names) \
            and not any(isinstance(c, Atom) and c.kind == "relation"
                        and c.args[0] in mentions[0].names for c in self.scope.conditions)

    def met_at(self, node: Tree, mentions: list[Mention]) -> list[str]:
        """``guide him back``: the place the person was said to be at, at time 0."""
        person = mentions[0].names if mentions else []
        places = [c.args[1] for c in self.scope.conditions if isinstance(c, Atom)
                  and c.kind == "relation" and c.args[0] in person]
        if not places:
            if person:
                raise self.fail(node, "back_no_place",
                                phrase=self.referent_index[person[0]].phrase)
            raise self.fail(node, "back_no_one")
        return places[-1:]

    def relative(self, node: Tree, described: list[str]) -> None:
        """``… which is in the bedroom``: where the thing just named is."""
        if not described:
            raise self.fail(node, "relative_no_np")
        prep, landmark = self.pp(as_tree(node.children[-1]))
        self.describe(described, prep, landmark)

    def coordinate(self, verb: Verb, mentions: list[Mention], coordinated: list[Tree]) -> None:
        """Add the noun phrases after ``and`` to the last object: "the can and the cup"."""
        if not mentions:
            raise self.fail(coordinated[0], "coordinate_no_object", verb=verb.lemma)
        self.siblings = set(mentions[-1].names)  # "the red can and the can": two cans
        for extra in coordinated:
            names = self.noun_phrase(extra, core=True).names
            mentions[-1].names.extend(names)
            self.siblings.update(names)
        self.siblings = set()
        self.groups.append(list(mentions[-1].names))

    def choose_sense(
        self, verb: Verb, token: Token, mentions: list[Mention], phrases: list[Phrase],
        said_person: bool = False,
    ) -> tuple[int, Sense, Roles, list[Phrase]]:
        """The task sense whose frame the phrases fill, its roles and leftover phrases.

        When several senses fit, one whose theme kinds fit the theme wins ("take Alex to
        the exit" guides a person, "take the coke to the exit" carries a thing), then the
        one that uses most phrases, then the one whose phrases come first ("put the book
        in the box on the table": into the box, and the box is on the table).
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
                fits.append((self.misfits(sense, roles), sorted(used), index, sense, roles,
                             unused))
        if fits:
            # Kinds that fit, most phrases used, the earliest ones, the lexicon's order.
            misfit, _, index, sense, roles, unused = min(
                fits, key=lambda f: (f[0], -len(f[1]), f[1], f[2]))
            # "Meet Linda and take her": no sense for a person fits as said, but one
            # lacks just where to; ask that rather than call her the wrong kind. Only for
            # "her"/"him": "Take Alex from the sink and deliver it to me" takes a thing.
            missing = self.missing_role(verb, token, mentions, phrases, fitting=True) \
                if misfit and said_person else None
            if missing is not None:
                raise self.missing_error(verb, token, missing)
            for role, words in sense.defaults:
                if role not in roles:
                    roles[role] = self.default_filler(words.split("|"))
            return index, sense, tuple(roles.items()), unused
        raise self.misfit(verb, token, mentions, phrases)

    def misfits(self, sense: Sense, roles: dict[str, tuple[str, ...]]) -> int:
        """1 when the sense's theme is for things and the theme a person, or the reverse."""
        kinds = sense.kinds_of("theme")
        theme = [self.infos[n] for n in roles.get("theme", ())]
        if not kinds or not theme or any(info.term for info in theme):
            return 0
        wanted = "person" if all(info.person for info in theme) else "object"
        return int(wanted not in kinds)

    def misfit(self, verb: Verb, token: Token, mentions: list[Mention],
               phrases: list[Phrase]) -> Exception:
        """The error for a command no sense fits: a question back when one part is missing."""
        missing = self.missing_role(verb, token, mentions, phrases)
        if missing is not None:
            return self.missing_error(verb, token, missing)
        frames = self.word("frames_and").join(
            " ".join([verb.lemma, *(str(slot) for slot in s.frame)]) for s in verb.senses
            if s.goals) or self.word("frames_none")
        if phrases:
            return self.fail(token, "no_frame_phrases", verb=verb.lemma, count=len(mentions),
                             preps=self.word("preps_and").join(p[0][0] for p in phrases),
                             frames=frames)
        return self.fail(token, "no_frame", verb=verb.lemma, count=len(mentions),
                         frames=frames)

    def check_kinds(self, verb: Verb, sense: Sense, roles: Roles, node: Tree) -> None:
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
                    what = self.word(f"kind_{what}") if f"kind_{what}" in WORDS else what
                    need = self.word("need_or").join(self.word(f"need_{k}") for k in kinds)
                    said = self.word(f"role_{role}") if f"role_{role}" in WORDS else role
                    raise self.mismatch(node, "kind_mismatch",
                                        phrase=self.referent_index[name].phrase, what=what,
                                        verb=verb.lemma, need=need, role=said)

    def missing_error(self, verb: Verb, token: Token, missing: Missing) -> MissingRoleError:
        """The question back for a missing part, at the verb (its characters: 拿, not 'fetch')."""
        role, needs, question, named = missing
        error = self.error(MissingRoleError, token, "missing_role", verb=verb.lemma,
                           needs=needs, question=question)
        error.question = question
        error.role, error.verb, error.named = role, verb.lemma, named
        return error

    def missing_role(self, verb: Verb, token: Token, mentions: list[Mention],
                     phrases: list[Phrase],
                     fitting: bool = False) -> Missing | None:
        """What is missing when a sense would fit with one more part (`Missing`).

        The role, what it needs, the question to ask and how it names what was said;
        `fitting`: only senses whose theme kind fits the theme (a person, a thing).
        """
        given = {p[0][0] for p in phrases}
        # Senses whose objects the noun phrases fill come first: "Deliver the coke." lacks
        # whom to, not what (the coke is the theme, not someone to give it to).
        for sense in sorted(verb.senses, key=lambda s: sum(not slot.prep for slot in s.frame)
                            != len(mentions)):
            objects = [slot for slot in sense.frame if not slot.prep]
            preps = [slot for slot in sense.frame if slot.prep]
            if not sense.goals or len(objects) < len(mentions):
                continue
            if fitting and self.misfits(sense, {slot.role: tuple(m.names) for slot, m
                                                in zip(objects, mentions, strict=False)}):
                continue
            lacking = objects[len(mentions):] + [s for s in preps if s.prep not in given]
            if len(lacking) == 1:
                slot = lacking[0]
                it, named = self.named(mentions[0].names) if mentions else ("", "")
                to_places = "place" in sense.kinds_of("recipient")
                role = slot.role
                if role == "recipient" and to_places:
                    key = "recipient_place"
                elif role == "place" and it:
                    key = "place_it"
                else:
                    key = role if role in ("place", "recipient", "theme") else "role"
                fields = {"verb": verb.lemma} if key != "role" else {"role": role}
                if key == "place_it":
                    fields["it"] = it
                question = self.say(token, f"ask_{key}", **fields)[0]
                needs = self.word(f"needs_{key.removesuffix('_it')}", **(
                    {"role": role} if key == "role" else {}))
                return role, needs, question, named
        return None

    def object_pronoun(self, names: list[str]) -> str:
        """How a question back names what was said: it, him, her, or the person's name."""
        info = self.infos[names[0]] if len(names) == 1 else None
        if info is None or not info.person:
            return "them" if len(names) > 1 else "it"
        if info.gender in ("male", "female"):
            return "him" if info.gender == "male" else "her"
        phrase = self.referent_index[info.name].phrase
        return phrase if phrase[:1].isupper() else "them"

    def named(self, names: list[str]) -> tuple[str, str]:
        """How a question back names what was said: in the sentence's language, in English.

        English: it, him, her, them, or the person's name (a name is said as it is).
        """
        named = self.object_pronoun(names)
        if named in ("it", "him", "her", "them"):
            return self.word(f"named_{named}"), named
        return named, named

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
