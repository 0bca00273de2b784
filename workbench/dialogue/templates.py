"""The robot's words: templates in data (``rules/replies/LANG.yaml``), one file per language.

Each reply the dialogue gives (a plan's heading, a question back, a refusal, "Why?", …)
is a template under ``replies:`` with ``{placeholder}`` fields the code fills in; the
words of a plan said aloud (verbalise.py) are under ``plan:`` and ``actions:``. A
template is text, never code: only plain ``{name}`` fields (no attributes, indexes,
conversions or format specs), and each key has the fields the code gives it, all of
them used (the one-form of a count may leave out ``{count}``; a field listed with ``?``
is offered, not needed). A template that counts
may be a mapping of forms chosen by ``count``: ``one``, ``two`` and ``other`` (which
every counted template needs). A file with a missing key, an unknown key or a wrong
field is refused with ``file:line`` when a session starts.
"""

from __future__ import annotations

import re
import string
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from kejia.grammar._yaml import Checker, LineDict, load_yaml_file
from kejia.grammar.errors import RuleModuleError
from kejia.grammar.language import LANGUAGES
from kejia.planner.outcomes import Infeasible, NoPlanWithin

FORMS = ("one", "two", "other")

# Each reply's fields, as the code fills them in.
REPLIES: dict[str, tuple[str, ...]] = {
    # plans and other outcomes of a task (explain.outcome_reply)
    "assumed": ("assumption",),
    # what a task was taken to say (request.py, categories.py build the English from these;
    # another language reads the English back: {where} is the place after its preposition)
    "assumed_someone_said": ("relation?", "place?", "where?"),
    "assumed_someone_sent": ("relation?", "place?", "where?"),
    "assumed_said": ("thing", "relation?", "place?", "where?"),
    "assumed_sent": ("thing", "relation?", "place?", "where?"),
    "assumed_found": ("things", "category", "relation?", "place?", "where?"),
    "assumed_unknown": ("place",),
    "plan_heading": ("count",),
    "plan_nothing": (),
    "plan_step": ("t", "action"),
    "plan_title": ("count",),  # the heading of the TUI's plan pane
    "ask_where": ("thing",),  # a person the task names, nowhere known (request.py)
    "ask_where_look": ("phrase",),  # … someone, nowhere known
    "ask_where_put": ("place", "options", "last"),  # a room with several surfaces
    "clarify_default": (),
    "clarify_candidates": ("candidates",),
    "clarify_which": ("phrase", "options"),
    "which_or": (),  # between the last two things asked about ("… or the red can?")
    # a candidate when each has words (named: "绿色的罐子"), or by its id only
    "clarify_option": ("thing?", "telling?", "named?"),
    "clarify_option_bare": ("thing?", "named?"),  # … when no sort tells it apart
    "clarify_option_id": ("thing", "telling"),
    "clarify_means_none": ("question", "answer"),
    "clarify_means_still": ("question", "answer", "chosen?", "chosen_named?"),
    "because_of": ("what", "source"),
    # a description that nothing, or too few things, fit (request.py: UnknownReferent)
    "no_such": ("thing",),
    "too_few": ("phrase", "needed", "count", "things?", "named?"),
    # a thing placed by a relation no fluent of the world decides (relations.py: behind)
    "undecided_relation": ("relation", "landmark"),
    # why a task is impossible (the planner's Infeasible, as data) or has no plan
    "infeasible": ("doing?", "reasons"),
    "infeasible_unmade": ("thing", "state"),
    "infeasible_unmade_term": ("fluent",),
    "infeasible_anyway": (),
    "reasons_separator": (),
    # the substrate's reasons (substrate.yaml's explanations, by id: Infeasible's data)
    "reason_too_large": ("thing", "size"),
    "reason_unreachable": ("room",),
    "reason_closed": ("doors",),
    "reason_forbids": ("sentence", "doing?"),
    "no_plan_within": ("count",),
    "no_plan_in_time": ("seconds", "count"),
    # a taught procedure a plan went through (why_task.through, why_task.followed)
    # the task as its term (heat(milk1)) or in words (doing: "加热牛奶", verbalise.task_words)
    "planned_by": ("procedure", "task?", "doing?", "steps"),
    "planned_by_from": ("procedure", "source", "task?", "doing?", "steps"),
    "plan_follows": ("task?", "doing?", "steps"),
    "steps_listed": ("count?", "numbers"),
    "full_stop": (),
    # refusals (explain.refusal) and what teaching says (teaching.py)
    "refused": (),
    "refused_sentence": ("id", "sentence"),
    "refused_fact": ("fact", "source"),
    "refused_itself": (),
    "known": ("entries",),
    "entry": ("id", "text"),
    "entries_separator": (),
    "list_separator": (),
    "not_checked": ("reason",),
    "learned": ("id", "text"),
    "learned_rule": ("asp",),
    # a taught sentence's thing placed: by id (thing, relation, place) or in words
    # (named, and where: the place after its preposition, place_on …)
    "placed_new": ("thing", "relation?", "place?", "named?", "where?"),
    "placed_now": ("thing?", "relation?", "place?", "named?", "where?"),
    "note_fits_nothing": ("phrase",),
    "already_forgotten": ("id", "text"),
    "forgot": ("id", "text"),
    "switched_on": ("id", "text"),
    "switched_off": ("id", "text"),
    "cannot_forget": ("id", "text"),
    "cannot_switch_off": ("id", "text"),
    "not_told": ("sentence", "taught"),
    "nothing_taught": (),
    "nothing_to_forget": (),
    "nothing_to_undo": (),
    "took_back": ("id", "text"),
    "in_force_again": ("id", "text"),
    "off_again": ("id", "text"),
    "forgotten_again": ("id", "text"),
    # "Why?" (explain.why)
    "nothing_to_explain": (),
    "why_refused": ("text", "because"),
    "why_learned": ("text",),
    "why_unknown": ("text", "because"),
    "why_cancelled": ("text",),
    "why_changed": ("text",),
    "why_stopped": ("text",),
    "why_checked": ("done", "total", "seconds"),
    "why_asked": ("text",),
    "why_plan": ("task", "actions"),
    "why_plan_empty": (),
    "why_plan_taught": ("reasons",),
    "why_plan_untaught": (),
    "why_plan_world": ("facts",),
    "why_plan_reason": ("id", "sentence", "instead"),
    "why_plan_impossible": ("id", "sentence", "reason"),  # without it, the task is impossible
    # without it, another plan: its actions' terms, or them in words (verbalise.plan_words)
    "why_plan_other": ("id", "sentence", "actions?", "words?"),
    "why_plan_followed": ("id", "sentence", "how"),  # a procedure the plan went through
    "why_nothing": (),
    "why_answer_reason": ("id", "sentence", "instead"),
    "why_answer_taught": ("answer", "reasons"),
    "why_answer_world": ("answer", "source"),
    # where a thing the plan handles is: by ids (thing, place) or in words (named, spot)
    "why_placed_on": ("thing?", "place?", "named?", "spot?", "source"),
    "why_placed_in": ("thing?", "place?", "named?", "spot?", "source"),
    "why_told": ("id", "text"),
    # answers to questions (answers.py); place_on … say a place after its preposition
    "answer_yes": (),
    "answer_no": (),
    "answer_where": ("thing", "places"),
    "answer_where_unknown": ("thing",),
    "answer_nothing": ("where",),
    "answer_there": ("where", "things"),
    "answer_told": ("name",),
    "answer_the": ("name",),
    "answer_sorted": ("name", "id"),
    # an end of a board: the end's and the board's ids, or the board in words (whole)
    "answer_end": ("end?", "board?", "whole?"),
    "answer_end_out": ("end?", "board?", "whole?"),
    "there": (),
    "and": (),
    "or": (),
    "place_on": ("place",),
    "place_in": ("place",),
    "place_at": ("place",),
    "place_with": ("place",),
    "place_other": ("relation", "place"),
    # "Do it." (do_it.py)
    "no_plan_yet": (),
    "no_plan_now": ("task", "reason"),
    "carrying_out": ("task", "count"),
    "cancelled_after": ("count",),
    # the TUI's labels (workbench/tui): each kind of reply's badge in the dialogue pane
    # (only a mark when the reply starts with it), the user's turn ("you ›"), and the plan
    # pane's line when there is no plan: the outcome's status (JSON) or its label
    **{f"label_{kind}": () for kind in (
        "learned", "known", "switched", "forgotten", "undone", "plan", "answer",
        "explanation", "executed", "not_met", "cancelled", "clarify", "nothing", "refused",
        "infeasible", "unknown", "unknown_referent", "error")},
    "label_you": (),
    "pane_no_plan": ("status?", "label?"),
    # the plan pane's own lines: before any task, the steps' states, a plan out of date
    "pane_no_task": (),
    "pane_initial": (),
    "pane_state_initial": (),
    "pane_state_after": ("t",),
    "pane_nothing_holds": (),
    "pane_stale": (),
    "pane_answer": ("task", "answer"),  # a task with the answer to its question back
    # kejia plan's text (commands.py): the heading, its length, the procedures, the
    # changes; instead of a plan, the planner's English (english) or the reply's words in
    # this language (said; sentence: with its full stop), the outcome's status or label
    "cli_plan": ("length", "ms"),
    "cli_length": ("count",),
    "cli_length_bound": ("count", "bound", "method?"),
    "cli_length_unbounded": ("count", "method?"),
    "cli_planned": ("procedure", "task?", "doing?", "steps"),
    "cli_changes": ("changes",),
    "cli_question": ("english?", "said?"),
    "cli_answer_with": ("candidates",),
    "cli_no_plan": ("status?", "label?", "english?", "said?", "sentence?"),
}

