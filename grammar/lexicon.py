"""The LSNL vocabulary: words, their categories and their interpretation rules.

A lexicon is data (``rules/lexicon/*.yaml`` and the user's own files). The grammar
uses the categories (which words are verbs, prepositions, numbers); the rule engine
uses the interpretations (sorts, attributes, fluents, verb definitions). Every
entry remembers its source as ``file:line`` so errors and provenance can point at it.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from typing import Any, Literal

from kejia.grammar._yaml import Checker, LineDict
from kejia.grammar.errors import RuleModuleError

IDENTIFIER = re.compile(r"[a-z][a-z0-9_]*\Z")
WORD_FORM = re.compile(r"[a-z][a-z'-]*( [a-z][a-z'-]*)*\Z")
ROLE_NAMES = ("theme", "recipient", "place", "subject")
# Predicates the engine and the planner define; a word must not become one of them.
RESERVED = frozenset({"not", "holds", "occurs", "goal", "answer", "time", "lasttime"})


def identifier(word: str) -> str:
    """The snake_case identifier of a word: ``end table`` → ``end_table``."""
    return re.sub(r"[\s-]+", "_", word.strip().lower()).replace("'", "")


@dataclass(frozen=True)
class Noun:
    """A noun: a sort of the world model, a relational noun, or a term (things to say)."""

    word: str
    sort: str | None
    source: str
    of: str | None = None
    term: str | None = None
    person: bool = False
    gender: str | None = None


@dataclass(frozen=True)
class Adjective:
    """An adjective: a static attribute, or a fluent when actions change it (open, closed)."""

    word: str
    predicate: str
    source: str
    fluent: bool = False
    after: bool = False  # may follow its noun: "a person waving", "a person sitting"
    ranks: str | None = None  # a superlative: the measure it ranks by (weight, position)
    most: bool = False  # the superlative picks the greatest measure (heaviest), else least


@dataclass(frozen=True)
class Name:
    """A proper name: a sort with one member, as in the paper's ``jim(X)``."""

    word: str
    sort: str
    source: str
    gender: str | None = None


@dataclass(frozen=True)
class Preposition:
    """A preposition: its exact fluent, and what it asserts in a description at time 0."""

    word: str
    fluent: str
    locative: str
    source: str


# What an anaphoric pronoun agrees with: one thing (it), one person (him, her: maybe with
# a gender), or the things last named together (them).
Anaphor = Literal["thing", "person", "things"]


@dataclass(frozen=True)
class Pronoun:
    """A pronoun: a fixed term (me → user) or an anaphor, resolved by its agreement."""

    word: str
    source: str
    term: str | None = None
    anaphor: Anaphor | None = None
    gender: str | None = None

    @property
    def person(self) -> bool:
        """Whether it refers to a person (him, her), not a thing."""
        return self.anaphor == "person"

    @property
    def plural(self) -> bool:
        """Whether it refers to several things named together (them)."""
        return self.anaphor == "things"


@dataclass(frozen=True)
class Quantifier:
    """A quantifier word: nothing, anything, something, everything (its kind).

    none (nothing), any (after 'not' or in a question), some (something), every (each
    of them: everything, and the determiners every, each, all).
    """

    word: str
    kind: str
    source: str
    person: bool = False


@dataclass(frozen=True)
class Slot:
    """One place in a verb frame: an object NP (prep None) or a phrase ``prep NP``."""

    role: str
    prep: str | None = None

    def __str__(self) -> str:
        return f"{self.prep} {self.role.upper()}" if self.prep else self.role.upper()


@dataclass(frozen=True)
class Sense:
    """One meaning of a verb: its frame and its definition in the substrate language."""

    frame: tuple[Slot, ...]
    source: str
    goals: tuple[str, ...] = ()
    time: str = "last"
    action: str | None = None
    defaults: tuple[tuple[str, str], ...] = ()
    state: str | None = None
    kinds: tuple[tuple[str, tuple[str, ...]], ...] = ()  # role → kinds of world things
    sent: tuple[str, ...] = ()  # roles found where an earlier task sent the robot
    # "Make the milk hot.": the task whose goal is the state an adjective after the theme
    # names (the sense of another verb with that goal, as heat: hot(Theme))
    result: bool = False

    def kinds_of(self, role: str) -> tuple[str, ...]:
        """The kinds of world things that may fill `role` (empty: any)."""
        return dict(self.kinds).get(role, ())


