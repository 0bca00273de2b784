"""Showing DRSs, ASP and golden results with rich."""

from __future__ import annotations

from rich.console import Group, RenderableType
from rich.panel import Panel
from rich.syntax import Syntax
from rich.text import Text

from kejia.grammar.drs import DRS, Atom, Box, Happening, Implication, Negation, Task


def drs_panel(drs: DRS) -> Panel:
    """A DRS as nested boxes: referents on top, conditions below, sub-boxes inside."""
    title = Text.assemble(("DRS ", "bold"), (drs.shape, "cyan"))
    body = Group(Text(drs.text, style="italic"), _box(drs.box, drs))
    return Panel(body, title=title, title_align="left", expand=False)


def _box(box: Box, drs: DRS) -> RenderableType:
    parts: list[RenderableType] = []
    if box.referents:
        refs = Text()
        for referent in box.referents:
            # ∀: "every cup" means each of them (a goal over all, a claim about each)
            refs.append(("∀" if referent.universal else "") + referent.name,
                        style="bold magenta")
            refs.append(f" {referent.phrase}  ", style="dim")
        parts.append(refs)
    for condition in box.conditions:
        parts.append(_condition(condition, drs))
    return Group(*parts) if parts else Text("(empty)", style="dim")


def _condition(condition: object, drs: DRS) -> RenderableType:
    if isinstance(condition, Negation):
        return Panel(_box(condition.box, drs), title="not", title_align="left", expand=False,
                     border_style="red")
    if isinstance(condition, Implication):
        return Group(
            Panel(_box(condition.antecedent, drs), title="if", title_align="left", expand=False,
                  border_style="yellow"),
            Panel(_box(condition.consequent, drs), title="then", title_align="left",
                  expand=False, border_style="green"))
    text = Text()
    if isinstance(condition, Task):
        text.append("NOT " if condition.negated else "", style="red bold")
        text.append(condition.verb, style="bold green")
        text.append("(" + ", ".join(f"{role}: {'+'.join(refs)}" for role, refs in
                                    condition.roles) + ")")
        source = condition.source
    elif isinstance(condition, Happening):
        text.append(f"{condition.verb}({condition.subject})", style="bold green")
        source = condition.source
    else:
        assert isinstance(condition, Atom)
        text.append(str(condition), style="bold" if condition.claim else "")
        if condition.claim:
            text.append("  claimed", style="cyan")
        source = condition.source
    if source:
        text.append(f"   {source}", style="dim")
    return text


def asp_syntax(text: str) -> Syntax:
    """ASP with Prolog highlighting (close enough: %, :-, variables)."""
    return Syntax(text, "prolog", theme="ansi_dark", background_color="default", word_wrap=True)
