"""The Textual workbench, headless: a teaching session end to end, keys, errors, snapshots.

Snapshots are SVG screenshots at 100×30 in tests/snapshots/; after looking at a change,
rewrite them with ``KEJIA_SNAPSHOT_UPDATE=1 pytest tests/test_tui.py``.
"""

from __future__ import annotations

import asyncio
import os
import re
import threading
import time
from collections.abc import Awaitable, Callable, Iterator
from pathlib import Path

import pytest
from textual.pilot import Pilot
from textual.widgets import OptionList, TabbedContent

from kejia.workbench.dialogue.session import Reply, Session, open_session
from kejia.workbench.tui import app as tui_app
from kejia.workbench.tui.app import CHECK_PAUSE, KejiaApp
from kejia.workbench.tui.screens.help import KEYS, HelpScreen
from kejia.workbench.tui.widgets.asp_view import AspView
from kejia.workbench.tui.widgets.drs_view import DrsView
from kejia.workbench.tui.widgets.kb_tree import KbTree
from kejia.workbench.tui.widgets.plan_view import PlanView
from kejia.workbench.tui.widgets.prompt import ErrorLine, PromptInput, complete
from tests.balance_case import FALL, NORM, PAPER_PLAN, TASK

# Every pilot test lays out whole screens (about a second each): opt-in with -m slow; CI
# runs them.
pytestmark = pytest.mark.slow

SIZE = (100, 30)
SNAPSHOTS = Path(__file__).parent / "snapshots"


@pytest.fixture()
def sessions(tmp_path: Path) -> Iterator[Callable[[], Session]]:
    """Open sessions on one KB folder (tmp_path/kb); each is closed at the end."""
    opened: list[Session] = []

    def new() -> Session:
        opened.append(open_session(tmp_path / "kb"))
        return opened[-1]

    yield new
    for session in opened:
        session.close()


def run(app: KejiaApp, body: Callable[[Pilot], Awaitable[None]]) -> None:
    """Run `body` with a pilot on `app`, headless at 100×30."""

    async def main() -> None:
        async with app.run_test(size=SIZE) as pilot:
            await pilot.pause()
            await body(pilot)

    asyncio.run(main())


async def until(pilot: Pilot, condition: Callable[[], bool], timeout: float = 30) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        assert time.monotonic() < deadline, "timed out"
        await pilot.pause(0.02)
    await pilot.pause()


async def type_in(pilot: Pilot, text: str, keys: bool = False) -> None:
    """Put `text` in the prompt: key by key, or at once (long sentences)."""
    app = pilot.app
    assert isinstance(app, KejiaApp)
    prompt = app.query_one("#prompt", PromptInput)
    prompt.focus()
    await pilot.pause()
    if keys:
        await pilot.press(*("space" if c == " " else c for c in text))
    else:
        prompt.value = text
        prompt.cursor_position = len(text)
    await pilot.pause(CHECK_PAUSE + 0.05)  # the prompt is parsed once typing pauses


async def say(pilot: Pilot, text: str, keys: bool = False) -> Reply:
    """Say `text` and wait for the reply."""
    app = pilot.app
    assert isinstance(app, KejiaApp)
    await type_in(pilot, text, keys)
    done = app.finished
    await pilot.press("enter")
    await until(pilot, lambda: app.finished > done)
    return app.replies[-1]


def snapshot(app: KejiaApp, name: str, tmp_path: Path) -> None:
    """Compare the screen with tests/snapshots/NAME.svg (KEJIA_SNAPSHOT_UPDATE=1 writes it)."""
    svg = app.export_screenshot(title="KeJia Workbench")
    path = SNAPSHOTS / f"{name}.svg"
    assert str(tmp_path) not in svg, "the temporary folder is on screen"
    assert not re.search(r"\d{4}-\d\d-\d\dT\d\d:\d\d", svg), "a taught time is on screen"
    if os.environ.get("KEJIA_SNAPSHOT_UPDATE") == "1":
        SNAPSHOTS.mkdir(exist_ok=True)
        path.write_text(svg, encoding="utf-8")
        return
    assert path.exists(), f"no {path}: write it with KEJIA_SNAPSHOT_UPDATE=1, then look at it"
    if path.read_text(encoding="utf-8") != svg:
        actual = tmp_path / f"{name}.actual.svg"
        actual.write_text(svg, encoding="utf-8")
        pytest.fail(f"screen differs from {path}; see {actual} "
                    "(KEJIA_SNAPSHOT_UPDATE=1 rewrites it after looking)")


