"""The workbench app: the dialogue on the left, what the robot knows and plans on the right.

Every turn goes through the session (`say`, `switch`, `forget`, `undo`) in a worker
thread, so a long plan never freezes the screen: the busy line shows it running, Esc
cancels it, and anything that goes wrong is shown as a reply or a notification, never as
a traceback. While the user types, `check` parses the line (parse only, a few ms) and the
error line under the prompt shows where it goes wrong.
"""

from __future__ import annotations

import re
import threading
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any

from textual import work
from textual.app import App, ComposeResult, SystemCommand
from textual.binding import Binding
from textual.containers import Horizontal, Vertical, VerticalScroll
from textual.screen import Screen
from textual.timer import Timer
from textual.widgets import Footer, Header, Input, Static, TabbedContent, TabPane

from kejia.grammar.drs import DRS
from kejia.grammar.errors import KejiaError
from kejia.grammar.language import language_of
from kejia.kb.store import Entry
from kejia.kb.world import World
from kejia.workbench.dialogue.dialogue_acts import read_act
from kejia.workbench.dialogue.session import Reply, Session
from kejia.workbench.dialogue.state import DialogueState, TurnKind
from kejia.workbench.dialogue.templates import replies
from kejia.workbench.read_command import Reading, read_manual
from kejia.workbench.render import asp_syntax
from kejia.workbench.tui.screens.help import HelpScreen
from kejia.workbench.tui.widgets._text import plain, printable
from kejia.workbench.tui.widgets.asp_view import AspView
from kejia.workbench.tui.widgets.dialogue import BusyLine, DialogueLog
from kejia.workbench.tui.widgets.drs_view import DrsView
from kejia.workbench.tui.widgets.kb_tree import Item, KbTree
from kejia.workbench.tui.widgets.manual_view import ManualView
from kejia.workbench.tui.widgets.plan_view import PlanView
from kejia.workbench.tui.widgets.prompt import (
    ErrorLine,
    PromptInput,
    being_typed,
    typing_hint,
    world_words,
)

# Each pane on the right → the widget that takes the focus when it is shown.
PANES = {"kb": "#kb-tree", "plan": "#plan-steps", "asp": "#asp-body", "drs": "#drs-box",
         "manual": "#manual-lines"}
READ = ":read"  # ":read FILE" in the prompt reads a manual (kejia read), not said to the robot


@dataclass
class _Done:
    """What a turn in the worker gave: the reply (or the failure) and the KB after it."""

    said: str
    task: str = ""  # the task the turn planned (for an answer: the task asked about)
    reply: Reply | None = None
    failure: BaseException | None = None
    world: World | None = None
    entries: list[Entry] | None = None
    program: str = ""
    reading: Reading | None = None  # ":read FILE": the manual's lines, for the manual pane


_CHANGES_KB = ("learned", "forgotten", "undone", "switched")
CHECK_PAUSE = 0.02  # seconds without a key before the prompt is parsed


