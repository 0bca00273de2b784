"""The ASP pane: the program of the item highlighted in the KB tree, or the whole program.

The whole program is what the planner composes from the world and the taught sentences
in force (``kejia kb export``); ``w`` goes back to it from a single item.
"""

from __future__ import annotations

from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Vertical, VerticalScroll
from textual.widgets import Static

from kejia.workbench.render import asp_syntax
from kejia.workbench.tui.widgets._text import plain


class AspView(Vertical):
    """A title saying what is shown, and the ASP, highlighted."""

    BINDINGS = [Binding("w", "whole_program", "Whole program")]

    def __init__(self, **options: str) -> None:
        super().__init__(**options)  # type: ignore[arg-type]
        self.title_text = ""
        self.asp = ""
        self.whole = ""  # the whole program, kept for `w`

    def compose(self) -> ComposeResult:
        """The title line and the scrolled program."""
        yield Static("", id="asp-title")
        with VerticalScroll(id="asp-body"):
            yield Static("", id="asp-text")

    def show(self, title: str, asp: str) -> None:
        """Show `asp` under the title `title`."""
        self.title_text, self.asp = title, asp
        self.query_one("#asp-title", Static).update(
            Text.assemble(("ASP of ", "dim"), plain(title, "bold")))
        body = asp_syntax(asp) if asp.strip() else Text("(no rules)", style="dim italic")
        self.query_one("#asp-text", Static).update(body)
        self.query_one("#asp-body", VerticalScroll).scroll_home(animate=False)

    def show_whole(self, program: str | None = None) -> None:
        """Show the whole program (the one given, or the last one given)."""
        if program is not None:
            self.whole = program
        self.show("the whole program (the world and what is taught)", self.whole)

    def action_whole_program(self) -> None:
        """Show the whole program again."""
        self.show_whole()