def app_on(session: Session) -> KejiaApp:
    return KejiaApp(session, cursor_blink=False)


def kinds(app: KejiaApp) -> list[str]:
    return [reply.kind for reply in app.replies]


# --- the paper's balance session, end to end --------------------------------------------------
def test_balance_session_end_to_end(sessions, tmp_path):
    session = sessions()
    app = app_on(session)

    async def teach_and_plan(pilot: Pilot) -> None:
        await say(pilot, FALL)
        await say(pilot, NORM, keys=True)
        reply = await say(pilot, TASK, keys=True)
        assert kinds(app) == ["learned", "learned", "plan"]
        assert reply.outcome is not None
        view = app.query_one("#plan-view", PlanView)
        assert view.steps == PAPER_PLAN
        assert app.query_one("#panes", TabbedContent).active == "plan"
        steps = app.query_one("#plan-steps", OptionList)
        assert steps.option_count == 5  # the initial state and four steps
        steps.focus()
        await pilot.press("home", "down")  # step 1: the red can is picked up
        await pilot.pause()
        state = str(app.query_one("#plan-state").render())
        assert "after step 1" in state and "+ holds(holding(red_can))" in state
        assert "− holds(on(red_can,end1))" in state
        assert [s.title for s in app.query_one("#kb-tree", KbTree).sentences] == [
            f"[1] {FALL}", f"[2] {NORM}"]
        drs = app.query_one("#drs-view", DrsView).structures
        assert [d.shape for d in drs] == ["command/task"] and drs[0].text == TASK
        await pilot.press("ctrl+q")

    run(app, teach_and_plan)
    session.close()

    again = sessions()
    second = app_on(again)

    async def reopen_and_undo(pilot: Pilot) -> None:
        tree = second.query_one("#kb-tree", KbTree)
        assert [s.title for s in tree.sentences] == [f"[1] {FALL}", f"[2] {NORM}"]
        done = second.finished
        await pilot.press("ctrl+z")
        await until(pilot, lambda: second.finished > done)
        assert kinds(second) == ["undone"]
        assert [s.title for s in tree.sentences] == [f"[1] {FALL}"]
        assert [e.text for e in again.kb.active] == [FALL]

    run(second, reopen_and_undo)


def test_a_typo_is_shown_with_its_caret_and_teaches_nothing(sessions, tmp_path):
    session = sessions()
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        await type_in(pilot, "Put the tabel ")
        line = app.query_one("#error", ErrorLine)
        assert line.has_class("-shown") and not line.incomplete
        rows = line.message.splitlines()
        assert "unknown word 'tabel'" in rows[0]
        context, caret = next((rows[i - 1], row) for i, row in enumerate(rows) if "^" in row)
        assert caret.index("^") == context.index("tabel") and caret.count("^") == 5
        assert "did you mean 'table'" in line.message
        snapshot(app, "typo", tmp_path)
        reply = await say(pilot, "Put the tabel on it.")
        assert reply.kind == "error" and reply.error and reply.error["column"] == 9
        assert session.kb.entries == []
        # The dialogue shows the refused sentence with its caret; the prompt starts clean.
        assert not line.has_class("-shown")

    run(app, body)


