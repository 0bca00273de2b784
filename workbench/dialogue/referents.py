"""What a task's noun phrases refer to in the world, and asking back when that is unclear.

The paper's general-purpose-service case study: a definite description with several
matches ("Bring me the can." with a red and a green can) makes the robot ask which
one; a description with no match ("the blue can") is reported, not planned around.
Candidates are found by clingo over the world at time 0, with the description's own
literals (sorts, attributes, where it is now).
"""

from __future__ import annotations

from dataclasses import dataclass

from kejia.grammar.drs import DRS, Atom, Referent, Task
from kejia.grammar.language import detect_language
from kejia.grammar.lexicon import Lexicon
from kejia.grammar.zh_lexicon import read_zh_lexicon
from kejia.kb.predicates import Candidate, Portable, instances
from kejia.kb.world import World
from kejia.planner.compose import goal_topics, only_needed
from kejia.planner.incremental import needed_world
from kejia.planner.solving import initial_model, now_of
from kejia.planner.substrate import Substrate, default_substrate
from kejia.transform.interpret import Interpretation, Unit
from kejia.transform.ruleset import RuleSet
from kejia.transform.terms import Fn, Lit, Num, Rule, Var
from kejia.workbench.dialogue.templates import replies
from kejia.workbench.dialogue.verbalise import which_question

_DESCRIBING = ("noun", "name", "adjective", "relation")


@dataclass(frozen=True)
class Reference:
    """A noun phrase of the task and the world things it may mean."""

    referent: Referent
    candidates: tuple[str, ...]
    needed: int = 1  # "two cans" needs two


@dataclass(frozen=True)
class Question:
    """Which of several things a definite description means."""

    referent: str
    text: str  # in English, as the plan JSON's "question" gives it
    candidates: tuple[str, ...]
    # as data, for the dialogue to say in its language: the phrase asked about, and each
    # candidate with the sorts that tell it apart (("can1", ("red",)), …)
    phrase: str = ""
    options: tuple[tuple[str, tuple[str, ...]], ...] = ()


def _task_referents(drs: DRS) -> list[str]:
    """Referents the tasks are about, and the places that describe them."""
    names: list[str] = []
    for condition in drs.box.conditions:
        if isinstance(condition, Task):
            names += [r for _, refs in condition.roles for r in refs]
    for condition in drs.box.conditions:  # "the name of the person": the person too
        if isinstance(condition, Atom) and condition.kind == "of" and condition.args[0] in names:
            names.append(condition.args[1])
    for condition in drs.box.conditions:
        if isinstance(condition, Atom) and condition.kind == "relation" and not condition.claim \
                and condition.args[0] in names:
            names.append(condition.args[1])
    return list(dict.fromkeys(names))


def _description(drs: DRS, referent: str, places_too: bool = True, of_too: bool = True
                 ) -> list[Atom]:
    """The atoms that describe one referent (and the places it is said to be at).

    With `of_too`, what it is "of" too: "the door of the microwave" is a door that is
    the microwave's (``door_of(X,Y)``, the lexicon's relation) and the microwave itself.
    """
    atoms = [c for c in drs.box.conditions if isinstance(c, Atom) and c.kind in _DESCRIBING
             and not c.claim]
    own = [a for a in atoms if a.args == (referent,)]
    if of_too:
        owned = _owned_by(drs, referent)
        owners = {(a.args[1],) for a in owned}
        own += owned + [a for a in atoms if a.args in owners]
    if not places_too:
        return own
    places = [a for a in atoms if a.kind == "relation" and a.args[0] == referent]
    landmarks = {a.args[1] for a in places}
    return own + places + [a for a in atoms if len(a.args) == 1 and a.args[0] in landmarks]


def _owned_by(drs: DRS, referent: str) -> list[Atom]:
    """The "of" atoms of a referent ("the door of the microwave": of:door(x2,x1))."""
    return [c for c in drs.box.conditions if isinstance(c, Atom) and c.kind == "of"
            and not c.claim and len(c.args) == 2 and c.args[0] == referent]


