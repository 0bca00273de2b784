"""The manual pane: the lines of the manual read last, each learned or not understood.

``:read FILE`` in the prompt (or F8, then the file's name) reads a manual as ``kejia
read`` does (workbench/read_command.py): every sentence said to the KB with its line as
provenance. Here each line is shown in the manual's order, marked ✓ learned (with the KB
id it was taught as) or ✗ not understood (with the reason: the parser's message, "a
section heading", "a specification"). Under the list, the highlighted line in full: its
rules, or its reason. Enter on a line not understood puts its text in the prompt, to be
said again in other words and taught; Enter on a learned line shows it in the KB tree.
"""

from __future__ import annotations

from dataclasses import dataclass

from rich.text import Text
from textual.app import ComposeResult
from textual.containers import Vertical, VerticalScroll
from textual.message import Message
from textual.widgets import OptionList, Static
from textual.widgets.option_list import Option

from kejia.workbench.read_command import Line, Reading
from kejia.workbench.tui.widgets._text import plain, printable


@dataclass(frozen=True)
class ManualLine:
    """A line of the list: the manual's line, and whether it was learned."""

    line: Line
    learned: bool

    @property
    def where(self) -> str:
        """The line number, or the range of a procedure's heading and steps."""
        last = self.line.lines[-1] if self.line.lines else self.line.line
        return f"{self.line.line}-{last}" if last != self.line.line else str(self.line.line)


class ManualView(Vertical):
    """The reading of a manual (see the module docstring)."""

    class Rephrase(Message):
        """The user wants to say a line not understood in other words (into the prompt)."""

        def __init__(self, text: str, where: str) -> None:
            super().__init__()
            self.text = text
            self.where = where

    class Learned(Message):
        """The user wants to see a learned line in the KB tree."""

        def __init__(self, ident: int) -> None:
            super().__init__()
            self.ident = ident

    def __init__(self, **options: str) -> None:
        super().__init__(**options)  # type: ignore[arg-type]
        self.reading: Reading | None = None
        self.lines: list[ManualLine] = []

    def compose(self) -> ComposeResult:
        """A title line, the manual's lines, the highlighted line in full."""
        yield Static(plain("No manual read yet: type  :read FILE  in the prompt (F8).",
                           "dim italic"), id="manual-title")
        yield OptionList(id="manual-lines")
        with VerticalScroll(id="manual-detail-box"):
            yield Static("", id="manual-detail")

    def show(self, reading: Reading) -> None:
        """Show the lines of `reading`, learned and for review, in the manual's order."""
        self.reading = reading
        self.lines = sorted([ManualLine(x, True) for x in reading.learned]
                            + [ManualLine(x, False) for x in reading.review],
                            key=lambda m: (m.line.line, not m.learned))
        title = Text.assemble((printable(reading.file), "bold"), "  ",
                              (f"✓ {len(reading.learned)} learned", "green"), "  ",
                              (f"✗ {len(reading.review)} not understood", "yellow"))
        self.query_one("#manual-title", Static).update(title)
        options = self.query_one("#manual-lines", OptionList)
        options.clear_options()
        options.add_options([Option(_label(m)) for m in self.lines])
        if self.lines:
            options.highlighted = 0
        self._detail(0)

    def _detail(self, index: int | None) -> None:
        detail = self.query_one("#manual-detail", Static)
        if index is None or not 0 <= index < len(self.lines):
            detail.update("")
            return
        item = self.lines[index]
        line = item.line
        file = printable(self.reading.file) if self.reading is not None else ""
        head = Text.assemble((f"{file}:{item.where}  ", "dim"), plain(line.text, "bold"), "\n")
        if item.learned:
            ident = f"learned as [{line.entry}]" if line.entry is not None else "learned"
            rules = "\n".join(line.rules) or "(no rules)"
            detail.update(Text.assemble(head, (f"{ident} ({line.kind})\n", "green"),
                                        plain(rules, "cyan"),
                                        ("\nEnter: show it in the KB tree", "dim italic")))
        else:
            detail.update(Text.assemble(head, (f"not understood ({line.kind}): ", "yellow"),
                                        plain(line.reason),
                                        ("\nEnter: put it in the prompt to say it otherwise",
                                         "dim italic")))

    def on_option_list_option_highlighted(self, event: OptionList.OptionHighlighted) -> None:
        """Show the highlighted line in full."""
        if event.option_list.id == "manual-lines":
            event.stop()
            self._detail(event.option_index)

    def on_option_list_option_selected(self, event: OptionList.OptionSelected) -> None:
        """Enter: rephrase a line not understood, or show a learned one in the KB."""
        if event.option_list.id != "manual-lines" or not 0 <= event.option_index < len(
                self.lines):
            return
        event.stop()
        item = self.lines[event.option_index]
        if item.learned and item.line.entry is not None:
            self.post_message(self.Learned(item.line.entry))
        elif not item.learned:
            self.post_message(self.Rephrase(item.line.text, item.where))


def _label(item: ManualLine) -> Text:
    """✓ and the line for a learned one; ✗, the line, and under it why it was not learned.

    Each part on one row, cut with '…' at the pane's edge: the detail below has it all.
    """
    line = item.line
    if item.learned:
        ident = f"[{line.entry}] " if line.entry is not None else ""
        text = Text.assemble(("✓ ", "bold green"), (f"{item.where:>5} ", "dim"),
                             (ident, "green"), plain(line.text))
    else:
        text = Text.assemble(("✗ ", "bold yellow"), (f"{item.where:>5} ", "dim"),
                             plain(line.text, "dim"), "\n", " " * 8,
                             plain(_short(line.reason), "yellow"))
    text.no_wrap = True
    text.overflow = "ellipsis"
    return text


def _short(reason: str) -> str:
    """The reason's first part (the parser's hint is in the detail below the list)."""
    first = reason.split("; ")[0]
    return first if len(first) <= 70 else first[:69] + "…"