# A plan said in words (verbalise.py): how its phrases join and how things are named.
PLAN: dict[str, tuple[str, ...]] = {
    "say": ("steps",),
    "nothing": (),
    "separator": (),
    "last_separator": (),
    "thing": ("noun",),  # one thing named by its words: "the beer"
    "described": ("colour", "noun"),  # a sort with its colour: "red can"
    # several of one sort: "both beers", "两罐啤酒" (a field with ? may be left out)
    "things": ("count?", "noun?", "plural?", "number?", "classifier?"),
    "plural": ("noun",),
    "person": ("name",),
    "you": (),
    "it": (),
    "them": (),
    "come_back": (),
    "other": ("action",),  # an action without a template of its own
    "task": ("verb", "things"),  # a procedure's task: "heat the milk", "加热牛奶"
}


@dataclass(frozen=True)
class Template:
    """One template: its forms by count (just ``other`` when it does not count), its line."""

    forms: dict[str, str]
    line: int

    def text(self, count: int | None) -> str:
        """The form for `count` (``other`` unless one fits it)."""
        if count == 1 and "one" in self.forms:
            return self.forms["one"]
        if count == 2 and "two" in self.forms:
            return self.forms["two"]
        return self.forms["other"]


@dataclass(frozen=True)
class Templates:
    """The robot's words in one language, checked."""

    lang: str
    source: str
    replies: dict[str, Template]
    plan: dict[str, Template]
    actions: dict[str, Template]
    words: dict[str, str]  # a world's ids, sorts and colours in words (zh_words.yaml)
    plurals: dict[str, str]  # irregular plurals ("glass": "glasses")
    classifiers: dict[str, str]  # a noun's measure word ("beer": "罐"; "default")
    numbers: dict[str, str]  # counts in words ("2": "两")

    def __call__(self, key: str, count: int | None = None, **values: Any) -> str:
        """The reply `key` with its fields filled in (`count` chooses a form and is one)."""
        return _filled(self.replies[key], count, values)

    def said(self, key: str, count: int | None = None, **values: Any) -> str:
        """A piece of a plan said in words (the ``plan:`` section)."""
        return _filled(self.plan[key], count, values)

    def action(self, name: str, **values: Any) -> str | None:
        """An action said in words, or None when the file has no template for it."""
        template = self.actions.get(name)
        return _filled(template, None, values) if template is not None else None