def said_places(drs: DRS, referent: str) -> list[tuple[str, str]]:
    """(preposition, place referent) for each "where it is now" phrase of a referent.

    That includes where the sentence sent the robot first, for what it finds there ("Go
    to the bookcase, locate the drink": at the bookcase; `sent_to` tells those apart).
    """
    return [(c.word, c.args[1]) for c in drs.box.conditions if isinstance(c, Atom)
            and c.kind == "relation" and not c.claim and c.args[0] == referent]


def sent_to(drs: DRS, referent: str) -> str | None:
    """The place referent where the sentence sent the robot to find `referent`, if any."""
    return next((c.args[1] for c in drs.box.conditions if isinstance(c, Atom)
                 and c.kind == "relation" and c.extra == "sent" and c.args[0] == referent),
                None)


def anyone_there(world: World, drs: DRS, reference: Reference) -> bool:
    """Whether a definite description means whoever of several people is at a place.

    "The person in the bedroom", "the person pointing to the right in the kitchen": the
    robot goes and finds whoever it is (GPSR), so the plan may take any of them, and
    nobody is asked which one.
    """
    return (len(reference.candidates) > 1 and bool(said_places(drs, reference.referent.name))
            and all(world.things.get(c) == "person" for c in reference.candidates))


def find_references(rules: RuleSet, drs: DRS, world: World, places_too: bool = True,
                    substrate: Substrate | None = None) -> list[Reference]:
    """The candidates in `world` of every noun phrase the task of `drs` is about.

    With `places_too` False, phrases that say where a thing is now are left out.
    """
    return find_references_by_mode(rules, drs, world, (places_too,), substrate)[places_too]


def find_references_by_mode(rules: RuleSet, drs: DRS, world: World, modes: tuple[bool, ...],
                            substrate: Substrate | None = None
                            ) -> dict[bool, list[Reference]]:
    """`find_references` for each `places_too` of `modes`, from one solve."""
    group_size = {name: len(c.args) for c in drs.box.conditions
                  if isinstance(c, Atom) and c.kind == "ordered" for name in c.args}
    found = _candidates(rules, drs, world, _task_referents(drs), modes, substrate)
    return {mode: [Reference(drs.referents[name], tuple(sorted(things)),
                             group_size.get(name, 1)) for name, things in found[mode].items()]
            for mode in modes}


def candidates(rules: RuleSet, drs: DRS, world: World, names: list[str],
               places_too: bool, substrate: Substrate | None = None) -> dict[str, set[str]]:
    """The world things each named referent's description fits (described ones only)."""
    return _candidates(rules, drs, world, names, (places_too,), substrate)[places_too]


def _candidates(rules: RuleSet, drs: DRS, world: World, names: list[str],
                modes: tuple[bool, ...], substrate: Substrate | None = None
                ) -> dict[bool, dict[str, set[str]]]:
    """`candidates` for each mode; one ground and solve (each costs about the same)."""
    interpretation = Interpretation(drs, Unit(drs.shape, "positive"), rules.lexicon,
                                    rules.compiled)
    queries: dict[tuple[bool, str], Rule] = {}
    plain: dict[tuple[bool, str], Rule] = {}  # without what it is "of", asked beside
    for mode in modes:
        for name in names:
            # the second mode's answers are told apart by the referent's key
            key = name if mode == modes[0] else f"{_OTHER}{name}"
            query = _query(rules, drs, interpretation, name, key, mode)
            if query is not None:
                queries[mode, name] = query
                if _owned_by(drs, name):
                    without = _query(rules, drs, interpretation, name, f"{_PLAIN}{key}", mode,
                                     of_too=False)
                    if without is not None:
                        plain[mode, name] = without
    if not queries:
        return {mode: {} for mode in modes}
    asked = [*queries.values(), *plain.values()]
    found = _asked_of_now(world, asked, interpretation.aux_rules, substrate)
    if found is None:
        # with the superlatives' ranks (auxiliary rules), and only the pairs they name
        found = _solve(world, only_needed([*asked, *interpretation.aux_rules], substrate),
                       substrate)

    def fits(mode: bool, name: str) -> set[str]:
        key = name if mode == modes[0] else f"{_OTHER}{name}"
        # what it is "of" narrows the noun's things when the world says it of one of them
        # (door_of(microwave_door,microwave1)); a world that says it of none (a room's
        # door, no door_of) leaves them as the noun says
        return found.get(key) or (found.get(f"{_PLAIN}{key}", set()) if (mode, name) in plain
                                  else set())

    return {mode: {name: fits(mode, name) for m, name in queries if m == mode}
            for mode in modes}