def test_an_unfinished_sentence_is_shown_as_incomplete(sessions):
    session = sessions()
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        line = app.query_one("#error", ErrorLine)
        await type_in(pilot, "Put the")  # stops too soon: one line of what may come next
        assert line.has_class("-shown") and line.incomplete
        assert line.message.startswith("… expected") and "\n" not in line.message
        await type_in(pilot, "Put the gre")  # a word being typed is no error yet
        assert not line.has_class("-shown")
        await type_in(pilot, "Put the green can on the table.")
        assert not line.has_class("-shown")

    run(app, body)


def test_feedback_as_you_type_is_fast(sessions):
    session = sessions()
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        for text in ("Put the tabel on it", FALL, "the " * 1250, "Put\x00 the\x1b[2J can"):
            best = min(_timed(lambda t=text: app._check(t)) for _ in range(5))
            assert best < 0.05, f"{best * 1000:.0f} ms to check {text[:20]!r}"

    run(app, body)


def _timed(call: Callable[[], object]) -> float:
    start = time.perf_counter()
    call()
    return time.perf_counter() - start


# --- the busy state and Esc ---------------------------------------------------------------------
def test_escape_cancels_a_running_solve(sessions, monkeypatch):
    session = sessions()
    started, stopped = threading.Event(), threading.Event()
    cancel = session.cancel

    def slow_say(text: str) -> Reply:
        started.set()
        assert stopped.wait(10), "never cancelled"
        return Reply("unknown", "Cancelled.", said=text)

    def cancelled() -> None:
        stopped.set()
        cancel()

    monkeypatch.setattr(session, "say", slow_say)
    monkeypatch.setattr(session, "cancel", cancelled)
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        await type_in(pilot, TASK)
        await pilot.press("enter")
        await until(pilot, started.is_set)
        assert app.busy and app.query_one("#busy").has_class("-shown")
        await type_in(pilot, NORM)
        await pilot.press("enter")  # refused while busy: the line stays
        assert app.query_one("#prompt", PromptInput).value == NORM
        await pilot.press("ctrl+z")  # refused while busy too
        await pilot.press("escape")
        await until(pilot, lambda: app.finished == 1)
        assert stopped.is_set() and not app.busy
        assert not app.query_one("#busy").has_class("-shown")
        assert kinds(app) == ["unknown"]

    run(app, body)


# --- "Do it.": the last plan carried out in the simulation ----------------------------------------
def _steps_shown(app: KejiaApp) -> list[str]:
    """The executed steps' actions, as the dialogue shows them while they are carried out."""
    turns = app.query_one("#dialogue").turns  # type: ignore[attr-defined]
    return [text.split(". ", 1)[1].split(":", 1)[0] for who, text in turns
            if who == "progress" and re.match(r"\s*\d+\. ", text)]


def test_f7_carries_out_the_last_plan_showing_each_step(sessions):
    pytest.importorskip("pybullet", reason="the simulation tests need the [sim] extra: "
                        "pip install -e '.[sim]'")
    session = sessions()
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        reply = await say(pilot, "Do it.")
        assert reply.kind == "nothing" and "ask me a task first" in reply.text
        await say(pilot, FALL)
        await say(pilot, NORM)
        await say(pilot, TASK)
        done = app.finished
        await pilot.press("f7")
        await until(pilot, lambda: app.finished > done)
        assert kinds(app)[-1] == "executed"
        assert _steps_shown(app) == PAPER_PLAN
        assert "goal met in the observed state, as planned" in app.replies[-1].text
        said = [text for who, text in app.query_one("#dialogue").turns  # type: ignore[attr-defined]
                if who == "you"]
        assert said[-1] == "Do it."

    run(app, body)


