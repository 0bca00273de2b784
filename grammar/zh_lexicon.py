"""The Chinese LSNL's words and the segmenter that cuts a sentence into them.

The vocabulary is data (``rules/lexicon/zh/*.yaml``, files with ``language: zh``):
each Chinese word names an entry of the English lexicon, so it means exactly what that
entry means. The segmenter takes, at each position, the longest word of the lexicon or
of the grammar (``lsnl_zh.lark``'s own words: 在, 把, 如果, …); a run of characters that
starts no word is an error at its column (counted in characters), with the nearest words,
as an unknown English word is, said in Chinese (``rules/replies/errors.zh.yaml``).
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from lark import Token

from kejia.grammar._yaml import Checker, LineDict
from kejia.grammar.errors import RuleModuleError, UnknownWordError
from kejia.grammar.lexicon import Lexicon
from kejia.grammar.zh_errors import zh_errors
from kejia.grammar.zh_names import LATIN, latin_key, latin_words

# Section → (token category, the English table its words name).
SECTIONS: dict[str, tuple[str, str]] = {
    "nouns": ("N", "nouns"),
    "names": ("NAME", "names"),
    "adjectives": ("ADJ", "adjectives"),
    "states": ("STATE", "adjectives"),
    "pronouns": ("PRON", "pronouns"),
    "verbs": ("V", "verbs"),
    "locatives": ("LOC", "prepositions"),
}
# acts: the dialogue's own turns (为什么, 撤销), read by kejia.grammar.zh_acts
_KEYS = ("lexicon", "language", *SECTIONS, "numbers", "classifiers", "place", "acts")
MAX_TOKENS = 480  # as the English postlexer: a text of at most 120 words and their signs


@dataclass(frozen=True)
class ZhWord:
    """A Chinese word: its category, the English lexicon word it means, where it is defined."""

    surface: str
    category: str
    english: str
    source: str
    object_prep: str | None = None  # 去厨房: the object is the landmark of 'to'
    owner: str | None = None  # 炉门: {noun: door, of: microwave}, the door of the microwave


@dataclass
class ZhLexicon:
    """The Chinese words in force, by surface form."""

    words: dict[str, ZhWord] = field(default_factory=dict)
    numbers: dict[str, int] = field(default_factory=dict)
    place: dict[str, str] = field(default_factory=dict)  # 在 X / 到 X with no locative word
    # the English lexicon the words name (zh_actions: a verb's state, its -ing form)
    lexicon: Lexicon = field(default_factory=Lexicon)
    # a world's ids in Latin letters (不要打开study_door): kejia.grammar.zh_names
    latin: dict[str, ZhWord] = field(default_factory=dict)

    def vocabulary(self) -> set[str]:
        """Every word the segmenter knows (the grammar's own included)."""
        return set(self.words) | set(self.numbers) | set(keywords())


def read_zh_lexicon(lexicon: Lexicon) -> ZhLexicon:
    """The Chinese lexicon from the documents `lexicon` holds; each word checked against it."""
    zh = ZhLexicon(lexicon=lexicon)
    for document, source in lexicon.languages.get("zh", []):
        _read(document, source, lexicon, zh)
    zh.latin = latin_words(lexicon)
    return zh


def _read(document: LineDict, source: str, lexicon: Lexicon, zh: ZhLexicon) -> None:
    check = Checker(source)
    check.keys(document, "a Chinese lexicon file", _KEYS, noun="section")
    for section, (category, table) in SECTIONS.items():
        if section not in document:
            continue
        entries = check.mapping(document[section], document.line_of(section), f"'{section}'",
                                example="{书: book}")
        for surface, value in entries.items():
            line = entries.line_of(surface)
            where = f"{source}:{line}"
            word, prep, owner = _target(check, value, line, section)
            surface = str(surface).strip()
            if not surface or any(char.isspace() for char in surface):
                raise RuleModuleError(f"{where}: {surface!r} is not a Chinese word")
            known = (lexicon.noun(word.lower()) is not None) if table == "nouns" else \
                word.lower() in getattr(lexicon, table)
            if not known:
                raise RuleModuleError(
                    f"{where}: {surface} means {word!r}, which the English lexicon has no "
                    f"{table[:-1] if table != 'prepositions' else 'preposition'} for (a "
                    "Chinese word names an entry of rules/lexicon/*.yaml)")
            if owner is not None and lexicon.noun(owner.lower()) is None:
                raise RuleModuleError(f"{where}: 'of: {owner}' is no noun of the English "
                                      "lexicon (the owner a Chinese noun says with it)")
            if prep is not None and prep not in lexicon.prepositions:
                raise RuleModuleError(f"{where}: 'object: {prep}' is no preposition of the "
                                      "English lexicon")
            earlier = zh.words.get(surface)
            if earlier is not None and earlier.category != category:
                raise RuleModuleError(f"{where}: {surface} is already a word of another section "
                                      f"({earlier.source}); a word has one category")
            english = word.lower() if category != "NAME" else word.strip().lower()
            zh.words[surface] = ZhWord(surface, category, english, where, prep,
                                       owner.lower() if owner else None)
    if "numbers" in document:
        numbers = check.mapping(document["numbers"], document.line_of("numbers"), "'numbers'",
                                example="{两: 2}")
        for surface, value in numbers.items():
            zh.numbers[str(surface)] = check.integer(value, numbers.line_of(surface),
                                                     f"number {surface}", 1, 1000)
    if "classifiers" in document:
        line = document.line_of("classifiers")
        for surface in check.listing(document["classifiers"], line, "'classifiers'",
                                     example="[个, 罐, 瓶]"):
            zh.words[str(surface)] = ZhWord(str(surface), "CL", "", f"{source}:{line}")
    if "place" in document:
        line = document.line_of("place")
        places = check.mapping(document["place"], line, "'place'", ("在", "到"),
                               example="{在: in, 到: to}")
        for key, prep in places.items():
            if prep not in lexicon.prepositions:
                raise RuleModuleError(f"{source}:{places.line_of(key)}: {prep!r} is no "
                                      "preposition of the English lexicon")
            zh.place[str(key)] = str(prep)


def _target(check: Checker, value: Any, line: int, section: str
            ) -> tuple[str, str | None, str | None]:
    """The English word an entry names, and what comes with it.

    For a verb the preposition of its object, for a noun the owner it says with it
    (炉门: {noun: door, of: microwave}).
    """
    if isinstance(value, str):
        return value, None, None
    if section == "verbs":
        spec = check.mapping(value, line, "a verb", ("verb", "object"),
                             example="{verb: go, object: to}")
        verb = check.text(spec.get("verb"), line, "'verb'", example="go")
        prep = spec.get("object")
        return verb, (check.text(prep, line, "'object'", example="to") if prep else None), None
    if section == "nouns":
        spec = check.mapping(value, line, "a noun", ("noun", "of"),
                             example="{noun: door, of: microwave}")
        noun = check.text(spec.get("noun"), line, "'noun'", example="door")
        owner = check.text(spec.get("of"), line, "'of'", example="microwave")
        return noun, None, owner
    raise check.wrong(value, line, f"a word of '{section}'", "the English word it means",
                      "book")


# --- the grammar's own words ----------------------------------------------------------

def grammar_path() -> Path:
    """The Chinese grammar, beside this file."""
    return Path(__file__).with_name("lsnl_zh.lark")


_KEYWORD = re.compile(r'^(_?[A-Z_]+):\s*("[^"]*"(?:\s*\|\s*"[^"]*")*)\s*$', re.M)


@lru_cache(maxsize=1)
def keywords() -> dict[str, str]:
    """The grammar's own words and signs, each with its terminal (在 → _ZAI, 。→ _END)."""
    table: dict[str, str] = {}
    for match in _KEYWORD.finditer(grammar_path().read_text("utf-8")):
        for word in re.findall(r'"([^"]*)"', match.group(2)):
            table[word] = match.group(1)
    return table


# --- segmenting ------------------------------------------------------------------------

def segment(text: str, zh: ZhLexicon) -> Iterator[Token]:
    """The tokens of `text`: at each position the longest known word, signs and numbers.

    Raise UnknownWordError at the first run of characters that starts no word.
    """
    table = _table(zh)
    longest = max(map(len, table), default=1)
    line, line_start, index, count = 1, 0, 0, 0
    while index < len(text):
        char = text[index]
        if char == "\n":
            line, line_start, index = line + 1, index + 1, index + 1
            continue
        if char.isspace():
            index += 1
            continue
        count += 1
        if count > MAX_TOKENS:
            raise UnknownWordError(zh_errors().say("too_many_words", count=MAX_TOKENS))
        column = index - line_start + 1
        if char.isascii() and char.isdigit():  # 2 罐啤酒
            end = index
            while end < len(text) and text[end].isascii() and text[end].isdigit():
                end += 1
            yield _token("NUM", text[index:end], index, end, line, column)
            index = end
            continue
        run = LATIN.match(text, index) if char.isascii() and char.isalpha() else None
        named = zh.latin.get(latin_key(run[0])) if run and run[0] not in table else None
        if run and named is not None:  # a world's id: study_door, ball1, ball 1
            yield _token(named.category, run[0], index, run.end(), line, column)
            index = run.end()
            continue
        for size in range(min(longest, len(text) - index), 0, -1):
            word = text[index:index + size]
            if word in table:
                yield _token(table[word], word, index, index + size, line, column)
                index += size
                break
        else:
            if run:  # Latin letters that are no word: the world's ids close to them
                raise _unknown_latin(run[0], line, column, zh)
            raise _unknown(text, index, line, column, table)


def _token(kind: str, word: str, start: int, end: int, line: int, column: int) -> Token:
    return Token(kind, word, start, line, column, line, column + (end - start), end)


def _table(zh: ZhLexicon) -> dict[str, str]:
    table = {surface: word.category for surface, word in zh.words.items()}
    table.update(dict.fromkeys(zh.numbers, "NUM"))
    table.update(keywords())  # the grammar's own words come first (给 is the grammar's)
    return table


def _unknown(text: str, index: int, line: int, column: int,
             table: dict[str, str]) -> UnknownWordError:
    """The run of unknown characters at `index` (up to the next known word or sign)."""
    end = index + 1
    while end < len(text) and not text[end].isspace() and not any(
            text.startswith(word, end) for word in table if len(word) <= len(text) - end):
        end += 1
    run = text[index:end]
    suggestions = nearest(run, table)
    said = zh_errors()
    hint = said.did_you_mean(suggestions) if suggestions else said.say("add_the_word")
    return UnknownWordError(said.say("unknown_word", word=run), line=line, column=column,
                            hint=hint, width=len(run))


def _unknown_latin(run: str, line: int, column: int, zh: ZhLexicon) -> UnknownWordError:
    """Latin letters that are no word: the world's ids close to them, or how to name one.

    Without a world, a run that looks like an id (study_door, ball1) is told to name its
    world; any other (x, book) to be added to the lexicon, as any unknown word.
    """
    said = zh_errors()
    close = difflib.get_close_matches(latin_key(run), sorted(zh.latin), n=3, cutoff=0.5)
    if close:
        hint = said.did_you_mean(close)
    elif zh.latin:
        hint = "这个世界的名字有：" + "、".join(sorted(zh.latin)[:6])
    elif re.search(r"[_0-9]", run):
        hint = ("用拉丁字母写的词是世界文件里的名字（如 study_door、ball1）：请用 kejia plan "
                "--world W 指定那个世界，或者用中文词")
    else:
        hint = said.say("add_the_word")
    return UnknownWordError(said.say("unknown_word", word=run), line=line, column=column,
                            hint=hint, width=len(run))


def nearest(run: str, table: dict[str, str]) -> list[str]:
    """Known words close to `run`, the closest first; at most 3.

    A typo of a Chinese word is mostly one character for another (卓子 for 桌子), one left
    out or one too many: the words sharing a character with `run` come first, ranked by
    their edit distance in characters, then by how many characters they share, then by the
    characters in the same place (counted from the start or from the end), then by
    where the first shared one is (卧房: 卧室 before 厨房), then in the lexicon's order (the
    core words first, then those of larger vocabularies such as GPSR's). Words close as
    strings follow (difflib). Which characters look or sound alike is not known here.
    """
    words = [w for w in table if table[w] in SECTIONS_CATEGORIES]
    chars = set(run)
    sharing = sorted((w for w in words if chars & set(w)),
                     key=lambda w: (_distance(run, w), -len(chars & set(w)),
                                    -_in_place(run, w),
                                    min(i for i, c in enumerate(w) if c in chars)))
    close = difflib.get_close_matches(run, sorted(words), n=3, cutoff=0.3)
    return list(dict.fromkeys([*sharing, *close]))[:3]


def _in_place(run: str, word: str) -> int:
    """How many characters of `word` stand where they stand in `run`, from either end."""
    return max(sum(a == b for a, b in zip(run, word, strict=False)),
               sum(a == b for a, b in zip(reversed(run), reversed(word), strict=False)))


def _distance(first: str, second: str) -> int:
    """The edit distance in characters; two neighbours swapped (子桌 for 桌子) is one edit."""
    rows = [list(range(len(second) + 1))]
    for i, a in enumerate(first, 1):
        row = [i]
        for j, b in enumerate(second, 1):
            best = min(rows[-1][j] + 1, row[j - 1] + 1, rows[-1][j - 1] + (a != b))
            if i > 1 and j > 1 and a == second[j - 2] and first[i - 2] == b:
                best = min(best, rows[-2][j - 2] + 1)
            row.append(best)
        rows.append(row)
    return rows[-1][-1]


SECTIONS_CATEGORIES = frozenset({category for category, _ in SECTIONS.values()})