def _filled(template: Template, count: int | None, values: dict[str, Any]) -> str:
    if count is not None:
        values = {"count": count, **values}
    return template.text(count).format_map({k: str(v) for k, v in values.items()})


_loaded: dict[str, Templates] = {}


def folder() -> Path:
    """``rules/replies/``: the templates shipped with the workbench."""
    from kejia.planner.substrate import rules_folder

    return rules_folder() / "replies"


def _known_language(lang: str) -> str:
    """`lang` when there are replies in it, else the error that lists the languages."""
    if lang not in LANGUAGES:
        raise RuleModuleError(f"no replies in language {lang!r}; the languages are: "
                              + ", ".join(LANGUAGES))
    return lang


def replies(lang: str = "en") -> Templates:
    """The templates of `lang` (read and checked once per process)."""
    found = _loaded.get(lang)
    if found is None:
        found = _loaded[lang] = load(folder() / f"{_known_language(lang)}.yaml", lang)
    return found


def check_all() -> None:
    """Read and check every language's templates (a session does it when it starts)."""
    for lang in LANGUAGES:
        replies(lang)
        sim_replies(lang)


def load(path: Path, lang: str, actions: tuple[tuple[str, tuple[str, ...]], ...] | None = None
         ) -> Templates:
    """The templates of one file, checked (`actions`: names and fields; the substrate's)."""
    if actions is None:
        actions = _substrate_actions()
    document = load_yaml_file(path)
    check = Checker(str(path))
    top = check.mapping(document, 1, "a replies file",
                        ("schema", "language", "replies", "plan", "actions", *_WORDS,
                         "plurals"), ("schema", "language", "replies", "plan", "actions"))
    check.choice(top["schema"], top.line_of("schema"), "'schema'", (1,))
    check.choice(top["language"], top.line_of("language"), "'language'", (lang,))
    section = check.mapping(top["replies"], top.line_of("replies"), "'replies'")
    replies_ = _section(check, section, "replies", REPLIES)
    plan = _section(check, check.mapping(top["plan"], top.line_of("plan"), "'plan'"),
                    "plan", PLAN)
    fields = dict(actions)
    acts = check.mapping(top["actions"], top.line_of("actions"), "'actions'")
    for name in acts:
        if name not in fields:
            raise check.fail(acts.line_of(name), f"unknown action {name!r}; the substrate's "
                             f"actions are: {', '.join(fields)}")
    said = {name: _template(check, acts, name, fields[name]) for name in acts}
    words = {key: _strings(check, top, key) for key in _WORDS}
    beside = path.with_name(f"{lang}_words.yaml")
    if beside.is_file():  # the words of things, kept apart from the replies
        more = Checker(str(beside))
        document = more.mapping(load_yaml_file(beside), 1, "a words file",
                                ("schema", *_WORDS), ("schema",))
        more.choice(document["schema"], document.line_of("schema"), "'schema'", (1,))
        for key in _WORDS:
            words[key] = {**words[key], **_strings(more, document, key)}
    return Templates(lang, str(path), replies_, plan, said, words["words"],
                     _strings(check, top, "plurals"), words["classifiers"], words["numbers"])