def test_escape_cancels_a_plan_being_carried_out_within_a_second(sessions, monkeypatch):
    pytest.importorskip("pybullet", reason="the simulation tests need the [sim] extra: "
                        "pip install -e '.[sim]'")
    from kejia.sim_bridge import monitor

    run_action = monitor.run_action

    def slow(scene, action):  # each step takes 0.25 s
        time.sleep(0.25)
        return run_action(scene, action)

    monkeypatch.setattr(monitor, "run_action", slow)
    session = sessions()
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        await say(pilot, FALL)
        await say(pilot, NORM)
        await say(pilot, TASK)
        done = app.finished
        await type_in(pilot, "Do it.")
        await pilot.press("enter")
        await until(pilot, lambda: len(_steps_shown(app)) >= 1)
        assert app.busy == "carrying out the plan"
        pressed = time.monotonic()
        await pilot.press("escape")
        await until(pilot, lambda: app.finished > done)
        assert time.monotonic() - pressed < 1.0
        reply = app.replies[-1]
        assert reply.kind == "cancelled" and reply.execution is not None
        assert reply.execution["status"] == "cancelled"
        assert len(reply.execution["steps"]) < len(PAPER_PLAN)
        assert _steps_shown(app) == PAPER_PLAN[:len(reply.execution["steps"])]

    run(app, body)


def test_a_failure_inside_a_turn_is_shown_not_raised(sessions, monkeypatch):
    session = sessions()

    def broken(text: str) -> Reply:
        raise RuntimeError("the planner fell over")

    monkeypatch.setattr(session, "say", broken)
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        await type_in(pilot, TASK)
        await pilot.press("enter")
        await until(pilot, lambda: app.finished == 1)
        log = app.query_one("#dialogue").turns  # type: ignore[attr-defined]
        assert log[-1][0] == "error" and "the planner fell over" in log[-1][1]

    run(app, body)


# --- the KB tree ---------------------------------------------------------------------------------
def test_switching_a_sentence_off_and_on_from_the_tree(sessions):
    session = sessions()
    session.say(FALL)
    session.say(NORM)
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        tree = app.query_one("#kb-tree", KbTree)
        await pilot.press("f2")
        assert app.focused is tree
        taught = tree.root.children[0]  # the taught sentences come first
        tree.move_cursor(taught.children[1])  # [2] Nothing may fall.
        await pilot.pause()
        for on in (False, True):
            count = len(app.replies)
            await pilot.press("t")
            await until(pilot, lambda n=count: len(app.replies) > n)  # type: ignore[misc]
            assert app.replies[-1].kind == "switched"
            assert session.kb.entry(2).status == ("active" if on else "off")
            assert tree.sentences[1].on is on
        assert ":- holds(falling(X),T)." in app.query_one("#asp-view", AspView).asp
        count = len(app.replies)
        await pilot.press("delete")
        await until(pilot, lambda: len(app.replies) > count)
        assert kinds(app)[-1] == "forgotten" and len(tree.sentences) == 1
        await pilot.press("ctrl+z")
        await until(pilot, lambda: len(app.replies) > count + 1)
        assert kinds(app)[-1] == "undone" and len(tree.sentences) == 2

    run(app, body)


# --- the prompt ----------------------------------------------------------------------------------
def test_completion_comes_from_the_lexicon():
    words = ["green", "grab", "table", "tables"]
    assert complete("Put the gr", words) == "Put the green"
    assert complete("Put the Ta", words) == "Put the Table"
    assert complete("Put the table", words) is None  # a whole word stays as it is
    assert complete("Put the ", words) is None


def test_tab_takes_the_suggested_word_and_history_walks_back(sessions):
    session = sessions()
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        prompt = app.query_one("#prompt", PromptInput)
        await type_in(pilot, "Put the gr", keys=True)
        await until(pilot, lambda: bool(prompt._suggestion))
        await pilot.press("tab")
        assert prompt.value == "Put the green"
        await say(pilot, NORM)
        await say(pilot, "Undo.")
        await type_in(pilot, "draft")
        await pilot.press("up")
        assert prompt.value == "Undo."
        await pilot.press("up", "up")
        assert prompt.value == NORM
        await pilot.press("down", "down")
        assert prompt.value == "draft"

    run(app, body)


