"""The key list (F1): every binding of the workbench, where it works and what it does."""

from __future__ import annotations

from rich.table import Table
from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Static

# (key, where, what it does): the workbench's bindings, in the order a newcomer needs them.
KEYS: tuple[tuple[str, str, str], ...] = (
    ("Enter", "prompt", "say it: teach, ask, give a task, answer"),
    ("↑ / ↓", "prompt", "earlier / later lines said"),
    ("Tab or →", "prompt", "take the suggested word"),
    ("Esc", "anywhere", "cancel a running plan or Do it (here: close)"),
    ("ctrl+z", "anywhere", "undo the last change to the KB"),
    ("F1", "anywhere", "this list of keys"),
    ("F2 F3 F4 F5", "anywhere", "go to the KB, Plan, ASP or DRS pane"),
    ("F6", "anywhere", "back to the prompt"),
    ("F7", "anywhere", "do it: carry out the last plan in the simulation"),
    ("F8", "anywhere", "the Manual pane; before a manual is read, :read in the prompt"),
    (":read FILE", "prompt", "read a manual (kejia read): each line learned or not"),
    ("Tab / shift+Tab", "anywhere", "next / previous pane"),
    ("ctrl+q", "anywhere", "quit (all taught is saved already)"),
    ("↑ ↓ ← → space", "KB tree", "move; open or close a node"),
    ("Enter", "KB tree", "open or close, and show its ASP"),
    ("t", "KB tree", "switch the sentence off, or on again"),
    ("Delete", "KB tree", "forget the sentence (ctrl+z: back)"),
    ("w", "KB tree, ASP", "the whole composed program"),
    ("↑ ↓", "Plan steps", "a step: the state after it, below"),
    ("Enter", "Manual", "✗ line: into the prompt, to say otherwise; ✓ line: in the KB"),
)

_WORDS = ("Say \"Why?\" to hear why; \"Do it.\" to carry out the last plan in the "
          "simulation; \"Forget that …\" or \"Undo.\" take knowledge back; answer a "
          "question back by saying the answer.")


class HelpScreen(ModalScreen[None]):
    """The keys, over the workbench; Esc, F1 or q closes it."""

    BINDINGS = [Binding("escape,f1,q", "dismiss", "Close")]

    def compose(self) -> ComposeResult:
        """A table of the keys and a line on what to say."""
        table = Table(title="KeJia Workbench: keys", expand=True, show_edge=False,
                      title_style="bold")
        table.add_column("key", style="bold cyan", no_wrap=True)
        table.add_column("where", style="dim", no_wrap=True)
        table.add_column("what it does")
        for key, where, what in KEYS:
            table.add_row(key, where, what)
        with VerticalScroll(id="help-box"):
            yield Static(table, id="help-keys")
            yield Static(Text(_WORDS, style="italic"), id="help-words")
            yield Static(Text("Esc, F1 or q closes this list.", style="dim"), id="help-close")