_WORDS = ("words", "classifiers", "numbers")


def _strings(check: Checker, top: LineDict, key: str) -> dict[str, str]:
    if key not in top:
        return {}
    found = check.mapping(top[key], top.line_of(key), repr(key))
    return {name: check.text(value, found.line_of(name), f"{key} {name!r}", nonempty=True)
            for name, value in found.items()}


def _section(check: Checker, section: LineDict, what: str,
             known: dict[str, tuple[str, ...]], english: str = "rules/replies/en.yaml"
             ) -> dict[str, Template]:
    for key in section:
        if key not in known:
            raise check.fail(section.line_of(key), f"unknown key {key!r} in {what!r}; the "
                             f"keys are those of {english}")
    missing = [key for key in known if key not in section]
    if missing:
        raise check.fail(section.line, f"{what!r} needs " + ", ".join(map(repr, missing)))
    return {key: _template(check, section, key, known[key]) for key in known}


def _template(check: Checker, section: LineDict, key: str, fields: tuple[str, ...]
              ) -> Template:
    """One template: text, or forms by count; every field known and used."""
    value, line = section[key], section.line_of(key)
    if isinstance(value, LineDict):
        if not {"count", "count?"} & set(fields):
            raise check.fail(line, f"{key!r} does not count: write it as one text")
        forms = {form: check.text(text, value.line_of(form), f"{key!r} {form}")
                 for form, text in check.keys(value, repr(key), FORMS, ("other",),
                                              noun="form").items()}
    else:
        forms = {"other": check.text(value, line, repr(key), example='"Plan of {count} steps:"')}
    for form, text in forms.items():
        at = value.line_of(form) if isinstance(value, LineDict) else line
        used = _fields(check, text, at, key)
        names = [f.rstrip("?") for f in fields]
        listed = ", ".join("{" + f + "}" for f in names) or "none"
        unknown = sorted(used - set(names))
        if unknown:
            raise check.fail(at, f"unknown placeholder {{{unknown[0]}}} in {key!r}; its "
                             f"placeholders are: {listed}")
        needed = [f for f in fields if f not in used and not f.endswith("?")
                  and not (f == "count" and form != "other")]
        if needed:
            raise check.fail(at, f"{key!r} lacks the placeholder {{{needed[0]}}}: its text "
                             f"must say it ({listed})")
    return Template(forms, line)