def test_completion_offers_only_words_the_grammar_allows_there(sessions):
    parser = sessions().transformer.rules.parser
    after_may = parser.next_words("Nothing may ")
    assert after_may is not None and "fall" in after_may and "for" not in after_may
    assert "table" in (parser.next_words("Put the green can on the ") or set())
    assert parser.next_words("Put teh ") is None  # not parsing so far: no grammar to ask


def test_nothing_may_f_completes_to_fall(sessions):
    app = app_on(sessions())

    async def body(pilot: Pilot) -> None:
        prompt = app.query_one("#prompt", PromptInput)
        await type_in(pilot, "Nothing may f", keys=True)
        await until(pilot, lambda: bool(prompt._suggestion))
        assert prompt._suggestion == "Nothing may fall"

    run(app, body)


def test_tab_with_nothing_to_complete_keeps_typing_in_the_prompt(sessions):
    session = sessions()
    session.say(NORM)
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        prompt = app.query_one("#prompt", PromptInput)
        await type_in(pilot, "Where is the ", keys=True)
        await pilot.press("tab", "tab", "t")  # 't' in the KB tree would switch [1] off
        await pilot.pause()
        assert app.focused is prompt and prompt.value == "Where is the t"
        assert [e.status for e in session.kb.entries] == ["active"]

    run(app, body)


def test_the_plan_pane_says_when_the_knowledge_changed_since(sessions):
    app = app_on(sessions())

    async def body(pilot: Pilot) -> None:
        await say(pilot, TASK)
        await say(pilot, NORM)
        title = app.query_one("#plan-title")
        assert "the knowledge changed since" in str(title.render())

    run(app, body)


@pytest.mark.parametrize("text, kind", [
    ("x" * 5000, "error"),
    ("Put the green can on the table and " * 140, "error"),
    ("Put\x00 the\x1b[2J green\x07 can.", "error"),
    ("#script (python) import os #end.", "error"),
    ("#include \"/etc/passwd\".", "error"),
    ("[bold red]Nothing[/] may fall.", "error"),
    ("Why?", None),
    ("Undo.", "nothing"),
    ("Put the", "error"),
])
def test_bad_input_is_a_reply_never_a_crash(sessions, text, kind):
    session = sessions()
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        reply = await say(pilot, text)
        assert kind is None or reply.kind == kind
        assert app.is_running and session.kb.entries == []
        shown = app.query_one("#dialogue").turns  # type: ignore[attr-defined]
        assert shown[-1][0] == reply.kind

    run(app, body)


def test_run_opens_the_app_on_the_session(sessions, monkeypatch):
    session = sessions()
    seen: list[Session] = []
    monkeypatch.setattr(KejiaApp, "run", lambda self: seen.append(self.session))
    tui_app.run(session)
    assert seen == [session]


# --- help ----------------------------------------------------------------------------------------
_KEY_NAMES = {"escape": "Esc", "delete": "Delete", "up": "↑", "down": "↓", "enter": "Enter",
              "tab": "Tab"}


def test_f1_lists_every_binding(sessions, tmp_path):
    session = sessions()
    app = app_on(session)
    listed = " ".join(key for key, _, _ in KEYS)
    bindings = [*KejiaApp.BINDINGS, *KbTree.BINDINGS, *PromptInput.BINDINGS, *HelpScreen.BINDINGS]
    for binding in bindings:
        for key in binding.key.split(","):  # type: ignore[union-attr]
            if key != "q":
                assert _KEY_NAMES.get(key, key.upper() if key[0] == "f" else key) in listed, key

    async def body(pilot: Pilot) -> None:
        await pilot.press("f1")
        await pilot.pause()
        assert isinstance(app.screen, HelpScreen)
        snapshot(app, "help", tmp_path)
        await pilot.press("escape")
        await pilot.pause()
        assert not isinstance(app.screen, HelpScreen)

    run(app, body)


