"""The plan pane: the last task's steps, and the state of the world at the selected step.

Step 0 is the initial state. At each step the state lists what the step changed first
(made true +, ended −), then the fluents that still hold. Above the steps, the plan is
said in words, in the language of the dialogue ("I will take the red can, put it on the
table, …"). When the KB changes after a plan, the pane says the plan may be out of date.
"""

from __future__ import annotations

from collections.abc import Sequence

from rich.text import Text
from textual.app import ComposeResult
from textual.containers import Vertical, VerticalScroll
from textual.widgets import OptionList, Static
from textual.widgets.option_list import Option

from kejia.planner.outcomes import Plan
from kejia.workbench.dialogue.outcomes import RequestOutcome
from kejia.workbench.dialogue.templates import replies
from kejia.workbench.tui.widgets._text import plain, printable, wrapped


def state_text(state: Sequence[str], before: Sequence[str] | None, lang: str = "en"
               ) -> Text:
    """The fluents of `state`: first the changes (new + and ended −), then the rest.

    In a big world the step's few changes would be lost among dozens of unchanged facts.
    """
    text = Text()
    previous = set(before) if before is not None else set(state)
    for fluent in state:
        if fluent not in previous:
            text.append("+ " + printable(fluent) + "\n", style="bold green")
    for fluent in before or ():
        if fluent not in state:
            text.append("− " + printable(fluent) + "\n", style="red")
    for fluent in state:
        if fluent in previous:
            text.append("  " + printable(fluent) + "\n")
    text.rstrip()
    return text or Text(replies(lang)("pane_nothing_holds"), style="dim")


class PlanView(Vertical):
    """The steps of the last plan and the state at the highlighted one."""

    def __init__(self, **options: str) -> None:
        super().__init__(**options)  # type: ignore[arg-type]
        self.outcome: RequestOutcome | None = None
        self.states: list[tuple[str, ...]] = []
        self.words = ""  # the plan shown, said in words
        self.lang = "en"  # the language of the reply that gave the plan shown
        self._title = Text()

    def compose(self) -> ComposeResult:
        """A title line, the steps, the state."""
        lang = getattr(getattr(self.app, "session", None), "forced_lang", None) or "en"
        yield Static(wrapped(plain(replies(lang)("pane_no_task"), "dim italic")),
                     id="plan-title")
        yield OptionList(id="plan-steps")
        with VerticalScroll(id="plan-state-box"):
            yield Static("", id="plan-state")

    @property
    def steps(self) -> list[str]:
        """The actions of the plan shown, in order."""
        plan = self.outcome
        return [step.action for step in plan.steps] if isinstance(plan, Plan) else []

    def show(self, task: str, outcome: RequestOutcome | None, words: str | None = None
             ) -> None:
        """Show the outcome of planning `task` (its steps if there is a plan).

        `words`: the plan said in words; by default those of the app's reply that holds
        `outcome` (``Reply.words``). In that reply's language: the heading, and for no
        plan the question back or the reason as the reply says it (``Reply.outcome_said``).
        """
        self.outcome = outcome
        reply = next((r for r in reversed(getattr(self.app, "replies", []))
                      if getattr(r, "outcome", None) is outcome), None)
        if words is None:
            words = getattr(reply, "words", "")
        self.words = words
        lang: str = getattr(reply, "lang", None) \
            or getattr(getattr(self.app, "session", None), "lang", None) or "en"
        say = replies(lang)
        self.lang = lang
        steps = self.query_one("#plan-steps", OptionList)
        steps.clear_options()
        self.states = []
        plan = outcome
        title = self.query_one("#plan-title", Static)
        if not isinstance(plan, Plan):
            why = (getattr(reply, "outcome_said", "") or plan.said) if plan is not None else ""
            status = plan.status.value if plan is not None else "no plan"
            label = say(f"label_{plan.status.value}") if plan is not None \
                else say("label_unknown")
            self._title = Text.assemble(
                (say("pane_no_plan", status=status, label=label), "bold yellow"),
                plain(task, "italic"), "\n", plain(why))
            title.update(wrapped(self._title))
            self.query_one("#plan-state", Static).update("")
            return
        self._title = Text.assemble((say("plan_title", count=len(plan.steps)), "bold"), "  ",
                                    plain(task, "italic"))
        if words:
            self._title.append_text(Text.assemble("\n", plain(words, "green")))
        title.update(wrapped(self._title))
        self.states = [plan.initial_state, *(step.state for step in plan.steps)]
        options = [Option(Text.assemble(("  0  ", "dim"), (say("pane_initial"), "italic")))]
        options += [Option(Text.assemble((f"{step.t:>3}  ", "dim"), plain(step.action, "bold")))
                    for step in plan.steps]
        steps.add_options(options)
        steps.highlighted = len(options) - 1
        self._show_state(len(options) - 1)

    def mark_stale(self) -> None:
        """Say that the KB changed since this plan was made (give the task again)."""
        if self.outcome is None:
            return
        stale = replies(self.lang)("pane_stale")
        self.query_one("#plan-title", Static).update(wrapped(Text.assemble(
            self._title, ("\n" + stale, "italic yellow"))))

    def on_option_list_option_highlighted(self, event: OptionList.OptionHighlighted) -> None:
        """Show the state at the highlighted step."""
        event.stop()
        self._show_state(event.option_index)

    def _show_state(self, index: int) -> None:
        if not 0 <= index < len(self.states):
            return
        before = self.states[index - 1] if index else None
        say = replies(self.lang)
        label = say("pane_state_initial") if index == 0 else say("pane_state_after", t=index)
        self.query_one("#plan-state", Static).update(wrapped(Text.assemble(
            (f"{label}\n", "bold"), state_text(self.states[index], before, self.lang))))
