"""The KB tree: the world's things where they stand, and the taught sentences.

Under *World*, each thing sits under what it is on, in or at (a can on the board's end,
the end under its board, the board in its room). Under *Taught*, each sentence in force
(●) or switched off (○), its ASP rules and, under each rule, the template rule and the
file:line it came from. Highlighting a node shows its ASP; ``t`` switches the sentence
off and on, Delete forgets it (undo brings it back).
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import cast

import clingo
from rich.text import Text
from textual.binding import Binding
from textual.message import Message
from textual.widgets import Tree
from textual.widgets.tree import TreeNode

from kejia.kb.predicates import EndOf, Hands, Holds, Located
from kejia.kb.store import Entry, TaughtRule
from kejia.kb.world import World
from kejia.workbench.tui.widgets._text import plain, printable


@dataclass(frozen=True)
class Item:
    """What a node of the tree stands for, and the ASP the ASP pane shows for it."""

    kind: str  # world | thing | taught | sentence | rule | placement
    key: str  # stays the same across refreshes (to keep nodes open and the cursor)
    title: str
    asp: str = ""  # "" for the whole composed program
    ident: int | None = None  # the sentence, for sentences and their rules
    on: bool = True


class KbTree(Tree[Item]):
    """The knowledge base as a tree (see the module docstring)."""

    BINDINGS = [
        Binding("t", "toggle_sentence", "On/off"),
        Binding("delete", "forget_sentence", "Forget"),
        Binding("w", "whole_program", "Whole program"),
    ]

    class Toggled(Message):
        """The user wants a sentence switched on (`on`) or off."""

        def __init__(self, ident: int, on: bool) -> None:
            super().__init__()
            self.ident = ident
            self.on = on

    class Forgotten(Message):
        """The user wants a sentence forgotten."""

        def __init__(self, ident: int) -> None:
            super().__init__()
            self.ident = ident

    class Shown(Message):
        """The ASP of this item should be shown (None: the whole program)."""

        def __init__(self, item: Item | None) -> None:
            super().__init__()
            self.item = item

    def __init__(self, **options: str) -> None:
        super().__init__("KB", **options)  # type: ignore[arg-type]
        self.show_root = False
        self._populated = False

    # --- building ------------------------------------------------------------------------
    def populate(self, world: World, entries: Sequence[Entry], name: str = "") -> None:
        """Show this world (called `name`) and these taught sentences.

        Open nodes stay open and the cursor stays on its node; at first the world's
        things are all shown.
        """
        opened = {n.data.key for n in self._walk() if n.data and n.is_expanded}
        cursor = self.cursor_node.data.key if self.cursor_node and self.cursor_node.data else ""
        self.clear()
        # What is taught comes first: it is what a session works on, and a world of many
        # things would push it out of view on a small terminal.
        active = sum(e.status == "active" for e in entries)
        taught = self.root.add(
            Text.assemble(("Taught", "bold"), (f"  {active} in force, "
                                               f"{len(entries) - active} off", "dim")),
            data=Item("taught", "taught", "the whole program (the world and what is taught)"))
        for entry in entries:
            _add_sentence(taught, entry)
        if not entries:
            taught.add_leaf(Text("nothing yet: type a sentence", style="dim italic"))
        world_node = self.root.add(Text.assemble(("World", "bold"),
                                                 (f"  {printable(name)}", "dim")),
                                   data=Item("world", "world", "the world", world.asp()))
        _add_world(world_node, world)
        if not self._populated:
            opened = {"world", "taught"} | {n.data.key for n in self._walk()
                                            if n.data and n.data.kind == "thing"}
        target = None
        for node in self._walk():
            if node.data and node.data.key in opened:
                node.expand()
            if node.data and node.data.key == cursor:
                target = node
        self._populated = True
        if target is not None and target.data is not None:
            self.call_after_refresh(self.move_cursor, target)
            self.post_message(self.Shown(target.data))  # its ASP may have changed

    def show_sentence(self, ident: int) -> None:
        """Move the cursor to the taught sentence `ident` (from the manual pane)."""
        node = next((n for n in self._walk() if n.data and n.data.kind == "sentence"
                     and n.data.ident == ident), None)
        if node is None:
            self.notify(f"[{ident}] is not in force any more.", severity="warning")
            return
        if node.parent is not None:
            node.parent.expand()
        self.call_after_refresh(self.move_cursor, node)

    def _walk(self) -> Iterator[TreeNode[Item]]:
        stack = list(self.root.children)
        while stack:
            node = stack.pop()
            yield node
            stack.extend(node.children)

    @property
    def sentences(self) -> list[Item]:
        """The taught sentences shown, in order."""
        taught = next((n for n in self.root.children if n.data and n.data.kind == "taught"),
                      None)
        return [n.data for n in taught.children
                if n.data and n.data.kind == "sentence"] if taught is not None else []

    # --- acting ----------------------------------------------------------------------------
    def _sentence(self) -> Item | None:
        node = self.cursor_node
        while node is not None and not (node.data and node.data.ident is not None):
            node = node.parent
        return node.data if node is not None else None

    def action_toggle_sentence(self) -> None:
        """Switch the sentence under the cursor off, or back on."""
        item = self._sentence()
        if item is None or item.ident is None:
            self.notify("Move to a taught sentence to switch it off or on.", severity="warning")
            return
        self.post_message(self.Toggled(item.ident, not item.on))

    def action_forget_sentence(self) -> None:
        """Forget the sentence under the cursor."""
        item = self._sentence()
        if item is None or item.ident is None:
            self.notify("Move to a taught sentence to forget it.", severity="warning")
            return
        self.post_message(self.Forgotten(item.ident))

    def action_whole_program(self) -> None:
        """Show the whole composed program in the ASP pane."""
        self.post_message(self.Shown(None))

    def on_tree_node_highlighted(self, event: Tree.NodeHighlighted[Item]) -> None:
        """Show the highlighted item's ASP."""
        event.stop()
        if event.node.data is not None:
            self.post_message(self.Shown(event.node.data))

    def on_tree_node_selected(self, event: Tree.NodeSelected[Item]) -> None:
        """Enter on a node (which also opens or closes it): show its ASP."""
        event.stop()
        if event.node.data is not None:
            self.post_message(self.Shown(event.node.data))