# --- snapshots ---------------------------------------------------------------------------------
def test_snapshot_a_fresh_kb(sessions, tmp_path):
    app = app_on(sessions())

    async def body(pilot: Pilot) -> None:
        await type_in(pilot, "")
        snapshot(app, "fresh", tmp_path)

    run(app, body)


def test_snapshot_the_paper_plan(sessions, tmp_path):
    session = sessions()
    session.say(FALL)
    session.say(NORM)
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        await say(pilot, TASK)
        await type_in(pilot, "")
        snapshot(app, "plan", tmp_path)

    run(app, body)


def test_snapshot_the_kb_tree(sessions, tmp_path):
    session = sessions()
    session.say(FALL)
    session.say(NORM)
    app = app_on(session)

    async def body(pilot: Pilot) -> None:
        tree = app.query_one("#kb-tree", KbTree)
        await pilot.press("f2")
        taught = tree.root.children[0]  # the taught sentences come first
        taught.children[1].expand()
        await pilot.pause()
        tree.move_cursor(taught.children[1])
        await pilot.pause()
        snapshot(app, "kb_tree", tmp_path)

    run(app, body)


def test_the_input_history_survives_a_restart(sessions):
    first = sessions()
    first.say(NORM)
    first.say("Where is the red can?")
    first.close()
    app = app_on(sessions())

    async def body(pilot: Pilot) -> None:
        prompt = app.query_one("#prompt", PromptInput)
        prompt.focus()
        await pilot.pause()
        await pilot.press("up")
        assert prompt.value == "Where is the red can?"
        await pilot.press("up")
        assert prompt.value == NORM

    run(app, body)


# --- reading a manual (issue 12) -----------------------------------------------------------
MICROWAVE = Path(__file__).resolve().parent.parent / "examples" / "microwave"


@pytest.fixture()
def breakfast(tmp_path: Path) -> Iterator[Session]:
    """A session on a new KB for the microwave's breakfast world."""
    session = open_session(tmp_path / "oven", MICROWAVE / "breakfast.yaml")
    yield session
    session.close()


def _labels(app: KejiaApp) -> list[str]:
    tree = app.query_one("#kb-tree", KbTree)
    taught = tree.root.children[0]
    return [str(node.label) for node in taught.children]


def test_read_a_manual_its_lines_and_a_line_rephrased(breakfast):
    from kejia.workbench.tui.widgets.manual_view import ManualView

    app = app_on(breakfast)
    manual = MICROWAVE / "manual.txt"
    lines = manual.read_text(encoding="utf-8").splitlines()

    async def body(pilot: Pilot) -> None:
        reply = await say(pilot, f":read {manual}")
        assert reply.kind == "learned"
        assert "manual.txt: learned 6 sentences, 29 lines for review" in reply.text
        assert app.query_one("#panes", TabbedContent).active == "manual"
        view = app.query_one("#manual-view", ManualView)
        marks = [(m.line.line, m.learned) for m in view.lines]
        assert sum(learned for _, learned in marks) == 6 and len(marks) == 35
        assert [n for n, _ in marks] == sorted(n for n, _ in marks)  # the manual's order
        # every reason is shown under its line; a learned line has its KB id
        options = app.query_one("#manual-lines", OptionList)
        operate = next(n for n, text in enumerate(lines, 1) if "operate" in text)
        index = next(i for i, m in enumerate(view.lines) if m.line.line == operate)
        shown = str(options.get_option_at_index(index).prompt)
        assert "✗" in shown and "unknown word 'operate'" in shown
        start = next(n for n, text in enumerate(lines, 1) if "start button when" in text)
        learned = next(i for i, m in enumerate(view.lines) if m.line.line == start)
        assert "✓" in str(options.get_option_at_index(learned).prompt)
        # the learned sentences are in the KB tree with the line they were read from
        assert any(f"manual.txt:{start} If you press the start button" in label
                   for label in _labels(app))
        assert len(app.query_one("#kb-tree", KbTree).sentences) == 6
        # Enter on a line not understood puts it in the prompt …
        options.focus()
        options.highlighted = index
        await pilot.pause()
        await pilot.press("enter")
        await pilot.pause()
        prompt = app.query_one("#prompt", PromptInput)
        assert prompt.value == "Do not operate the oven when it is empty." and prompt.has_focus
        # … said otherwise, it is taught as any sentence (and not as read from the manual)
        reply = await say(pilot, "Do not push the start button while the microwave is "
                                 "heating.")
        assert reply.kind == "learned"
        assert len(app.query_one("#kb-tree", KbTree).sentences) == 7
        assert "manual.txt" not in _labels(app)[-1]

    run(app, body)


