"""Turns of the dialogue that speak about the dialogue itself, not about the world.

"Why?", "Forget the last sentence." and "Forget that the book is on the table." are
about what was said, and "Do it." asks for the last plan to be carried out, so the
session handles them before the LSNL grammar sees the text; everything else is a
sentence of the LSNL.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

from kejia.grammar.drs import DRS, Task
from kejia.grammar.language import detect_language

_UNDO = {"undo", "undo that", "take that back", "scratch that"}
_FORGET_LAST = {"forget the last sentence", "forget the last thing", "forget that", "forget it"}
_WHY = {"why", "why not", "why so", "why is that", "why that", "explain", "explain that"}
_DO = {"do it", "do that", "go ahead", "carry it out", "carry out the plan",
       "execute the plan", "execute it"}
_FORGET = "forget that "


@dataclass(frozen=True)
class Act:
    """What a turn asks for: say (an LSNL text), undo, why, do, forget_last, or forget."""

    kind: str
    text: str


def read_act(text: str) -> Act:
    """The act of one turn of the dialogue."""
    plain = " ".join(text.split())
    if detect_language(plain) == "zh":  # 为什么？ 撤销。 忘记 …: rules/lexicon/zh/acts.yaml
        from kejia.grammar.zh_acts import zh_act

        found = zh_act(plain)
        return Act(*found) if found is not None else Act("say", text)
    key = plain.lower().rstrip(".!?").strip()
    if key in _UNDO:
        return Act("undo", "")
    if key in _FORGET_LAST:
        return Act("forget_last", "")
    if key in _WHY:
        return Act("why", "")
    if key in _DO:
        return Act("do", "")
    if key.startswith(_FORGET):
        sentence = plain[len(_FORGET):].strip()
        return Act("forget", sentence[:1].upper() + sentence[1:])
    return Act("say", text)


def same_sentence(one: str, other: str) -> bool:
    """Whether two sentences are the same words (case, spacing, final stop aside)."""
    return words(one) == words(other)


@functools.lru_cache(maxsize=16384)  # a KB's sentences are compared with each new one
def words(text: str) -> str:
    """A sentence's words as `same_sentence` compares them (lower case, single spaces)."""
    return " ".join(text.lower().rstrip(".!? ").split())


def is_knowledge(drs: DRS) -> bool:
    """Information, causal rules, norms, and prohibitions ("Do not open the door.")."""
    if drs.mood == "question":
        return False
    tasks = [c for c in drs.box.conditions if isinstance(c, Task)]
    return drs.mood != "command" or bool(tasks) and all(t.negated for t in tasks)