class KejiaApp(App[None]):
    """The KeJia Workbench over one session (see the module docstring)."""

    CSS_PATH = "app.tcss"
    TITLE = "KeJia Workbench"
    BINDINGS = [
        Binding("f1", "help", "Keys"),
        # Esc is named on the busy line while there is something to stop, F6 by F1: the
        # footer keeps room for the keys a newcomer looks for (80 columns)
        Binding("escape", "cancel", "Stop", show=False),
        Binding("ctrl+z", "undo", "Undo"),
        Binding("f2", "pane('kb')", "KB"),
        Binding("f3", "pane('plan')", "Plan"),
        Binding("f4", "pane('asp')", "ASP"),
        Binding("f5", "pane('drs')", "DRS"),
        Binding("f6", "focus_prompt", "Type", show=False),
        Binding("f7", "do_it", "Do it"),
        Binding("f8", "manual", "Read"),
        Binding("ctrl+q", "quit", "Quit", priority=True),
    ]

    def __init__(self, session: Session, cursor_blink: bool = True) -> None:
        super().__init__()
        self.session = session
        self.cursor_blink = cursor_blink  # off for screenshots that must not change
        self.busy = ""  # what is running now ("" when idle)
        self.idle = threading.Event()  # set while no turn runs (run() waits for it)
        self.idle.set()
        self.replies: list[Reply] = []
        self.finished = 0  # turns finished so far (tests wait on it)
        self._check_timer: Timer | None = None
        self._manual: Reading | None = None  # set by a reading in the worker, shown after
        session.progress = self._progress  # "Do it.": each step shown as it is carried out

    # --- layout --------------------------------------------------------------------------
    def compose(self) -> ComposeResult:
        """Header, the dialogue beside the panes, footer."""
        yield Header()
        with Horizontal(id="main"):
            with Vertical(id="talk"):
                yield DialogueLog(id="dialogue")
                yield ErrorLine(id="error")
                yield BusyLine(id="busy")
                rules = self.session.transformer.rules
                yield PromptInput(rules.lexicon.vocabulary(), rules.parser.next_words,
                                  placeholder="Teach, ask or give a task …  (F1: keys)",
                                  id="prompt")
            with TabbedContent(id="panes", initial="kb"):
                with TabPane("KB", id="kb"):
                    yield KbTree(id="kb-tree")
                    with VerticalScroll(id="kb-detail-box"):
                        yield Static(plain("Move to a node to see its ASP.", "dim italic"),
                                     id="kb-detail")
                with TabPane("Plan", id="plan"):
                    yield PlanView(id="plan-view")
                with TabPane("ASP", id="asp"):
                    yield AspView(id="asp-view")
                with TabPane("DRS", id="drs"), VerticalScroll(id="drs-box"):
                    yield DrsView(id="drs-view")
                with TabPane("Manual", id="manual"):
                    yield ManualView(id="manual-view")
        yield Footer(compact=True)  # every key fits on 80 columns

    def on_mount(self) -> None:
        """Show the KB and put the cursor in the prompt."""
        folder = self.session.kb.folder
        world = _file_name(self.session.kb.origin)
        self.sub_title = f"{printable(folder.name)} · {world}"
        self.query_one("#dialogue", DialogueLog).border_title = "Dialogue"
        self.query_one("#kb-detail-box").border_title = "ASP"
        prompt = self.query_one("#prompt", PromptInput)
        prompt.cursor_blink = self.cursor_blink
        prompt.history = self.session.said  # ↑ walks back into the last session too
        try:
            prompt.words.prefer(world_words(self.session.transformer.rules.lexicon,
                                            self.session.world()))
            self._show_kb(self.session.world(), list(self.session.kb.shown),
                          self.session.program())
        except Exception as error:  # shown, never a traceback
            self._internal(error)
        taught = len(self.session.kb.active)
        self.query_one("#dialogue", DialogueLog).add_note(
            f"Knowledge base '{folder.name}' on the world {world}: {taught} sentence"
            f"{'' if taught == 1 else 's'} in force. Teach, ask or give a task; F1 lists the "
            "keys.")
        prompt.focus()

    # --- typing ----------------------------------------------------------------------------
    def on_input_changed(self, event: Input.Changed) -> None:
        """Parse what is typed so far (once typing pauses) and show where it goes wrong.

        Keys that arrive faster than CHECK_PAUSE (a paste typed in key by key) are checked
        once, at the end, so the prompt never lags behind a backlog of parses.
        """
        if event.input.id != "prompt":
            return
        if self._check_timer is not None:
            self._check_timer.stop()
        if not event.value.strip():  # nothing to parse: clear at once
            self._check(event.value)
            return
        self._check_timer = self.set_timer(
            CHECK_PAUSE, lambda: self._check(self.query_one("#prompt", PromptInput).value))

    def _check(self, text: str) -> None:
        error_line = self.query_one("#error", ErrorLine)
        if self.busy or not text.strip():  # the session is busy: checked when it is done
            error_line.show("")
            return
        if text.strip().lower().startswith(READ) or READ.startswith(text.strip().lower()):
            error_line.show(":read FILE reads a manual (Enter)", incomplete=True)
            return
        try:
            problem = self.session.check(text)
        except Exception as error:  # a bug in check must not end the app
            problem = KejiaError(f"could not check the line: {error}")
        if problem is not None and self._answering(text):
            error_line.show("(an answer to the question back)", incomplete=True)
            return
        if problem is None:
            error_line.show("")
            return
        column = getattr(problem, "column", None)
        if isinstance(column, int) and being_typed(text, column):
            error_line.show(typing_hint(text, column, str(problem)), incomplete=True)
            return
        error_line.show(str(problem))

    def _answering(self, text: str) -> bool:
        """Whether `text` may be the answer to a question back (the session takes it so)."""
        return self.session.awaits_answer(text)

    def on_input_submitted(self, event: Input.Submitted) -> None:
        """Say the line to the robot."""
        if event.input.id != "prompt":
            return
        text = event.value
        if not text.strip():
            return
        if self.busy:
            self.notify(f"Still {self.busy}; Esc cancels it.", severity="warning")
            return
        prompt = self.query_one("#prompt", PromptInput)
        prompt.remember(text)
        prompt.value = ""
        if text.strip().lower().startswith(READ):
            self._read(text.strip()[len(READ):].strip(), text)
            return
        self._say(text)

    def _read(self, name: str, said: str) -> None:
        """``:read FILE``: read a manual into the KB (as kejia read), in the worker."""
        log = self.query_one("#dialogue", DialogueLog)
        log.add_key(said)
        if not name:
            log.add_reply("error", "say which manual: :read examples/microwave/manual.txt")
            return
        path = Path(name).expanduser()
        if not path.is_file():
            what = "no such file" if not path.exists() else "not a file"
            log.add_reply("error", f"{name}: {what}; :read takes a manual (plain text or "
                                   "Markdown), its path from where the workbench started")
            return
        self._run(f"reading {printable(path.name)}", lambda: self._reading(path), said)

    def _reading(self, path: Path) -> Reply:
        """The reading of `path` as one turn's reply (in the worker thread)."""
        try:
            reading = read_manual(self.session, path)
        except KejiaError as error:  # not text, a line too long: said, as kejia read says
            return Reply("error", str(error))
        self._manual = reading
        entries = [self.session.kb.entry(x.entry) for x in reading.learned
                   if x.entry is not None]
        text = (f"{reading.summary()}. The Manual pane (F8) shows each line; Enter on a "
                "line not understood puts it in the prompt to say it otherwise.")
        return Reply("refused" if reading.refused else "learned", text, entries=entries)

    def _say(self, text: str) -> None:
        lang = self.session.forced_lang or language_of(text)
        self.query_one("#dialogue", DialogueLog).add_said(text, lang)
        self._run(_label(text), lambda: self.session.say(text), text)

    def _progress(self, line: str) -> None:
        """A line of a plan being carried out, from the turn's thread: shown as it comes."""
        try:
            self.call_from_thread(self.query_one("#dialogue", DialogueLog).add_progress, line)
        except RuntimeError:
            return  # the app closed while the plan ran

    # --- turns in a worker -----------------------------------------------------------------
    def _run(self, label: str, call: Callable[[], Reply], said: str = "") -> None:
        self.busy = label
        self.idle.clear()
        self.query_one("#busy", BusyLine).start(label)
        self.query_one("#error", ErrorLine).show("")
        self._turn(call, said)

    @work(thread=True, group="turn", exit_on_error=False)
    def _turn(self, call: Callable[[], Reply], said: str) -> None:
        done = _Done(said)
        try:
            try:
                self._manual = None
                done.reply = call()
                done.reading = self._manual
                done.task = _last_task(self.session.state, self.session.lang)
                done.world, done.entries = self.session.world(), list(self.session.kb.shown)
                done.program = self.session.program()
            except Exception as error:  # shown by _finish, never a traceback
                done.failure = error
        finally:
            self.idle.set()
        try:
            self.call_from_thread(self._finish, done)
        except RuntimeError:
            return  # the app closed while the turn ran
        self.session.prepare()  # the next request's worker, forked while the user types

    def _finish(self, done: _Done) -> None:
        self.busy = ""
        self.query_one("#busy", BusyLine).stop()
        self._check(self.query_one("#prompt", PromptInput).value)
        if done.reply is not None:
            self._show_reply(done.reply, done.task or done.said)
        else:
            self.query_one("#dialogue", DialogueLog).add_reply(
                "error", f"That went wrong inside the workbench: {done.failure}")
        if done.failure is not None:
            self._internal(done.failure)
        if done.world is not None and done.entries is not None:
            self._show_kb(done.world, done.entries, done.program)
        if done.reading is not None:
            self.query_one("#manual-view", ManualView).show(done.reading)
            self.query_one("#panes", TabbedContent).active = "manual"
        self.finished += 1

    def _show_reply(self, reply: Reply, task: str) -> None:
        self.replies.append(reply)
        self.query_one("#dialogue", DialogueLog).add_reply(reply.kind, reply.text, reply.lang)
        if reply.kind in _CHANGES_KB:
            self.query_one("#plan-view", PlanView).mark_stale()
        if reply.outcome is not None:
            self.query_one("#plan-view", PlanView).show(task, reply.outcome)
            if reply.kind == "plan":
                self.query_one("#panes", TabbedContent).active = "plan"
        structures = self._structures(reply)
        if structures:
            self.query_one("#drs-view", DrsView).show(structures)

    def _structures(self, reply: Reply) -> list[DRS]:
        if reply.kind == "error" or not reply.said:
            return []
        try:
            return self.session.transformer.drs(reply.said)
        except KejiaError:  # "Why?", an answer to a question back: no sentence of its own
            return [t.drs for t in reply.translations]
        except Exception as error:  # shown, never a traceback
            self._internal(error)
            return []

    def _show_kb(self, world: World, entries: list[Entry], program: str) -> None:
        self.query_one("#kb-tree", KbTree).populate(world, entries,
                                                    _file_name(self.session.kb.origin))
        view = self.query_one("#asp-view", AspView)
        view.whole = program
        if not view.title_text or view.title_text.startswith("the whole program"):
            view.show_whole(program)

    def _internal(self, error: BaseException | None) -> None:
        message = f"{type(error).__name__}: {error}" if error else "no reply"
        self.notify(printable(message), title="Internal error", severity="error", timeout=10)

    def _refuse_busy(self) -> bool:
        if self.busy:
            self.notify(f"Still {self.busy}; Esc cancels it.", severity="warning")
        return bool(self.busy)

    # --- the manual pane -------------------------------------------------------------------
    def on_manual_view_rephrase(self, event: ManualView.Rephrase) -> None:
        """A line not understood, into the prompt: said otherwise, it is taught as any."""
        prompt = self.query_one("#prompt", PromptInput)
        prompt.value = event.text
        prompt.cursor_position = len(event.text)
        prompt.focus()
        self.query_one("#dialogue", DialogueLog).add_note(
            f"Line {event.where} of the manual is in the prompt: say it in words the "
            "workbench knows and press Enter to teach it.")

    def on_manual_view_learned(self, event: ManualView.Learned) -> None:
        """A learned line: its sentence in the KB tree."""
        self.query_one("#panes", TabbedContent).active = "kb"
        tree = self.query_one("#kb-tree", KbTree)
        tree.focus()
        tree.show_sentence(event.ident)

    # --- the KB tree -----------------------------------------------------------------------
    def on_kb_tree_toggled(self, event: KbTree.Toggled) -> None:
        """Switch a sentence off or on."""
        if not self._refuse_busy():
            label = f"switching [{event.ident}] {'on' if event.on else 'off'}"
            self.query_one("#dialogue", DialogueLog).add_key(f"(t: {label})")
            self._run(label, lambda: self.session.switch(event.ident, event.on))

    def on_kb_tree_forgotten(self, event: KbTree.Forgotten) -> None:
        """Forget a sentence."""
        if not self._refuse_busy():
            self.query_one("#dialogue", DialogueLog).add_key(f"(Delete: forget [{event.ident}])")
            self._run(f"forgetting [{event.ident}]", lambda: self.session.forget(event.ident))

    def on_kb_tree_shown(self, event: KbTree.Shown) -> None:
        """Show the ASP of the highlighted node (in the KB pane and the ASP pane)."""
        item: Item | None = event.item
        view = self.query_one("#asp-view", AspView)
        detail = self.query_one("#kb-detail", Static)
        if item is None or item.kind == "taught":
            view.show_whole()
            detail.update(plain("the whole program: see the ASP pane (F4)", "dim italic"))
            if item is None:
                self.query_one("#panes", TabbedContent).active = "asp"
            return
        view.show(item.title, item.asp)
        detail.update(asp_syntax(item.asp) if item.asp.strip()
                      else plain("(no rules)", "dim italic"))

    def get_system_commands(self, screen: Screen[Any]) -> Iterable[SystemCommand]:
        """The command palette (ctrl+p): the workbench's own actions, then Textual's."""
        for name, (title, help_text) in _PALETTE.items():
            yield SystemCommand(title, help_text, partial(self.call_later, self.run_action, name))
        yield from super().get_system_commands(screen)

    # --- actions ---------------------------------------------------------------------------
    def action_help(self) -> None:
        """Show the keys."""
        if not isinstance(self.screen, HelpScreen):
            self.push_screen(HelpScreen())

    def action_cancel(self) -> None:
        """Cancel the running turn: its worker process is killed (grounding included)."""
        if self.busy:
            self.session.cancel()
            self.query_one("#busy", BusyLine).start(f"cancelling: {self.busy}")
            self.notify("Cancelling …", timeout=2)

    def action_undo(self) -> None:
        """Take back the last change to the KB."""
        if not self._refuse_busy():
            self.query_one("#dialogue", DialogueLog).add_key("(ctrl+z: undo)")
            self._run("undoing", self.session.undo)

    def action_pane(self, name: str) -> None:
        """Show one of the panes on the right, and move there."""
        if name in PANES:
            self.query_one("#panes", TabbedContent).active = name
            self.query_one(PANES[name]).focus()

    def action_manual(self) -> None:
        """The manual pane; before any manual is read, ':read ' in the prompt to name one."""
        if self.query_one("#manual-view", ManualView).reading is not None:
            self.action_pane("manual")
            return
        self.query_one("#panes", TabbedContent).active = "manual"
        prompt = self.query_one("#prompt", PromptInput)
        if not prompt.value.strip():
            prompt.value = f"{READ} "
            prompt.cursor_position = len(prompt.value)
        prompt.focus()

    def action_do_it(self) -> None:
        """Carry out the last plan in the simulation (as saying "Do it.")."""
        if not self._refuse_busy():
            self._say("Do it.")

    def action_focus_prompt(self) -> None:
        """Put the cursor back in the prompt."""
        self.query_one("#prompt", PromptInput).focus()

    async def action_quit(self) -> None:
        """Stop a running plan and leave."""
        self.session.cancel()
        self.exit()


