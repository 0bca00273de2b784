"""A rule set: the lexicon and transformation modules from the defaults plus user folders.

Every YAML file says what it is by its first key: ``lexicon: 1`` (words and their
interpretation rules) or ``module: NAME`` (transformation rules). Files with
``cases:`` are golden suites and are skipped; world files in a ``worlds/`` folder of a
rules folder are not rules either (the built-in worlds live in ``kb/worlds/``).
``--rules DIR`` folders come on top of the defaults: their words override, and a module
of the same name replaces the default one.
"""

from __future__ import annotations

import copy
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import kejia.rules
from kejia.grammar._yaml import Checker, load_yaml_file
from kejia.grammar.lexicon import (
    Lexicon,
    Name,
    Noun,
    check_lexicon,
    plural,
    read_lexicon,
)
from kejia.grammar.parser import LsnlParser, check_keywords, grammar_keywords
from kejia.transform.errors import RuleModuleError
from kejia.transform.lexicon_terms import CompiledLexicon
from kejia.transform.modules import Module, read_module

DEFAULT_RULES = Path(kejia.rules.__file__).parent
_WORLDS = "worlds"  # a rules folder's worlds/*.yaml are world files, not rules
_REPLIES = "replies"  # rules/replies/*.yaml: the robot's words (workbench/dialogue/templates.py)


def display_path(path: Path) -> str:
    """``rules/…`` for the built-in rules, the path as given otherwise."""
    try:
        return "rules/" + path.resolve().relative_to(DEFAULT_RULES.resolve()).as_posix()
    except ValueError:
        return str(path)


@dataclass
class RuleSet:
    """The words, interpretations and transformation modules in force."""

    lexicon: Lexicon
    modules: tuple[Module, ...]

    @cached_property
    def parser(self) -> LsnlParser:
        """The LSNL parser for the rule set's lexicon, built on first use."""
        return LsnlParser(self.lexicon)

    @cached_property
    def compiled(self) -> CompiledLexicon:
        """The lexicon's ASP fragments, parsed on first use."""
        return CompiledLexicon(self.lexicon)


def load_rules(extra: Sequence[Path | str] = ()) -> RuleSet:
    """Load the default rules and then each folder in `extra`, in order."""
    folders = [DEFAULT_RULES, *(Path(p) for p in extra)]
    lexicon = Lexicon()
    modules: dict[str, Module] = {}
    for folder in folders:
        if not folder.is_dir():
            raise RuleModuleError(f"{folder}: no such rules folder")
        files = sorted(p for p in folder.rglob("*.yaml") if p.is_file()
                       and not {_WORLDS, _REPLIES} & set(p.relative_to(folder).parts))
        if folder != DEFAULT_RULES and not files:
            raise RuleModuleError(f"{folder}: holds no .yaml rule files")
        layer: dict[str, Module] = {}
        for path in files:
            source = display_path(path)
            document = load_yaml_file(path)
            kind = _kind(document, source)
            if kind == "lexicon":
                read_lexicon(document, source, lexicon)
            elif kind == "module":
                module = read_module(document, source)
                if module.name in layer:
                    raise RuleModuleError(f"{source}: module {module.name!r} is defined twice "
                                          f"(also {layer[module.name].source})")
                layer[module.name] = module
        # A user folder's modules come first, so its rules take precedence.
        modules = {**layer, **{k: v for k, v in modules.items() if k not in layer}}
    check_lexicon(lexicon)
    check_keywords(lexicon)
    ruleset = RuleSet(lexicon, tuple(modules.values()))
    ruleset.compiled  # noqa: B018 - compile the lexicon's ASP now, so errors show at load
    return ruleset


# What a world's name may stand for: the kinds of the mismatch messages.
WORLD_KINDS = ("place", "person", "thing")
_WORLD_ID = re.compile(r"[a-z][a-z0-9]*(_[a-z0-9]+)*\Z")
_NUMBERED = re.compile(r"([a-z][a-z_]*?)_?([0-9]+)\Z")  # table2, side_table_2


def with_world_words(rules: RuleSet, words: Mapping[str, str], source: str) -> RuleSet:
    """The rule set with a world's ids and sorts as words, over the lexicon's own.

    `words` maps an id or sort of the world (``study_door``, ``hammer``, ``ball1``) to its
    kind (place, person, thing). An id is said with spaces for its underscores ("the
    study door"); a person's id is a name ("Jim"), anything else a noun of that sort.
    Words the lexicon has keep their meaning. The world's names come on top of every
    ``--rules`` folder, since they belong to one world only.
    """
    lexicon = copy.copy(rules.lexicon)
    lexicon.nouns, lexicon.names = dict(lexicon.nouns), dict(lexicon.names)
    lexicon.plurals = dict(lexicon.plurals)
    added, keywords = 0, grammar_keywords()
    for ident, kind in sorted(words.items()):
        if kind not in WORLD_KINDS:
            raise RuleModuleError(f"{source}: {ident!r} is a {kind!r}; a world's words are "
                                  f"{', '.join(WORLD_KINDS)}")
        word = ident.replace("_", " ")
        if not _WORLD_ID.match(ident) or word in lexicon.nouns or word in lexicon.names \
                or word in lexicon.plurals or word in lexicon.verbs or word in lexicon.adjectives \
                or keywords & set(word.split()):
            continue  # the lexicon's own word, or one the grammar reserves
        where = f"{source} ({kind} {ident})"
        if kind == "person":
            lexicon.names[word] = Name(word, ident, where)
        else:
            lexicon.nouns[word] = Noun(word, ident, where)
            if not word[-1].isdigit():  # "the tools"; ids with a number name one thing
                lexicon.plurals.setdefault(plural(word), word)
            added += _ordinal_noun(lexicon, ident, where)
        added += 1
    if not added:
        return rules
    return RuleSet(lexicon, rules.modules)


def _ordinal_noun(lexicon: Lexicon, ident: str, where: str) -> int:
    """"the second table" for an id table2 (1 when added): its number as an ordinal word."""
    numbered = _NUMBERED.match(ident)
    ordinal = {n: w for w, n in lexicon.ordinals.items()}.get(int(numbered[2])) \
        if numbered else None
    if numbered is None or ordinal is None:
        return 0
    word = f"{ordinal} {numbered[1].rstrip('_').replace('_', ' ')}"
    if word in lexicon.nouns:
        return 0
    lexicon.nouns[word] = Noun(word, ident, where)
    return 1


def _kind(document: object, source: str) -> str:
    check = Checker(source)
    document = check.mapping(document, 1, "a rule file",
                             example="'lexicon: 1' or 'module: NAME' at the top")
    if "lexicon" in document:
        check.choice(document["lexicon"], document.line_of("lexicon"),
                     "'lexicon' (the lexicon format this version reads)", (1,))
        return "lexicon"
    if "module" in document:
        return "module"
    if "cases" in document:
        return "golden"
    if "substrate" in document:  # a substrate's declaration (read by the planner)
        return "substrate"
    raise RuleModuleError(f"{source}:{document.line}: not a rule file: start it with "
                          "'lexicon: 1' (words) or 'module: NAME' (transformation rules)")