@dataclass(frozen=True)
class Verb:
    """A verb (possibly several words, ``pick up``) with its senses, tried in order."""

    lemma: str
    senses: tuple[Sense, ...]
    source: str


@dataclass
class Lexicon:
    """All words of the LSNL, keyed by lower-case surface form."""

    nouns: dict[str, Noun] = field(default_factory=dict)
    adjectives: dict[str, Adjective] = field(default_factory=dict)
    names: dict[str, Name] = field(default_factory=dict)
    prepositions: dict[str, Preposition] = field(default_factory=dict)
    pronouns: dict[str, Pronoun] = field(default_factory=dict)
    numbers: dict[str, int] = field(default_factory=dict)
    ordinals: dict[str, int] = field(default_factory=dict)  # second → 2 ("the second table")
    quantifiers: dict[str, Quantifier] = field(default_factory=dict)
    verbs: dict[str, Verb] = field(default_factory=dict)
    plurals: dict[str, str] = field(default_factory=dict)
    # Lexicon files of another language (``language: zh``), as read: (document, source).
    # Their words name entries of this lexicon; kejia.grammar.zh_lexicon compiles them.
    languages: dict[str, list[tuple[LineDict, str]]] = field(default_factory=dict)

    def noun(self, form: str) -> Noun | None:
        """The noun with this surface form (singular or plural)."""
        return self.nouns.get(self.plurals.get(form, form))

    def multiword(self) -> dict[str, list[tuple[tuple[str, ...], str]]]:
        """Verbs, prepositions and adjectives of several words, by first word, longest first.

        Adjectives stay WORD tokens ("pointing to the left" is one adjective).
        """
        table: dict[str, list[tuple[tuple[str, ...], str]]] = {}
        for category, words in (("VERB", self.verbs), ("PREP", self.prepositions),
                                ("WORD", self.adjectives)):
            for word in words:
                parts = tuple(word.split())
                if len(parts) > 1:
                    table.setdefault(parts[0], []).append((parts, category))
        for entries in table.values():
            entries.sort(key=lambda entry: -len(entry[0]))
        return table

    def vocabulary(self) -> set[str]:
        """Every single word the lexicon knows, for the unknown-word check and suggestions."""
        words: set[str] = set(self.numbers) | set(self.quantifiers)
        for table in (self.nouns, self.plurals, self.adjectives, self.names, self.prepositions,
                      self.pronouns, self.verbs):
            for key in table:
                words.update(key.split())
        return words


_ENTRY_KEYS: dict[str, tuple[str, ...]] = {
    "nouns": ("sort", "plural", "of", "term", "person", "gender"),
    "adjectives": ("predicate", "fluent", "after", "ranks", "most"),
    "names": ("sort", "gender"),
    "prepositions": ("fluent", "locative"),
    "pronouns": ("term", "anaphor", "gender"),
}
_SENSE_KEYS = ("frame", "goal", "time", "action", "defaults", "state", "kinds", "sent",
               "result")
SECTIONS = ("lexicon", "nouns", "adjectives", "names", "prepositions", "pronouns", "numbers",
            "ordinals", "quantifiers", "verbs")