# The palette's commands: action → (title, what it does).
_PALETTE = {
    "pane('kb')": ("Show the KB", "the world's things and the taught sentences (F2)"),
    "pane('plan')": ("Show the plan", "the last plan, step by step, with its states (F3)"),
    "pane('asp')": ("Show the ASP", "the whole program, or the node chosen in the KB (F4)"),
    "pane('drs')": ("Show the DRS", "the last sentence's discourse structure (F5)"),
    "focus_prompt": ("Go to the prompt", "put the cursor back where you type (F6)"),
    "do_it": ("Do it", "carry out the last plan in the simulation, step by step (F7)"),
    "manual": ("Read a manual", ":read FILE in the prompt; its lines, learned or not (F8)"),
    "undo": ("Undo", "take back the last change to the KB (ctrl+z)"),
    "cancel": ("Cancel", "stop the request that is running (Esc)"),
    "help": ("Keys", "every key of the workbench (F1)"),
}


def _file_name(path: str) -> str:
    """A world file's name; an example's world.yaml with its folder (gpsr_arena/world.yaml)."""
    parts = re.split(r"[\\/]", path)
    return printable("/".join(parts[-2:]) if parts[-1] == "world.yaml" else parts[-1])


def _last_task(state: DialogueState, lang: str) -> str:
    """The task the last turn planned, with the answer given to its question back (in `lang`)."""
    last = state.last
    if last is None or last.kind is not TurnKind.TASK:
        return ""
    if not last.answer:
        return last.text
    return replies(lang)("pane_answer", task=last.text, answer=last.answer)


def _label(text: str) -> str:
    if read_act(text).kind == "do":
        return "carrying out the plan"
    short = " ".join(text.split())
    return f"working on “{short[:40]}{'…' if len(short) > 40 else ''}”"


def run(session: Session) -> None:
    """Run the workbench on `session` until the user quits."""
    app = KejiaApp(session)
    app.run()
    session.cancel()
    app.idle.wait(timeout=10)  # let a cancelled plan end before the session is closed
