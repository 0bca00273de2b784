"""Text as the screen may show it: what the user typed, echoed back, stays plain text."""

from __future__ import annotations

from rich.text import Text


def printable(text: str) -> str:
    """`text` with each control character (escape, NUL, tab…) as one '?', newlines kept.

    One character for one keeps the caret of an error message under the right column.
    """
    return "".join(c if c.isprintable() or c == "\n" else "?" for c in text)


def plain(text: str, style: str = "") -> Text:
    """A rich Text of `text`, never read as markup (``[1]`` and ``[bold]`` stay as typed)."""
    return Text(printable(text), style=style)
