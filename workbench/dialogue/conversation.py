"""What teaching and explaining need of a dialogue, so they need not know the Session.

The session (session.py) calls teaching.py and explain.py; they are given this protocol,
which the session fulfils, and so import nothing of it.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol, TypeVar

from kejia.grammar.drs import DRS
from kejia.kb.store import Entry, KnowledgeBase
from kejia.kb.world import World
from kejia.planner.outcomes import NoPlanWithin
from kejia.planner.solving import Limits
from kejia.planner.substrate import Substrate
from kejia.transform.engine import Transformer, Translation
from kejia.workbench.dialogue.outcomes import RequestOutcome
from kejia.workbench.dialogue.reply import Reply
from kejia.workbench.dialogue.snapshot import Knowledge
from kejia.workbench.dialogue.state import DialogueState, LastTurn

T = TypeVar("T")


class Conversation(Protocol):
    """A dialogue over one knowledge base, as teaching and explaining see it."""

    kb: KnowledgeBase
    transformer: Transformer
    state: DialogueState
    hidden: int | None  # a sentence left out, to see what it changes
    verified: set[frozenset[int]]  # sets of sentences in force checked consistent
    substrate: Substrate | None  # the KB's own (--substrate), None: the household one
    max_steps: int  # the longest plan tried
    lang: str  # the language replies are in: the last sentence's, or the one forced

    def items(self) -> list[tuple[Entry, Knowledge]]:
        """The sentences in force, each with its rules and moves."""

    def in_force(self) -> tuple[tuple[Translation, ...], frozenset[int]]:
        """The translations and the ids of `items`, kept with the list (made once each)."""

    def knowledge(self) -> list[tuple[Entry, Translation]]:
        """The sentences in force with their translations."""

    def world(self) -> World:
        """The world now, with what was taught about where things are."""

    def changed(self) -> None:
        """Forget cached knowledge after the KB changed."""

    def remember(self, last: LastTurn) -> None:
        """Save what the last turn was, for "Why?"."""

    def plan(self, task: str, answer: str | None = None,
             without: int | None = None) -> RequestOutcome:
        """Plan a task with the KB (optionally leaving out one taught sentence)."""

    def ask(self, drs: DRS) -> Reply:
        """Answer a question from the KB."""

    @property
    def limits(self) -> Limits:
        """The running turn's limits (its deadline was made when it arrived)."""

    def bounded(self, call: Callable[[], T], limits: Limits | None = None) -> T | NoPlanWithin:
        """``call()`` where it can be stopped: the turn's deadline, a cancel, the memory limit."""

    def request(self, function: Callable[..., T], *arguments: Any,
                limits: Limits | None = None) -> T | NoPlanWithin:
        """``function(self, *arguments)`` as `bounded`, in a worker forked ahead when fresh."""