# --- the world -------------------------------------------------------------------------------
def _places(world: World) -> dict[str, tuple[str, str]]:
    """Each thing → (how, where): on/in/at the place at time 0, an end of its board."""
    found: dict[str, tuple[str, str]] = {}
    for fact in world.facts:
        if isinstance(fact, Holds) and fact.time == 0:
            symbol = cast(clingo.Symbol, fact.fluent)
            arguments = symbol.arguments if symbol.type == clingo.SymbolType.Function else []
            if len(arguments) == 2 and (str(arguments[0]) in world.things
                                        or str(arguments[0]) == ROBOT):
                found[str(arguments[0])] = (symbol.name, str(arguments[1]))
        elif isinstance(fact, EndOf):
            found[str(fact.end)] = ("of", str(fact.board))
        elif isinstance(fact, Located):
            found.setdefault(str(fact.thing), ("at", str(fact.room)))
    return found


def _facts_of(world: World) -> dict[str, list[str]]:
    lines: dict[str, list[str]] = {thing: [] for thing in world.things}
    for line in world.asp().splitlines():
        for name in set(re.findall(r"[a-z][a-z0-9_]*", line)) & lines.keys():
            lines[name].append(line)
    return lines


ROBOT = "agent"  # the robot's name in the substrate: shown in its room like the things


def _add_world(parent: TreeNode[Item], world: World) -> None:
    places = _places(world)
    inside: dict[str | None, list[str]] = {}
    things = [*world.things, *([ROBOT] if ROBOT in places else [])]
    for thing in things:
        place = places.get(thing, ("", ""))[1]
        inside.setdefault(place if place in world.things and place != thing else None,
                          []).append(thing)
    facts = _facts_of(world)
    seen: set[str] = set()

    def add(node: TreeNode[Item], thing: str) -> None:
        seen.add(thing)
        how = places.get(thing, ("", ""))[0]
        attributes = sorted(p for p, t in world.unary if t == thing and p != thing)
        if thing == ROBOT:
            hands = next((str(f.count) for f in world.facts if isinstance(f, Hands)), "?")
            attributes = [f"the robot, {hands} hand{'s' * (hands != '1')}"]
        label = Text.assemble((f"{how} " if how in ("on", "in") else "", "dim"),
                              (printable(thing), "bold"),
                              ("  " + ", ".join(attributes), "dim"))
        item = Item("thing", f"thing:{thing}", f"the world's facts about {thing}",
                    "\n".join(facts.get(thing, [])))
        children = [c for c in inside.get(thing, []) if c not in seen]
        if not children:
            node.add_leaf(label, data=item)
            return
        child = node.add(label, data=item)
        for other in children:
            add(child, other)

    for thing in inside.get(None, []):
        add(parent, thing)
    for thing in things:  # a cycle the file would not allow, shown all the same
        if thing not in seen:
            add(parent, thing)


# --- what was taught -------------------------------------------------------------------------
def _comment(text: str) -> str:
    return printable(text).replace("\n", " ")


def _rule_asp(rule: TaughtRule) -> str:
    return f"% {_comment(rule.rule)}  {_comment(rule.source)}\n{rule.asp}"


def _add_sentence(parent: TreeNode[Item], entry: Entry) -> None:
    on = entry.status == "active"
    read = f"  (read from {_comment(entry.origin)})" if entry.origin else ""
    asp = "\n".join([f"% [{entry.id}] {_comment(entry.text)}{read}"
                     + ("" if on else "  (switched off)"),
                     *(_rule_asp(r) for r in entry.rules)])
    label = Text.assemble(("● " if on else "○ ", "green" if on else "dim"),
                          (f"[{entry.id}] ", "bold"),
                          # where a manual said it (kejia read, :read): its file and line,
                          # before the sentence (a long one is cut at the pane's edge)
                          (f"{printable(entry.origin)} " if entry.origin else "", "magenta"),
                          plain(entry.text, "" if on else "dim"),
                          ("" if on else "  off", "italic dim"))
    node = parent.add(label, data=Item("sentence", f"sentence:{entry.id}",
                                       f"[{entry.id}] {printable(entry.text)}", asp,
                                       entry.id, on))
    for number, rule in enumerate(entry.rules):
        rule_node = node.add(
            Text.assemble(plain(rule.asp, "cyan" if on else "dim"),
                          ("  auxiliary" if rule.auxiliary else "", "dim italic")),
            data=Item("rule", f"rule:{entry.id}:{number}", f"a rule of [{entry.id}]",
                      _rule_asp(rule), entry.id, on))
        rule_node.add_leaf(Text.assemble(("from ", "dim"), plain(rule.rule, "italic"),
                                         ("  " + printable(rule.source), "dim")),
                           data=Item("rule", f"source:{entry.id}:{number}",
                                     f"a rule of [{entry.id}]", _rule_asp(rule), entry.id, on))
    for placement in entry.placements:
        node.add_leaf(plain(f"puts {placement.thing} {placement.relation} {placement.place}",
                            "dim"),
                      data=Item("placement", f"placement:{entry.id}:{placement.thing}",
                                f"[{entry.id}] {printable(entry.text)}", asp, entry.id, on))
