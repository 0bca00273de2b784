"""The dialogue pane: what the user said, and each reply with its kind shown as a badge.

A reply's kind is the paper's dialogue result (learned, refused, plan, clarify …); the
badge's colour says at a glance whether the turn went through. While a turn runs, the
busy line under the dialogue shows what is running and that Esc cancels it.
"""

from __future__ import annotations

import time

from rich.console import Group, RenderableType
from rich.text import Text
from textual.containers import VerticalScroll
from textual.timer import Timer
from textual.widgets import Static

from kejia.workbench.dialogue.templates import replies
from kejia.workbench.tui.widgets._text import plain, printable, wrapped
from kejia.workbench.tui.widgets.prompt import with_caret

# The badge colour of each kind of reply: green went through, yellow asks, red did not.
KIND_STYLES = {
    "learned": "black on green", "known": "black on green", "switched": "black on green",
    "forgotten": "black on green", "undone": "black on green",
    "plan": "black on cyan", "answer": "black on cyan", "explanation": "black on cyan",
    "executed": "black on green", "not_met": "white on red", "cancelled": "black on yellow",
    "clarify": "black on yellow", "nothing": "black on yellow",
    "refused": "white on red", "infeasible": "white on red", "unknown": "white on red",
    "unknown_referent": "white on red", "error": "white on red",
}
_SPINNER = "⠋⠙⠹⠸⠼⠴⠦⠧⠇⠏"
SHOWN = 600  # characters of one turn shown in the dialogue; the rest is cut


def shortened(text: str, limit: int = SHOWN) -> str:
    """`text`, cut to `limit` characters with a note of how long it was."""
    return text if len(text) <= limit else f"{text[:limit]}… ({len(text)} characters)"


def badge(kind: str, text: str = "", lang: str = "en") -> Text:
    """A reply's kind as a coloured label; only a mark when the text says it already.

    The label is the kind in words in `lang` (``label_KIND`` in rules/replies/LANG.yaml:
    "question" for clarify, 问题 in Chinese).
    """
    word = _label(kind, lang)
    said = text.split(maxsplit=1)[0].lower() if text.strip() else ""
    label = "●" if said.startswith(word[:4].lower()) else word.replace("_", " ")
    return Text(f" {label} ", style=KIND_STYLES.get(kind, "reverse"))


def _label(kind: str, lang: str) -> str:
    say = replies(lang)
    key = f"label_{kind}"
    return say(key) if key in say.replies else kind


class DialogueLog(VerticalScroll):
    """The turns so far, newest at the bottom."""

    def __init__(self, **options: str) -> None:
        super().__init__(**options)  # type: ignore[arg-type]
        self.turns: list[tuple[str, str]] = []  # (who or kind, text), as shown

    def add_said(self, text: str, lang: str = "en") -> None:
        """What the user said (`lang`: the language it is in, for "you ›")."""
        self.turns.append(("you", text))
        self._add(Text.assemble((_you(lang), "bold"), plain(shortened(text), "bold")), "said")

    def add_key(self, text: str, lang: str = "en") -> None:
        """What the user did with a key (undo, switching a sentence off)."""
        self.turns.append(("key", text))
        self._add(Text.assemble((_you(lang), "bold"), plain(text, "italic")), "said")

    def add_reply(self, kind: str, text: str, lang: str = "en") -> None:
        """What the robot answered, after a badge with the kind of the reply (in `lang`)."""
        self.turns.append((kind, text))
        text = shortened(text, 20 * SHOWN)
        if kind == "error":  # the caret must stay under its word: cut, not wrapped
            width = max(self.content_size.width - 2, 20)
            self._add(Group(badge(kind, "", lang),
                            with_caret(printable(text), width, "bold red")),
                      "reply", f"-{kind}")
            return
        self._add(Text.assemble(badge(kind, text, lang), " ", plain(text)), "reply",
                  f"-{kind}")

    def on_resize(self) -> None:
        """Keep the newest turn in view when the pane changes size (a resize, the error box)."""
        self.call_after_refresh(self.scroll_end, animate=False)

    def add_progress(self, line: str) -> None:
        """A line of a plan being carried out (a step, a divergence, a replan), as it comes."""
        self.turns.append(("progress", line))
        self._add(plain(line[2:] if line.startswith("  ") else line), "progress")  # narrow

    def add_note(self, text: str) -> None:
        """A line from the workbench itself (not the robot's)."""
        self.turns.append(("note", text))
        self._add(plain(text, "dim italic"), "note")

    def _add(self, content: RenderableType, *classes: str) -> None:
        shown = wrapped(content) if isinstance(content, Text) else content  # no ， at a start
        self.mount(Static(shown, classes=" ".join(classes)))
        self.call_after_refresh(self.scroll_end, animate=False)


def _you(lang: str) -> str:
    """The user's turn: "you › " (``label_you``)."""
    return f"{replies(lang)('label_you')} › "


class BusyLine(Static):
    """'⠋ 1.2 s  Esc cancels  working on "…"' while a turn runs; hidden otherwise."""

    def __init__(self, **options: str) -> None:
        super().__init__("", **options)  # type: ignore[arg-type]
        self._label = ""
        self._start = 0.0
        self._timer: Timer | None = None

    def start(self, label: str) -> None:
        """Show that `label` is running."""
        self._label = printable(label)
        self._start = time.monotonic()
        self.add_class("-shown")
        self._tick()
        if self._timer is None:
            self._timer = self.set_interval(0.1, self._tick)
        else:
            self._timer.resume()

    def stop(self) -> None:
        """Hide the line."""
        if self._timer is not None:
            self._timer.pause()
        self.remove_class("-shown")
        self.update("")

    def _tick(self) -> None:
        elapsed = time.monotonic() - self._start
        spin = _SPINNER[int(elapsed * 10) % len(_SPINNER)]
        self.update(Text.assemble((f"{spin} {elapsed:.1f} s", "bold"),
                                  ("  Esc cancels  ", "italic"), self._label))
