"""Text as the screen may show it: what the user typed, echoed back, stays plain text.

Chinese has no spaces between its words, so Rich and Textual fold it anywhere, and a
line may start with ``，`` or ``。``. Text with wide (CJK) characters is wrapped here
instead (`wrapped`): it may break between any two of them, but a closing sign
(``，。、；：？！）」”``) stays with the character before it and an opening one (``（「“``)
with the one after it.
Text without wide characters is left to Textual, as it was.
"""

from __future__ import annotations

import re

from rich.cells import cell_len, get_character_cell_size
from rich.text import Text
from textual.content import Content
from textual.css.styles import RulesMap
from textual.strip import Strip
from textual.style import Style
from textual.visual import RenderOptions, Visual


def printable(text: str) -> str:
    """`text` with each control character (escape, NUL, tab…) as one '?', newlines kept.

    One character for one keeps the caret of an error message under the right column.
    """
    return "".join(c if c.isprintable() or c == "\n" else "?" for c in text)


def plain(text: str, style: str = "") -> Text:
    """A rich Text of `text`, never read as markup (``[1]`` and ``[bold]`` stay as typed)."""
    return Text(printable(text), style=style)


# Signs a line must not start with (kept with the character before) or end with (kept
# with the one after): the Chinese rules of line breaking (禁则), for the signs replies use.
NO_LINE_START = frozenset("，。、；：？！）」』”’》〉】〕…%,.;:?!)]}")
NO_LINE_END = frozenset("（「『“‘《〈【〔([{")
_PIECE = re.compile(r"\s+|[^\s]")


def _units(line: str) -> list[tuple[int, int, bool]]:
    """`line` cut where it may break: (start, end, is it blank) for each unbreakable unit.

    A run of narrow characters (an English word, an id such as ``green_can``) is one
    unit, as Rich has it; each wide character is one; the signs of NO_LINE_START join the
    unit before them, those of NO_LINE_END the unit after them.
    """
    units: list[list[int]] = []  # [start, end, blank, glue to the next]
    for found in _PIECE.finditer(line):
        start, end = found.span()
        char = found.group()
        blank = char[0].isspace()
        last = units[-1] if units else None
        if last is not None and not blank and not last[2] and (
                last[3] or char in NO_LINE_START
                or (_narrow(char) and _narrow(line[last[1] - 1]))):
            last[1], last[3] = end, int(char in NO_LINE_END)  # one unit with the one before
        else:
            units.append([start, end, int(blank), int(char in NO_LINE_END)])
    return [(start, end, bool(blank)) for start, end, blank, _ in units]


def _narrow(char: str) -> bool:
    return get_character_cell_size(char) < 2


def breaks(line: str, width: int) -> list[int]:
    """Where `line` (no newline in it) breaks to fit `width` cells: its offsets, in order."""
    offsets: list[int] = []
    column, begun = 0, 0  # cells used on this line; where it began
    for start, end, blank in _units(line):
        cells = cell_len(line[start:end])
        if blank or column + cells <= width:
            column += cells  # blanks may hang past the edge: they end the line
            continue
        if line[begun:start].strip():
            offsets.append(start)
            begun, column = start, 0
        if cells <= width:
            column = cells
            continue
        for at in range(start, end):  # longer than a line: folded, a character at a time
            size = get_character_cell_size(line[at])
            if column and column + size > width:
                cut = at - 1 if line[at] in NO_LINE_START and at - 1 > begun else at
                offsets.append(cut)  # a closing sign takes the character before along
                begun, column = cut, cell_len(line[cut:at])
            column += size
    return offsets


def has_wide(text: str) -> bool:
    """Whether `text` holds a wide (CJK) character."""
    return any(get_character_cell_size(c) > 1 for c in text if ord(c) >= 0x1100)


class Wrapped(Visual):
    """Text wrapped by `breaks` at the width it is shown at (a Textual visual; styles kept).

    The lines are cut here and handed to Textual's own Content, which then has nothing
    left to wrap; ``str()`` is the text, as a Static's Content would give it.
    """

    def __init__(self, text: Text) -> None:
        self.content = Content.from_rich_text(text)
        self._cut: tuple[int, Content] | None = None

    def __str__(self) -> str:
        return self.content.plain

    def lines(self, width: int) -> Content:
        """The text with a newline at each break for `width` cells, blanks at a break dropped."""
        if self._cut is None or self._cut[0] != width:
            cut = [piece.rstrip() for line in self.content.split(allow_blank=True)
                   for piece in line.divide(breaks(line.plain, max(width, 1)))]
            self._cut = (width, Content("\n").join(cut))
        return self._cut[1]

    def render_strips(self, width: int, height: int | None, style: Style,
                      options: RenderOptions) -> list[Strip]:
        """The lines as Textual renders Content."""
        return self.lines(width).render_strips(width, height, style, options)

    def get_optimal_width(self, rules: RulesMap, container_width: int) -> int:
        """As wide as its longest line unwrapped."""
        return self.content.get_optimal_width(rules, container_width)

    def get_minimal_width(self, rules: RulesMap) -> int:
        """As narrow as its widest unit."""
        return max((cell_len(line[s:e]) for line in self.content.plain.split("\n")
                    for s, e, _ in _units(line)), default=1)

    def get_height(self, rules: RulesMap, width: int) -> int:
        """The number of lines at `width`."""
        return self.lines(width).get_height(rules, width)


def wrapped(text: Text) -> Text | Wrapped:
    """`text` to show wrapped: by `breaks` when it has wide characters, else as it is."""
    return Wrapped(text) if has_wide(text.plain) else text