class _Reader:
    """Turns one parsed lexicon document into entries, with errors at file:line."""

    def __init__(self, document: LineDict, source: str) -> None:
        self.document = document
        self.source = source
        self.check = Checker(source)

    def where(self, line: int) -> str:
        return f"{self.source}:{line}"

    def fail(self, line: int, message: str) -> RuleModuleError:
        return RuleModuleError(f"{self.where(line)}: {message}")

    def section(self, name: str) -> Iterable[tuple[str, Any, int]]:
        table = self.document.get(name)
        if table is None:
            return
        table = self.check.mapping(table, self.document.line_of(name), f"'{name}'",
                                   example="{cup: {}}")
        for word, value in table.items():
            line = table.line_of(word)
            form = word.lower().strip() if name != "names" else word.strip().lower()
            if not WORD_FORM.match(form):
                raise self.fail(line, f"{word!r} is not a word (letters, hyphens, spaces)")
            yield form, value, line

    def entry(self, section: str, word: str, value: Any, line: int) -> dict[str, Any]:
        if value is None:
            return {}
        what = f"{section[:-1]} {word!r}"
        return dict(self.check.mapping(value, line, what, _ENTRY_KEYS[section], example="{}"))

    def ident(self, value: Any, line: int, what: str, predicate: bool = False) -> str:
        """A checked identifier; `predicate` ones must not be the engine's own."""
        if not isinstance(value, str) or not IDENTIFIER.match(value):
            raise self.check.wrong(value, line, what, "a lower-case identifier", "end_table")
        if predicate and (value in RESERVED or value.startswith("kejia_")):
            raise self.fail(line, f"{what} {value!r} is reserved for the engine and planner; "
                            "give the word a 'sort' or 'predicate' of its own")
        return value

    def text(self, value: Any, line: int, what: str) -> str | None:
        """An optional text value (an ASP term); None when absent."""
        if value is None:
            return None
        return self.check.text(value, line, what, example='"open(Theme)"')


def check_lexicon(lexicon: Lexicon) -> None:
    """Cross-entry checks, once every file is read: frames name known prepositions."""
    for verb in lexicon.verbs.values():
        for sense in verb.senses:
            for slot in sense.frame:
                if slot.prep and slot.prep not in lexicon.prepositions:
                    raise RuleModuleError(
                        f"{sense.source}: verb {verb.lemma!r} uses preposition {slot.prep!r}, "
                        "which no lexicon defines (add it under 'prepositions')")
            for role, words in sense.defaults:
                word = words.split("|")[-1]  # the last choice must always be there
                pronoun = lexicon.pronouns.get(word)
                if any(w != "previous" and w not in lexicon.pronouns and w not in lexicon.names
                       for w in words.split("|")) or \
                        (pronoun is None or pronoun.term is None) and word not in lexicon.names:
                    raise RuleModuleError(
                        f"{sense.source}: default {role}: {word!r} must be a name or a pronoun "
                        "with a fixed term (like 'me'); 'it' refers back and cannot be a default")


def read_lexicon(document: LineDict, source: str, into: Lexicon) -> None:
    """Add the entries of one lexicon document to `into`; later documents override."""
    reader = _Reader(document, source)
    if "language" in document:  # a second language's words (rules/lexicon/zh/)
        language = reader.check.choice(document["language"], document.line_of("language"),
                                       "'language'", ("en", "zh"))
        if language != "en":
            into.languages.setdefault(language, []).append((document, source))
            return
    reader.check.keys(document, "a lexicon file", (*SECTIONS, "language"), noun="section")
    _read_nouns(reader, into)
    _read_simple(reader, into)
    _read_verbs(reader, into)


def _read_nouns(reader: _Reader, into: Lexicon) -> None:
    for word, value, line in reader.section("nouns"):
        spec = reader.entry("nouns", word, value, line)
        sort = None if spec.get("term") else spec.get("sort", identifier(word))
        if sort is not None:
            sort = reader.ident(sort, line, "sort", predicate=True)
        of = reader.ident(spec["of"], line, "'of'", predicate=True) if spec.get("of") else None
        term = spec.get("term")
        if term is not None and not isinstance(term, str):
            raise reader.fail(line, "'term' must be an ASP term such as name(Of)")
        gender = spec.get("gender")
        if gender is not None:
            reader.check.choice(gender, line, "'gender'", ("male", "female"))
        into.nouns[word] = Noun(word, None if term else sort, reader.where(line), of, term,
                                bool(spec.get("person", False)) or gender is not None, gender)
        plural = spec.get("plural") or _plural(word)
        if plural != word:
            into.plurals[str(plural).lower()] = word


def plural(word: str) -> str:
    """The regular English plural of a noun: box → boxes, city → cities, can → cans."""
    return _plural(word)


def _plural(word: str) -> str:
    if re.search(r"(s|x|z|ch|sh)\Z", word):
        return word + "es"
    if re.search(r"[^aeiou]y\Z", word):
        return word[:-1] + "ies"
    return word + "s"