# The fluent a description of now reads of two things; the world's kept time 0 has it for
# every pair, so what its goal declarations offer (the pairs, the things a plan may act
# on, which change nothing at time 0) is no condition there.
_TOGETHER = "samelocation"


def _offers_of_now(substrate: Substrate | None) -> set[str]:
    return {name for need in (substrate or default_substrate()).goals
            if need.fluent == _TOGETHER for name in (need.needs, need.otherwise) if name}


def _asked_of_now(world: World, queries: list[Rule], aux: list[Rule],
                  substrate: Substrate | None) -> dict[str, set[str]] | None:
    """The candidates from the world's kept time 0 (solving.Now); None when it cannot say.

    Auxiliary rules (a superlative's ranks) name predicates of their own, which a kept
    program would see defined twice: those ask a Control of their own, as does a query
    that needs anything offered but the pairs it names.
    """
    offers = [o for q in queries for o in goal_topics(q, substrate)]
    if aux or any(o.split("(")[0].rstrip(".") not in _offers_of_now(substrate)
                  for o in offers):
        return None
    now = now_of(world, substrate)
    if now is None:
        return None
    head = now.head()
    asked = [str(Rule(Lit(Fn(head, q.head.atom.args)), q.body)) for q in queries
             if q.head is not None]
    facts = now.facts(head, 2, asked)
    if facts is None:
        return None
    found: dict[str, set[str]] = {}
    for key, thing in facts:
        found.setdefault(str(key), set()).add(str(thing))
    return found


_OTHER = "kejia_other_"  # the key prefix of a second mode's referents
_PLAIN = "kejia_plain_"  # the key prefix of a referent asked without what it is "of"


def _query(rules: RuleSet, drs: DRS, interpretation: Interpretation, name: str, key: str,
           places_too: bool, of_too: bool = True) -> Rule | None:
    """``kejia_candidate(key,X) :- …`` for a described referent; None if not described."""
    term = interpretation.term(name)
    atoms = _description(drs, name, places_too, of_too)
    if not isinstance(term, Var) or not any(a.kind in ("noun", "name") for a in atoms):
        return None
    body = [lit for a in atoms for lit in interpretation.literals(a, Num(0), "locative")]
    if any(a.kind == "noun" and a.args == (name,) and _top_sort(rules, a.word)
           for a in atoms):  # "the object": a thing, not a room, furniture or person
        body.append(Lit(Fn(Portable.meta.name, (term,))))
    return Rule(Lit(Fn("kejia_candidate", (Fn(key), term))), tuple(body)) if body else None


def _top_sort(rules: RuleSet, word: str) -> bool:
    """Whether a noun restricts nothing ("object", "thing", "one"): it means a thing."""
    noun = rules.lexicon.nouns[word]
    return noun.sort is None and noun.term is None and noun.of is None and not noun.person


