"""Proving emitted ASP valid: clingo parses and grounds every sentence's rules.

A ``Control`` takes each sentence as a program part of its own and grounds just that
part: a fresh Control per sentence costs 0.6 ms here, a part 0.1–0.3 ms. But a Control
keeps every part it was given, and grounding a part costs more the more it holds
(2,000 copies of "The book is on the table." went from 0.3 to 3 ms each), so a Control
takes a few dozen parts and is then replaced: the cost per sentence stays flat however
long the batch. The text comes from the engine's term model (lexicon identifiers only)
and is checked for directives, strings and '@' before clingo's parser reads it.
"""

from __future__ import annotations

import threading

import clingo

from kejia.transform.errors import CompileError

_PARTS_PER_CONTROL = 32  # measured: 8 to 128 cost alike; 2,000 grew tenfold
_FORBIDDEN = ("#", '"', "@", "\\")


class Validator:
    """Grounds one sentence's rules at a time; returns clingo's messages on failure."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._messages: list[str] = []
        self._control: clingo.Control | None = None
        self._parts = 0

    def _fresh(self) -> clingo.Control:
        self._parts = 0
        return clingo.Control(["--warn=none"], logger=self._log, message_limit=20)

    def _log(self, _code: clingo.MessageCode, message: str) -> None:
        self._messages.append(message)

    def check(self, text: str, origin: str) -> list[str]:
        """Parse and ground `text`; [] when valid, else clingo's error messages."""
        if any(sign in text for sign in _FORBIDDEN):
            raise CompileError(f"{origin}: refusing ASP with a directive, string or '@' call")
        with self._lock:
            if self._control is None or self._parts >= _PARTS_PER_CONTROL:
                self._control = self._fresh()
            self._parts += 1
            part = f"kejia_part_{self._parts}"
            self._messages = []
            try:
                self._control.add(part, [], text)
                self._control.ground([(part, [])])
            except RuntimeError:
                self._control = None  # a Control that failed is not used again
                return self._messages or ["clingo refused the program"]
            return []