def _fields(check: Checker, text: str, line: int, key: str) -> set[str]:
    """The plain ``{name}`` fields of `text`; anything else in braces is refused."""
    used: set[str] = set()
    try:
        parsed = list(string.Formatter().parse(text))
    except ValueError as error:
        raise check.fail(line, f"{key!r}: {error} (write a brace itself as {{{{ or }}}})"
                         ) from None
    for _, name, spec, conversion in parsed:
        if name is None:
            continue
        if not name.isidentifier() or spec or conversion:
            shown = name + (f"!{conversion}" if conversion else "") + (f":{spec}" if spec
                                                                       else "")
            raise check.fail(line, f"{key!r}: {{{shown}}} is not a plain placeholder; a "
                             "template fills in {name} fields only")
        used.add(name)
    return used


def _substrate_actions() -> tuple[tuple[str, tuple[str, ...]], ...]:
    """The household substrate's actions, each with its fields: its parameters' sorts.

    A sort named twice (pour(object, object)) gives ``object`` and ``object2``.
    """
    from kejia.planner.substrate import default_substrate

    return tuple((action.name, field_names(action.parameters))
                 for action in default_substrate().actions)


def field_names(parameters: tuple[str, ...]) -> tuple[str, ...]:
    """The fields of an action's template: its parameters' sorts, numbered when repeated."""
    names: list[str] = []
    for sort in parameters:
        name, n = sort, 1
        while name in names:
            n += 1
            name = f"{sort}{n}"
        names.append(name)
    return tuple(names)


def reason_said(say: Templates, outcome: Infeasible | NoPlanWithin) -> str:
    """Why a task is impossible, or has no plan, in `say`'s language (from the outcome's data).

    The planner gives the reason as data beside its English text (the plan JSON's
    ``reason``); the text is said in another language only when the English templates
    give it back exactly, so a reason a caller reworded ("the first task: …") is kept.
    """
    english = replies("en")
    if _reason(english, outcome) != outcome.reason:
        return outcome.reason
    return _reason(say, outcome)


