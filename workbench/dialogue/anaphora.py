"""'it' in the next sentence: the thing the sentence or turn before was about.

The grammar resolves pronouns within a sentence only. In a dialogue, "There is a red cup
on the counter." followed by "Bring it to me." means the cup; the session finds the
referent in the sentences before it in the same turn, else in the last turn that had
one, and says the sentence again with its description ("Bring the red cup to me."), so
what is taught or planned stands on its own. The reply says how the pronoun was taken.

Which words are pronouns, and what each agrees with (a thing or a person, of a gender), is
the lexicon's (``pronouns`` in ``rules/lexicon/core.yaml``); a plural one ('them') still
refers within its sentence only.
"""

from __future__ import annotations

from collections.abc import Callable

from kejia.grammar.drs import DRS, Atom, Task
from kejia.grammar.errors import KejiaError, SemanticError
from kejia.grammar.lexicon import Lexicon, Pronoun

# The refusals of a pronoun with nothing before it (rules/replies/semantics.*.yaml), in
# every language: the key, not the English words.
_UNRESOLVED = ("no_antecedent_thing", "no_antecedent_person")
# Words outside the lexicon that begin a phrase naming no one thing ("some cans").
_NOT_ONE = {"some", "all", "everything"}


def unresolved_pronoun(text: str, error: KejiaError, lexicon: Lexicon) -> tuple[int, str] | None:
    """(offset, pronoun) when `error` is a pronoun with nothing before it in its sentence.

    Only a pronoun of the lexicon that refers to one thing or person qualifies.
    """
    if not isinstance(error, SemanticError) or error.key not in _UNRESOLVED:
        return None
    lines = text.splitlines() or [""]
    if not 1 <= error.line <= len(lines):
        return None
    offset = sum(len(line) + 1 for line in lines[:error.line - 1]) + error.column - 1
    word = text[offset:offset + max(error.width, 1)]
    pronoun = lexicon.pronouns.get(word.lower())
    singular = pronoun is not None and pronoun.anaphor is not None and not pronoun.plural
    return (offset, word) if singular else None


def antecedent(structures: list[DRS], lexicon: Lexicon, pronoun: Pronoun) -> str | None:
    """The description of what a pronoun means: the latest referent that agrees, things first.

    It agrees as the lexicon says: a thing or a person, and the pronoun's gender where
    both are known. What a task acts on or a sentence is about comes before the places
    it names.
    """
    found = []
    for order, drs in enumerate(structures):
        landmarks = _landmarks(drs)
        for index, (name, referent) in enumerate(drs.referents.items()):
            kind = _agreement(drs, name, lexicon)
            phrase = referent.phrase
            if kind is None or kind[0] != pronoun.person or _names_no_one(phrase, lexicon) \
                    or referent.universal:  # "every cup" is no one thing for 'it'
                continue
            if kind[1] not in (None, pronoun.gender):
                continue  # "Where is Lucy?" … "Bring him the can": not Lucy
            found.append(((name not in landmarks, order, index), _definite(phrase)))
    return max(found)[1] if found else None


def _names_no_one(phrase: str, lexicon: Lexicon) -> bool:
    """Whether a phrase is no one thing to point back to: "two cans", "me", "nothing"."""
    first = phrase.split()[0].lower()
    count = int(first) if first.isdigit() else lexicon.numbers.get(first, 1)
    return (count > 1 or first in lexicon.pronouns or first in lexicon.quantifiers
            or first in _NOT_ONE)


def _agreement(drs: DRS, name: str, lexicon: Lexicon) -> tuple[bool, str | None] | None:
    """Whether a referent is a person, and its gender (None: no noun or name says)."""
    for condition in drs.box.conditions:
        if isinstance(condition, Atom) and condition.args == (name,):
            if condition.kind == "name":
                entry = lexicon.names.get(condition.word)
                return True, entry.gender if entry else None
            noun = lexicon.noun(condition.word) if condition.kind == "noun" else None
            if noun is not None:
                return noun.person, noun.gender
    return None


def _landmarks(drs: DRS) -> set[str]:
    """Referents that are places: the second argument of a relation, a task's place."""
    places = {c.args[1] for c in drs.box.conditions if isinstance(c, Atom)
              and c.kind == "relation" and len(c.args) == 2}
    for task in (c for c in drs.box.conditions if isinstance(c, Task)):
        places |= {r for role, refs in task.roles if role in ("place", "source") for r in refs}
    return places


def _definite(phrase: str) -> str:
    """"a red cup", "The red can" (first in its sentence) → "the red cup", "the red can"."""
    first, _, rest = phrase.partition(" ")
    return f"the {rest}" if first.lower() in ("a", "an", "the") and rest else phrase


def resolve(text: str, error: KejiaError, earlier: list[str],
            parse: Callable[[str], list[DRS]], lexicon: Lexicon
            ) -> tuple[str, list[DRS], list[str]] | None:
    """The text with its pronouns replaced from the last turn that parses, and notes.

    None when the error is of another kind or nothing earlier fits.
    """
    notes: list[str] = []
    for _ in range(3):  # a few pronouns in one turn
        found = unresolved_pronoun(text, error, lexicon)
        if found is None:
            return None
        offset, pronoun = found
        # The sentences before it in the same turn, else the last turn with referents.
        before = max(text.rfind(stop, 0, offset) for stop in ".?!")
        previous = _last_parsed([text[:before + 1]] if before > 0 else [], parse) \
            or _last_parsed(earlier, parse)
        if previous is None:
            return None
        phrase = antecedent(previous, lexicon, lexicon.pronouns[pronoun.lower()])
        if phrase is None:
            return None
        if offset == 0 or text[:offset].rstrip().endswith((".", "?", "!")):
            phrase = phrase[:1].upper() + phrase[1:]
        text = text[:offset] + phrase + text[offset + len(pronoun):]
        said = "the" + phrase[3:] if phrase.startswith("The ") else phrase
        notes.append(f"(taking '{pronoun}' as {said})")
        try:
            return text, parse(text), notes
        except KejiaError as again:
            error = again
    return None


def _last_parsed(earlier: list[str], parse: Callable[[str], list[DRS]]) -> list[DRS] | None:
    for said in reversed(earlier[-10:]):
        try:
            structures = parse(said)
        except KejiaError:
            continue
        if any(drs.referents for drs in structures):
            return structures
    return None
