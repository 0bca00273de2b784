"""Taught sentences between the rule engine and the KB store.

A sentence enters the KB as the ASP the engine emitted, with its provenance and the
versions (content hashes) of the rule files that made it; from then on the stored ASP
is what the KB means, whatever later edits to the rule files do. Read back, every
stored rule is parsed by clingo and must be a plain rule (no directives, no '@').

Constants a sentence invents ("There is a red can on the table." → ``red_can_1``) are
named per sentence, so a second red can would clash with the first: the KB renumbers
them to fresh names when the sentence is taught.
"""

from __future__ import annotations

import functools
import hashlib
import re
from collections.abc import Iterable, Sequence
from pathlib import Path

from clingo.ast import ASTType

from kejia.grammar.drs import DRS, Box
from kejia.kb import facts
from kejia.kb.store import Entry, KnowledgeBase, KnowledgeBaseError, TaughtRule
from kejia.transform import finite
from kejia.transform._ast import parse_statements
from kejia.transform.engine import EmittedRule, Provenance, Translation
from kejia.transform.errors import CompileError
from kejia.transform.ruleset import DEFAULT_RULES
from kejia.transform.terms import Fn, Rule, rename_constants, rule_from_ast

_FORBIDDEN = ("#", '"', "@")
_ARITHMETIC = re.compile(r"[-+*/\\^&|]")  # a rule without one computes no term
_INVENTED = re.compile(r"^([a-z][a-z0-9_]*?)_(\d+)$")


def taught_rules(translation: Translation) -> list[TaughtRule]:
    """The translation's rules as the KB stores them."""
    return [TaughtRule(r.text, r.provenance.rule, r.provenance.source, r.provenance.auxiliary)
            for r in translation.rules]


def versions(translation: Translation) -> dict[str, str]:
    """Each rule file the translation came from (templates, words) → a hash of its content."""
    files = {r.provenance.source for r in translation.rules}
    files |= {source for r in translation.rules for _, source in r.provenance.words}
    found = {}
    for source in sorted(files):
        name = source.rsplit(":", 1)[0] if re.search(r":\d+$", source) else source
        digest = _hash(name)
        if digest:
            found[name] = digest
    return found


@functools.cache
def _hash(name: str) -> str:
    path = DEFAULT_RULES / name.removeprefix("rules/") if name.startswith("rules/") else Path(name)
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()[:12]
    except OSError:
        return ""


def invented(text: str) -> set[str]:
    """The constants in ASP text that look invented (``red_can_1``)."""
    return set(re.findall(r"\b[a-z][a-z0-9_]*_\d+\b", text))


def fresh_constants(translation: Translation, kb: KnowledgeBase,
                    also_taken: set[str] | frozenset[str] = frozenset()) -> Translation:
    """The translation with invented constants renumbered away from those already taught.

    `also_taken`: names the sentences before it in the same turn invented.
    """
    kept, world = kb.constants(), kb.base_world
    mine = {m for r in translation.rules for m in invented(r.text)}
    made: set[str] = set()  # names given here

    def taken(name: str) -> bool:  # asked name by name: a large KB's names are not copied
        return (name in kept or name in world.things or name in world.rooms
                or name in also_taken or name in made)

    clashing = sorted(c for c in mine if taken(c) and c not in world.things)
    if not clashing:
        return translation
    mapping: dict[str, Fn] = {}
    for name in clashing:
        match = _INVENTED.match(name)
        assert match is not None
        stem, number = match.group(1), int(match.group(2))
        while taken(f"{stem}_{number}") or f"{stem}_{number}" in mine:
            number += 1
        made.add(f"{stem}_{number}")
        mapping[name] = Fn(f"{stem}_{number}")
    rules = []
    for emitted in translation.rules:
        renamed: Rule = rename_constants(emitted.rule, mapping)
        rules.append(EmittedRule(renamed, str(renamed), emitted.provenance))
    return Translation(translation.drs, tuple(rules))


def translation(entry: Entry, kb: KnowledgeBase) -> Translation:
    """The stored sentence as a Translation the planner can compose.

    Its DRS is a placeholder holding the text and shape: the meaning is the stored ASP.
    """
    mood, _, kind = entry.shape.partition("/")
    drs = DRS(entry.text, mood, kind or "state", Box())  # type: ignore[arg-type]
    emitted = []
    for taught in entry.rules:
        rule = _parse(taught.asp, entry, kb)
        # The text is printed from the parsed rule: what reaches clingo is what was checked.
        emitted.append(EmittedRule(rule, str(rule), Provenance(
            entry.text, taught.rule, taught.source, auxiliary=taught.auxiliary)))
    return Translation(drs, tuple(emitted))


def _parse(asp: str, entry: Entry, kb: KnowledgeBase) -> Rule:
    where = f"{kb.folder / 'knowledge.yaml'}: sentence {entry.id} ({entry.text!r})"
    try:
        if any(sign in asp for sign in _FORBIDDEN):  # clingo's parser would follow #include
            raise CompileError(f"stored rules hold no directives, strings or '@' calls: {asp!r}")
        if (problem := facts.text_problem(asp)) is not None:  # before clingo wraps it
            raise CompileError(problem[1])
        statements = parse_statements(asp, where)
        if len(statements) != 1 or statements[0].ast_type != ASTType.Rule:
            raise CompileError(f"each stored rule is one plain ASP rule, not {asp!r}")
        return rule_from_ast(statements[0])
    except CompileError as error:
        detail = str(error).removeprefix(f"{where}: ")
        raise KnowledgeBaseError(f"{where}: {detail}") from None


_searched: dict[int, tuple[Translation, bool]] = {}


def _arithmetic(translation: Translation) -> bool:
    """Whether a translation's rules compute a term (looked for once per translation)."""
    kept = _searched.get(id(translation))
    if kept is None or kept[0] is not translation:
        if len(_searched) > 8192:
            _searched.clear()
        text = "\n".join(e.text for e in translation.rules)
        kept = (translation, bool(_ARITHMETIC.search(text)) and any(
            finite.computes(e.rule) for e in translation.rules))
        _searched[id(translation)] = kept
    return kept[1]


def computes(translations: Iterable[Translation]) -> bool:
    """Whether a rule of these translations computes a term (what `check_finite` walks)."""
    return any(_arithmetic(t) for t in translations)


def check_finite(entries: Sequence[tuple[Entry, Translation]], kb: KnowledgeBase) -> None:
    """Refuse stored rules that recurse through arithmetic (their grounding never ends).

    Raises:
        KnowledgeBaseError: naming the sentence and the rule, and how to mend it.
    """
    if not any(_arithmetic(t) for _, t in entries):
        return  # nothing computes a term (the usual KB): nothing to walk, however large
    rules = [(entry, emitted.rule) for entry, t in entries for emitted in t.rules]
    index = finite.unbounded([rule for _, rule in rules])
    if index is not None:
        entry, rule = rules[index]
        raise KnowledgeBaseError(
            f"{kb.folder / 'knowledge.yaml'}: sentence {entry.id} ({entry.text!r}): '{rule}' "
            f"is refused: {finite.REASON}; forget the sentence or mend the file")