def _reason(say: Templates, outcome: Infeasible | NoPlanWithin) -> str:
    if isinstance(outcome, NoPlanWithin):
        if outcome.cancelled:
            return outcome.reason
        seconds = f"{outcome.time_limit:g}"
        within = say("no_plan_within", count=outcome.horizon)
        if outcome.reason == replies("en")("no_plan_within", count=outcome.horizon):
            return within
        return say("no_plan_in_time", seconds=seconds, count=outcome.horizon)
    reasons = [_substrate_reason(say, parts) for parts in outcome.substrate_parts] \
        if len(outcome.substrate_parts) == len(outcome.substrate_reasons) \
        else list(outcome.substrate_reasons)
    reasons = reasons or [
        say("infeasible_unmade", thing=word(say, thing), state=word(say, state)) if thing
        else say("infeasible_unmade_term", fluent=state) for thing, state in outcome.unmade]
    return say("infeasible", doing=outcome.doing,
               reasons=say("reasons_separator").join(reasons) or say("infeasible_anyway"))


def _substrate_reason(say: Templates, parts: tuple[tuple[str, tuple[str, ...]], ...]) -> str:
    """One of the substrate's reasons from its data: its parts' templates, ids as words."""
    text = ""
    for key, values in parts:
        match key, values:
            case "too_large", (thing, size):
                text += say("reason_too_large", thing=word(say, thing), size=word(say, size))
            case "unreachable", (room,):
                text += say("reason_unreachable", room=word(say, room.replace("_", " ")))
            case "closed", doors:
                named = [say.said("thing", noun=word(say, d.replace("_", " "))) for d in doors]
                text += say("reason_closed", doors=say("and").join(named))
            case "forbids", (sentence, doing):
                text += say("reason_forbids", sentence=sentence, doing=doing)
            case _:
                raise ValueError(f"a substrate reason with unknown parts: {parts!r}")
    return text


def word(say: Templates, words: str) -> str:
    """An id, sort or state in `say`'s language: its word (zh_words.yaml), else itself."""
    return say.words.get(words.replace(" ", "_"), words)


def steps_listed(say: Templates, numbers: list[int]) -> str:
    """Where a procedure's steps are in a plan: "steps 2, 4, 5 and 6"."""
    texts = [str(n) for n in numbers]
    joined = say("list_separator").join(texts[:-1]) + say("and") + texts[-1] \
        if len(texts) > 1 else "".join(texts)
    return say("steps_listed", count=len(texts), numbers=joined)


# What kejia sim says of a run (sim_bridge/report.py): rules/replies/sim.LANG.yaml.
SIM_LINES: dict[str, tuple[str, ...]] = {
    "heading": ("task", "count", "executed"),
    "step": ("t", "action", "mark", "detail"),
    "ok": (),
    "failed": (),
    "at_start": (),
    "before_step": ("step",),
    "at_step": ("step",),
    "new_request": ("where", "task"),
    "divergence": ("where", "faults"),
    "faults": ("faults",),
    "missing": ("atoms",),
    "unexpected": ("atoms",),
    "seen": ("what",),
    "display_seen": ("display", "observed", "predicted"),
    "readings_and": (),
    "nothing": (),
    "learned": ("sentence",),
    "replanned": ("actions",),
    "nothing_left": (),
    "replanned_none": ("status",),
    "repeated_press": ("action",),
    "repeated": ("action",),
    "never_happened": ("fault",),
    "stopped": ("status", "reason"),
    "gave_up": ("count",),  # why a run gave up (sim_bridge/monitor.py's reason, as data)
    "gave_up_seen": ("step", "action", "seen"),
    "seen_separator": (),
    **{f"status_{s}": () for s in ("infeasible", "no_plan", "unknown", "clarify",
                                   "unknown_referent", "error", "gave_up", "cancelled")},
    "goal": (),
    "goals_both": (),
    "goals_all": ("count",),
    "met": ("goal", "course", "build", "execute"),
    "not_met": ("goal", "course", "build", "execute"),
    "as_planned": (),
    "not_as_planned": ("divergences", "replans"),
    "divergences": ("count",),
    "replans": ("count",),
    "snapshots": ("count", "folder"),
    "detail_separator": (),
}
# What a routine says of its step (sim_bridge/routines.py, in English), in the order its
# English is matched: the English texts are read back field by field.
SIM_DETAILS: dict[str, tuple[str, ...]] = {
    "at": ("place",),
    "observed": (),
    "not_observed": ("atom",),
    "pressed": ("button",),
    "not_down": ("button",),
    "shows_nothing": ("display",),
    "shows": ("display", "readings"),
    "open": ("door",),
    "closed": ("door",),
    "no_way": ("here", "there"),
    "blocked": ("thing",),
    "out_of_reach": ("thing",),
    "too_big": ("thing",),
    "no_free_hand": (),
    "not_holding": ("thing",),
    "no_room": ("thing",),
    "not_simulated": ("action",),
    "nothing_to_simulate": (),
}
_AS_THEY_ARE = ("atom", "action", "readings")  # a detail's fields not named by words