def claimed_places(rules: RuleSet, drs: DRS, world: World,
                   substrate: Substrate | None = None,
                   found: dict[str, set[str]] | None = None) -> list[tuple[str, str, str]]:
    """(thing, preposition, place) for each "X is on/in/at Y" claimed of definite world things.

    "The green can is on the table.": the green can and the table are each one thing of
    the world, so the sentence says where that can is now; "Every cup is on the table."
    places each cup there. Indefinites ("A cup is on the table.") and descriptions that
    fit several things or none place nothing. `found`, the candidates (without places)
    of the claims' definite and universal referents when the caller has them already,
    spares asking the world again.
    """
    claims = [c for c in drs.box.conditions if isinstance(c, Atom) and c.kind == "relation"
              and c.claim and len(c.args) == 2]
    names = [n for c in claims for n in c.args
             if drs.referents[n].definite or drs.referents[n].universal]
    if found is None:
        found = candidates(rules, drs, world, list(dict.fromkeys(names)), False, substrate)
    placed = []
    for claim in claims:
        thing, place = (found.get(n, set()) for n in claim.args)
        if drs.referents[claim.args[0]].universal and len(place) == 1:
            # "Every cup is on the table.": each cup of the world is there now
            placed += [(t, claim.word, next(iter(place))) for t in sorted(thing)]
        elif len(thing) == 1 and len(place) == 1:
            placed.append((next(iter(thing)), claim.word, next(iter(place))))
    return placed


def _solve(world: World, rules: list[str], substrate: Substrate | None = None
           ) -> dict[str, set[str]]:
    # Only the things the queries can name or the substrate reads of them: of a thousand
    # things that no description fits, the Control grounds nothing (needed_world)
    needed, _ = needed_world(world, rules, substrate or default_substrate())
    atoms = initial_model(needed, rules, substrate=substrate,
                          show=[f"{Candidate.meta.name}/2"]) or set()
    found: dict[str, set[str]] = {}
    for candidate in instances(Candidate, atoms):
        found.setdefault(candidate.referent, set()).add(str(candidate.thing))
    return found


def telling_apart(world: World, thing: str, others: tuple[str, ...]) -> tuple[str, ...]:
    """The sorts that tell a thing apart from the others: ("red",)."""
    own = {p for p, t in world.unary if t == thing and p != thing}
    shared = set.intersection(*({p for p, t in world.unary if t == other and p != other}
                                for other in others)) if others else set()
    return tuple(sorted(own - shared - {"small", "large"}) or sorted(own - {"small"})[:1])


def question(world: World, reference: Reference) -> Question:
    """The question that names the candidates of an ambiguous description."""
    names = reference.candidates
    options = tuple((c, telling_apart(world, c, tuple(o for o in names if o != c)))
                    for c in names)
    text = which_question(replies("en"), world, reference.referent.phrase, options)
    return Question(reference.referent.name, text, names, reference.referent.phrase, options)


def answer_matches(answer: str, candidates: tuple[str, ...], world: World,
                   lexicon: Lexicon) -> list[str]:
    """The candidates an answer picks: an id ("can1"), or words ("the red one", "红色的那个")."""
    words = answer.lower().replace(",", " ").replace(".", " ").split()
    if detect_language(answer) == "zh":  # the English words its Chinese words name
        words = [*words, *_chinese_words(answer, lexicon)]
    exact = [c for c in candidates if c in words or c == "_".join(words)]
    if exact:
        return exact
    chosen = list(candidates)
    for word in words:
        adjective = lexicon.adjectives.get(word)
        noun = lexicon.noun(word)
        if adjective is not None:
            chosen = [c for c in chosen if world.has(adjective.predicate, c)]
        elif noun is not None and noun.sort:
            chosen = [c for c in chosen if world.has(noun.sort, c)]
    return chosen


def _chinese_words(text: str, lexicon: Lexicon) -> list[str]:
    """The English lexicon words of the Chinese words in `text` (rules/lexicon/zh/).

    The longest word at each position; characters that start no word (的, 那个) are passed over.
    """
    known = {surface: word.english for surface, word in read_zh_lexicon(lexicon).words.items()}
    longest = max(map(len, known), default=1)
    found, index = [], 0
    while index < len(text):
        size = next((n for n in range(min(longest, len(text) - index), 0, -1)
                     if text[index:index + n] in known), 0)
        if size:
            found.append(known[text[index:index + size]])
        index += size or 1
    return found