def _read_simple(reader: _Reader, into: Lexicon) -> None:
    for word, value, line in reader.section("adjectives"):
        spec = reader.entry("adjectives", word, value, line)
        fluent = spec.get("fluent")
        predicate = reader.ident(fluent or spec.get("predicate", identifier(word)), line,
                                 "predicate", predicate=not fluent)
        after = reader.check.flag(spec.get("after", False), line, "'after'")
        ranks = spec.get("ranks")
        if ranks is not None:
            ranks = reader.ident(ranks, line, "ranks")
        most = reader.check.flag(spec.get("most", False), line, "'most'")
        into.adjectives[word] = Adjective(word, predicate, reader.where(line), bool(fluent),
                                          bool(after), ranks, bool(most))
    for word, value, line in reader.section("names"):
        spec = reader.entry("names", word, value, line)
        sort = reader.ident(spec.get("sort", identifier(word)), line, "sort", predicate=True)
        into.names[word] = Name(word, sort, reader.where(line), spec.get("gender"))
    for word, value, line in reader.section("prepositions"):
        spec = reader.entry("prepositions", word, value, line)
        fluent = reader.ident(spec.get("fluent", identifier(word)), line, "fluent")
        locative = reader.ident(spec.get("locative", fluent), line, "locative")
        into.prepositions[word] = Preposition(word, fluent, locative, reader.where(line))
    for word, value, line in reader.section("pronouns"):
        spec = reader.entry("pronouns", word, value, line)
        if ("term" in spec) == ("anaphor" in spec):
            raise reader.fail(line, f"pronoun {word!r} needs exactly one of 'term', 'anaphor'")
        if "anaphor" in spec and spec["anaphor"] not in ("thing", "person", "things"):
            raise reader.fail(line, "'anaphor' is 'thing', 'person' or 'things'")
        if spec.get("gender") not in (None, "male", "female"):
            raise reader.fail(line, "'gender' is male or female")
        into.pronouns[word] = Pronoun(word, reader.where(line),
                                      reader.text(spec.get("term"), line, "'term'"),
                                      spec.get("anaphor"), spec.get("gender"))
    for word, value, line in reader.section("numbers"):
        into.numbers[word] = reader.check.integer(value, line, f"number {word!r}", 1, 100)
    for word, value, line in reader.section("ordinals"):
        into.ordinals[word] = reader.check.integer(value, line, f"ordinal {word!r}", 1, 100)
    for word, value, line in reader.section("quantifiers"):
        what = f"quantifier {word!r}"
        value = reader.check.mapping(value, line, what, ("kind", "person"), ("kind",),
                                     example="{kind: none|any|some|every, person: true|false}")
        reader.check.choice(value["kind"], value.line_of("kind"), f"the kind of {what}",
                            ("none", "any", "some", "every"))
        reader.check.flag(value.get("person", False), value.line_of("person"), "'person'")
        into.quantifiers[word] = Quantifier(word, value["kind"], reader.where(line),
                                            bool(value.get("person", False)))


def _read_verbs(reader: _Reader, into: Lexicon) -> None:
    pending: list[tuple[str, str, int]] = []
    for word, value, line in reader.section("verbs"):
        what = f"verb {word!r}"
        value = reader.check.mapping(value, line, what, example="{senses: [...]} or {same_as: "
                                     "VERB}")
        if "same_as" in value:
            reader.check.keys(value, f"{what} with 'same_as'", ("same_as",))
            same_as = reader.check.text(value["same_as"], value.line_of("same_as"), "'same_as'")
            pending.append((word, same_as.lower(), line))
            continue
        reader.check.keys(value, what, ("senses", "kinds"), ("senses",))
        senses = reader.check.listing(value["senses"], value.line_of("senses"), "'senses'",
                                      nonempty=True)
        kinds = _read_kinds(reader, value.get("kinds"), value.line_of("kinds"))
        into.verbs[word] = Verb(word, tuple(
            _with_kinds(_read_sense(reader, sense, senses.item_lines[i]), kinds)
            for i, sense in enumerate(senses)), reader.where(line))
    for word, target, line in pending:
        if target not in into.verbs:
            raise reader.fail(line, f"'same_as: {target}': no such verb (define it first)")
        into.verbs[word] = Verb(word, into.verbs[target].senses, reader.where(line))


KINDS = ("object", "person", "place")


