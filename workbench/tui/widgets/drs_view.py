"""The DRS pane: the Discourse Representation Structure of the last sentence said.

Boxes as in the paper: referents on top, conditions below, ``if``/``then`` and ``not``
as boxes inside (``kejia parse``).
"""

from __future__ import annotations

from collections.abc import Sequence

from rich.console import Group
from rich.text import Text
from textual.widgets import Static

from kejia.grammar.drs import DRS
from kejia.workbench.render import drs_panel


class DrsView(Static):
    """The DRS of each sentence of the last turn."""

    def __init__(self, **options: str) -> None:
        super().__init__(Text("No sentence yet.", style="dim italic"), **options)  # type: ignore[arg-type]
        self.structures: list[DRS] = []

    def show(self, structures: Sequence[DRS]) -> None:
        """Show these DRSs (one per sentence)."""
        self.structures = list(structures)
        if not structures:
            self.update(Text("That turn had no sentence to show.", style="dim italic"))
            return
        self.update(Group(*(drs_panel(drs) for drs in structures)))