def test_f8_asks_for_a_manual_and_a_learned_line_is_shown_in_the_kb(breakfast):
    from kejia.workbench.tui.widgets.manual_view import ManualView

    app = app_on(breakfast)
    assert any(b.key == "f8" and b.show for b in KejiaApp.BINDINGS)  # in the footer

    async def body(pilot: Pilot) -> None:
        prompt = app.query_one("#prompt", PromptInput)
        await pilot.press("f8")
        await pilot.pause()
        assert prompt.value == ":read " and prompt.has_focus
        assert app.query_one("#panes", TabbedContent).active == "manual"
        # typing the command is not checked as a sentence
        await type_in(pilot, f":read {MICROWAVE / 'quick_start.md'}")
        assert "-incomplete" in app.query_one("#error", ErrorLine).classes
        done = app.finished
        await pilot.press("enter")
        await until(pilot, lambda: app.finished > done)
        assert app.replies[-1].kind == "learned"
        view = app.query_one("#manual-view", ManualView)
        first = next(i for i, m in enumerate(view.lines) if m.learned)
        ident = view.lines[first].line.entry
        await pilot.press("f8")  # read: F8 goes to the lines
        await pilot.pause()
        options = app.query_one("#manual-lines", OptionList)
        assert options.has_focus
        options.highlighted = first
        await pilot.pause()
        await pilot.press("enter")
        await pilot.pause(0.1)
        tree = app.query_one("#kb-tree", KbTree)
        assert app.query_one("#panes", TabbedContent).active == "kb" and tree.has_focus
        assert tree.cursor_node is not None and tree.cursor_node.data is not None
        assert tree.cursor_node.data.ident == ident

    run(app, body)


@pytest.mark.parametrize(("said", "says"), [
    (":read", "say which manual"),
    (":read no/such/manual.txt", "no/such/manual.txt: no such file"),
])
def test_read_without_a_file_is_a_reply_never_a_crash(breakfast, said, says):
    app = app_on(breakfast)

    async def body(pilot: Pilot) -> None:
        await type_in(pilot, said)
        await pilot.press("enter")
        await pilot.pause()
        log = app.query_one("#dialogue").turns  # type: ignore[attr-defined]
        assert log[-1][0] == "error" and says in log[-1][1]
        assert not app.busy and len(breakfast.kb.active) == 0

    run(app, body)


def test_read_a_file_that_is_not_text_is_an_error_reply(breakfast, tmp_path):
    app = app_on(breakfast)
    binary = tmp_path / "manual.bin"
    binary.write_bytes(b"Nothing may fall.\n\x00\x01binary\n")

    async def body(pilot: Pilot) -> None:
        reply = await say(pilot, f":read {binary}")
        assert reply.kind == "error" and "manual.bin:2: not text" in reply.text
        assert len(breakfast.kb.active) == 0  # refused before a sentence is said

    run(app, body)


def test_snapshot_the_manual_pane(breakfast, tmp_path, monkeypatch):
    monkeypatch.chdir(MICROWAVE.parent.parent)  # the path typed is the same on every checkout
    app = app_on(breakfast)

    async def body(pilot: Pilot) -> None:
        await say(pilot, ":read examples/microwave/manual.txt")
        await type_in(pilot, "")
        snapshot(app, "manual", tmp_path)

    run(app, body)