def _with_kinds(sense: Sense, kinds: tuple[tuple[str, tuple[str, ...]], ...]) -> Sense:
    """The sense with its verb's kinds, under its own (a sense's `kinds` win per role)."""
    own = dict(sense.kinds)
    return replace(sense, kinds=tuple({**dict(kinds), **own}.items()))


def _read_kinds(reader: _Reader, value: Any, line: int) -> tuple[tuple[str, tuple[str, ...]], ...]:
    """``{theme: object, recipient: [person, place]}``: what may fill each role."""
    if value is None:
        return ()
    value = reader.check.mapping(value, line, "'kinds'", example="{theme: object}")
    result = []
    for role, kinds in value.items():
        listed = (kinds,) if isinstance(kinds, str) else tuple(kinds or ())
        if role not in ROLE_NAMES or not listed or any(k not in KINDS for k in listed):
            raise reader.fail(line, f"'kinds' of {role!r}: roles are {', '.join(ROLE_NAMES)}, "
                              f"kinds {', '.join(KINDS)}")
        result.append((str(role), listed))
    return tuple(result)


def _read_sense(reader: _Reader, sense: Any, line: int) -> Sense:
    sense = reader.check.mapping(sense, line, "a sense", _SENSE_KEYS,
                                 example="{frame: [theme], goal: [\"holding(Theme)\"]}")
    frame_spec = reader.check.listing(sense.get("frame"), sense.line_of("frame"), "'frame'",
                                      example="[theme, to: recipient]")
    frame = tuple(_read_slot(reader, slot, line) for slot in frame_spec)
    goals = [reader.check.text(goal, goal_line, "a goal", example='"holding(Theme)"')
             for goal, goal_line in reader.check.items(
                 sense.get("goal"), sense.line_of("goal"), "'goal'",
                 example='["holding(Theme)"]')]
    result = reader.check.choice(sense.get("result", False), sense.line_of("result"),
                                 "'result'", (True, False))
    if result and (goals or sense.get("state") or sense.get("action")):
        raise reader.fail(line, "a 'result' sense takes its goal from the adjective said: "
                          "give it no 'goal', 'state' or 'action'")
    if not goals and not sense.get("state") and not result:
        raise reader.fail(line, "a sense needs a 'goal' (a task), a 'state' (a happening) or "
                          "'result: true' (make … hot)")
    time = reader.check.choice(sense.get("time", "last"), sense.line_of("time"), "'time'",
                               ("last", "any"))
    defaults = sense.get("defaults") or {}
    if defaults:
        reader.check.mapping(defaults, sense.line_of("defaults"), "'defaults'",
                             example="{recipient: me}")
    for role in defaults:
        if role not in ROLE_NAMES:
            raise reader.fail(line, f"unknown role {role!r}; roles are " + ", ".join(ROLE_NAMES))
    sent = [reader.check.text(role, role_line, "a role", example="theme")
            for role, role_line in reader.check.items(
                sense.get("sent"), sense.line_of("sent"), "'sent'", example="[theme]")]
    for role in sent:
        if role not in ROLE_NAMES:
            raise reader.fail(line, f"'sent': unknown role {role!r}; roles are "
                              + ", ".join(ROLE_NAMES))
    return Sense(frame, reader.where(line), tuple(goals), time,
                 reader.text(sense.get("action"), line, "'action'"),
                 tuple((str(role), "|".join(w.lower() for w in
                                            ([word] if isinstance(word, str) else word)))
                       for role, word in defaults.items()),
                 reader.text(sense.get("state"), line, "'state'"),
                 _read_kinds(reader, sense.get("kinds"), sense.line_of("kinds")),
                 sent=tuple(sent), result=bool(result))


def _read_slot(reader: _Reader, slot: Any, line: int) -> Slot:
    if isinstance(slot, str):
        role, prep = slot, None
    elif isinstance(slot, Mapping) and len(slot) == 1:
        prep, role = next(iter(slot.items()))
        prep = str(prep).lower()
    else:
        raise reader.fail(line, f"frame slot {slot!r} must be a role or {{preposition: role}}")
    if role not in ROLE_NAMES:
        raise reader.fail(line, f"unknown role {role!r}; roles are " + ", ".join(ROLE_NAMES))
    return Slot(str(role), prep)