@dataclass(frozen=True)
class SimTemplates:
    """What kejia sim says of a run, in one language, checked."""

    lang: str
    source: str
    lines: dict[str, Template]
    details: dict[str, Template]

    def __call__(self, key: str, count: int | None = None, **values: Any) -> str:
        """The line `key` with its fields filled in (`count` chooses a form and is one)."""
        return _filled(self.lines[key], count, values)

    def detail(self, english: str, named: Callable[[str], str]) -> str:
        """A routine's English detail said in this language; a part it cannot read is kept.

        `named` says a thing's id in words; readings ("heating") are said by their word.
        """
        if self.lang == "en":
            return english
        source = sim_replies("en")
        parts = english.split(source("detail_separator"))
        return self("detail_separator").join(self._part(source, p, named) for p in parts)

    def _part(self, source: SimTemplates, english: str, named: Callable[[str], str]) -> str:
        for key, template in source.details.items():
            found = read_back(template.text(None), english)
            if found is None:
                continue
            values = {f: v if f in _AS_THEY_ARE else named(v) for f, v in found.items()}
            if "readings" in values:
                say = replies(self.lang)
                values["readings"] = self("readings_and").join(
                    word(say, r) for r in values["readings"].split(source("readings_and")))
            return _filled(self.details[key], None, values)
        return english


def read_back(template: str, text: str) -> dict[str, str] | None:
    """The fields of `text` as `template` wrote them (None when it did not)."""
    pattern = "".join(re.escape(literal) + (f"(?P<{field}>.+?)" if field else "")
                      for literal, field, _, _ in string.Formatter().parse(template))
    found = re.fullmatch(pattern, text)
    return found.groupdict() if found is not None else None


_sim_loaded: dict[str, SimTemplates] = {}
_SIM_ENGLISH = "rules/replies/sim.en.yaml"


def sim_replies(lang: str = "en") -> SimTemplates:
    """The run's lines in `lang` (rules/replies/sim.LANG.yaml, read and checked once)."""
    found = _sim_loaded.get(lang)
    if found is None:
        found = _sim_loaded[lang] = load_sim(folder() / f"sim.{_known_language(lang)}.yaml",
                                             lang)
    return found


def load_sim(path: Path, lang: str) -> SimTemplates:
    """The lines of one sim file, checked as the replies are (file:line on a wrong one)."""
    document = load_yaml_file(path)
    check = Checker(str(path))
    top = check.mapping(document, 1, "a sim replies file",
                        ("schema", "language", "lines", "details"),
                        ("schema", "language", "lines", "details"))
    check.choice(top["schema"], top.line_of("schema"), "'schema'", (1,))
    check.choice(top["language"], top.line_of("language"), "'language'", (lang,))
    lines = _section(check, check.mapping(top["lines"], top.line_of("lines"), "'lines'"),
                     "lines", SIM_LINES, _SIM_ENGLISH)
    details = _section(check, check.mapping(top["details"], top.line_of("details"),
                                            "'details'"), "details", SIM_DETAILS, _SIM_ENGLISH)
    return SimTemplates(lang, str(path), lines, details)
