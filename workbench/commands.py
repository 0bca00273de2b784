"""The verbs of the ``kejia`` CLI; each returns its exit code."""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from kejia.grammar.errors import KejiaError, LsnlSyntaxError, SemanticError, UnknownWordError
from kejia.transform.engine import Transformer, Translation
from kejia.transform.ruleset import load_rules
from kejia.workbench.exits import EXIT_BAD_INPUT, EXIT_NEGATIVE, EXIT_OK, quiet_stdout
from kejia.workbench.input_lines import read_lines

if TYPE_CHECKING:  # the planner and rich are imported by the verbs that need them, when they run
    from rich.console import Console

    from kejia.kb.world import World
    from kejia.planner.macros import Macros
    from kejia.planner.outcomes import Plan
    from kejia.planner.substrate import Substrate
    from kejia.workbench.dialogue.outcomes import RequestOutcome
    from kejia.workbench.dialogue.templates import Templates

# The sentences of the paper's section 3 (and its case studies), for `kejia demo`.
PAPER_SENTENCES = (
    "The book is on the table.",
    "Give Jim a red bottle.",
    "An object will fall if it is on the sticking-out end of a board and there is nothing "
    "on the other end of the board.",
    "Do not open the door.",
    "Fetch two cans from the dining room.",
    "Put the green can on the table.",
)


def _console(stderr: bool = False, wrap: bool = False) -> Console:
    """A rich console that leaves quietly when the reader of a pipe goes away (``| head``).

    rich is imported here, when something is printed with it: a start-up of a verb that
    prints plain text does not pay for it.
    """
    from rich.console import Console

    class _Console(Console):
        def on_broken_pipe(self) -> None:
            """Stop writing and exit 0: a closed pipe is not a negative answer."""
            quiet_stdout()
            raise SystemExit(EXIT_OK)

    return _Console(stderr=stderr, highlight=False, soft_wrap=not wrap)


def _transformer(arguments: argparse.Namespace) -> Transformer:
    return Transformer(load_rules(arguments.rules))


def _substrate(arguments: argparse.Namespace) -> Substrate | None:
    """The substrate of --substrate DIR (None: the default household one)."""
    from kejia.planner.substrate import load_substrate

    return None if arguments.substrate is None else load_substrate(arguments.substrate)


def _lines(arguments: argparse.Namespace) -> Iterator[tuple[str, int, str]]:
    """(origin, line number, sentence) from the text argument or --file."""
    if arguments.file is None:
        if not arguments.text:
            raise KejiaError("give a sentence, e.g. kejia transform \"The book is on the "
                             "table.\", or --file FILE")
        yield "<text>", 1, arguments.text
        return
    if arguments.text:
        raise KejiaError("give either a sentence or --file, not both")
    origin = "<stdin>" if str(arguments.file) == "-" else str(arguments.file)
    for number, line in read_lines(arguments.file):
        if line.strip() and not line.lstrip().startswith("#"):
            yield origin, number, line


def _error_json(error: KejiaError) -> dict[str, Any]:
    kind = ("unknown_word" if isinstance(error, UnknownWordError) else
            "semantic" if isinstance(error, SemanticError) else
            "syntax" if isinstance(error, LsnlSyntaxError) else
            "compile")
    data: dict[str, Any] = {"kind": kind, "message": str(error)}
    if isinstance(error, LsnlSyntaxError):
        data.update(reason=error.reason, column=error.column, expected=list(error.expected),
                    hint=error.hint)
    return data


def _where(origin: str, number: int, error: KejiaError) -> str:
    if isinstance(error, LsnlSyntaxError) and error.line:
        column = error.column
        text = str(error).split("\n", 1)
        rest = text[0].split(": ", 1)[1] if ": " in text[0] else text[0]
        tail = ("\n" + text[1]) if len(text) > 1 else ""
        return f"{origin}:{number + error.line - 1}:{column}: {rest}{tail}"
    return f"{origin}:{number}: {error}"


def _each_sentence(arguments: argparse.Namespace, convert: Callable[[str], list[Any]],
                   show: Callable[[Any], None], as_json: Callable[[Any], dict[str, Any]]) -> int:
    """Convert every sentence, printing each result or error; 2 when any sentence failed."""
    errors: list[Console] = []  # made at the first error: most runs print none
    failed = total = 0
    for origin, number, sentence in _lines(arguments):
        total += 1
        try:
            results = convert(sentence)
        except KejiaError as error:
            failed += 1
            if arguments.json:
                print(json.dumps({"line": number, "sentence": sentence, "ok": False,
                                  "error": _error_json(error)}))
            else:
                errors = errors or [_console(stderr=True)]
                errors[0].print(_where(origin, number, error), markup=False, soft_wrap=True)
            continue
        for result in results:
            if arguments.json:
                print(json.dumps({"line": number, **as_json(result)}))
            else:
                show(result)
    if arguments.file is not None and failed:
        errors = errors or [_console(stderr=True)]
        errors[0].print(f"{failed} of {total} sentences failed", markup=False)
    return EXIT_BAD_INPUT if failed else EXIT_OK


def run_transform(arguments: argparse.Namespace) -> int:
    """Print the ASP of each sentence (or its error); exit 2 when any sentence failed."""
    transformer = _transformer(arguments)

    def show(translation: Translation) -> None:
        print(translation.text(), end="\n\n")

    return _each_sentence(arguments, transformer.translate, show, Translation.to_json)


def run_parse(arguments: argparse.Namespace) -> int:
    """Print the DRS of each sentence (or its error); exit 2 when any sentence failed."""
    from kejia.workbench.render import drs_panel

    transformer = _transformer(arguments)
    out = _console(wrap=True)
    return _each_sentence(arguments, transformer.drs, lambda drs: out.print(drs_panel(drs)),
                          lambda drs: {"ok": True, **drs.to_json()})


def run_demo(arguments: argparse.Namespace) -> int:
    """Show the DRS and ASP of the paper's sentences."""
    from rich.rule import Rule

    from kejia.workbench.render import asp_syntax, drs_panel

    transformer = _transformer(arguments)
    out = _console(wrap=True)
    out.print(Rule("KeJia Workbench: the paper's sentences, through DRS to ASP"))
    for sentence in PAPER_SENTENCES:
        for translation in transformer.translate(sentence):
            out.print()
            out.print(f"[bold]» {sentence}[/bold]")
            out.print(drs_panel(translation.drs))
            out.print(asp_syntax(translation.text()))
    out.print()
    out.print("Try: kejia tui (teach the robot in the terminal)  ·  kejia transform \"Bring me "
              "the book and give Jim a red bottle.\"  ·  kejia parse --json \"…\"  ·  kejia test",
              markup=False)
    return EXIT_OK


def run_test(arguments: argparse.Namespace) -> int:
    """Run the golden suites (tests/golden by default), optionally updating failed cases."""
    from kejia.workbench.runners.golden_report import run_golden

    paths = arguments.paths or [Path("tests/golden")]
    return run_golden(paths, arguments.rules, update=arguments.update, quiet=arguments.quiet)


def run_bench(arguments: argparse.Namespace) -> int:
    """Run the benchmark named on the command line."""
    from kejia.workbench.bench import suites as bench

    return bench.run(arguments)


def run_plan(arguments: argparse.Namespace) -> int:
    """Plan the task in the world with the taught sentences.

    Exit 0 for a plan; 1 for a question back, an unknown referent, an impossible task or no
    plan within the horizon; 2 for bad input.
    """
    from kejia.kb.world import load_world
    from kejia.planner.outcomes import Plan
    from kejia.planner.solving import Limits
    from kejia.workbench.dialogue.bounded import within
    from kejia.workbench.dialogue.outcomes import RequestError
    from kejia.workbench.dialogue.request import plan_request
    from kejia.workbench.world_words import rules_for

    check_limits(arguments)
    limits = Limits.within(arguments.time_limit)  # the request has arrived
    rules, substrate = load_rules(arguments.rules), _substrate(arguments)
    macros = macro_files(getattr(arguments, "macros", None) or [], substrate)

    def request() -> RequestOutcome:  # in the worker: reading the world is bounded too
        world = load_world(arguments.world)
        transformer = Transformer(rules_for(rules, world))  # the world's names are words
        return plan_request(transformer, world, arguments.task,
                            arguments.teach, arguments.answer, arguments.max_steps,
                            arguments.time_limit, substrate=substrate, limits=limits,
                            strategy=getattr(arguments, "planner", "auto"), macros=macros)

    outcome = within(request, limits, arguments.memory_limit)
    words = said(outcome, arguments) if getattr(arguments, "say", False) else None  # --say
    if arguments.json:
        print(json.dumps({**said_json(outcome, arguments),
                          **({} if words is None else {"words": words})}, ensure_ascii=False))
    else:
        _print_outcome(outcome, _language(arguments), load_world(arguments.world))
        if words:
            print(words)
    if isinstance(outcome, RequestError):
        return EXIT_BAD_INPUT
    return EXIT_OK if isinstance(outcome, Plan) else EXIT_NEGATIVE


def said_json(outcome: RequestOutcome, arguments: argparse.Namespace) -> dict[str, Any]:
    """``--json``: schema 1 with ``lang`` and ``said``, in the task's language (or --lang's)."""
    from kejia.kb.world import load_world
    from kejia.workbench.dialogue.explain import outcome_json

    return outcome_json(outcome, load_world(arguments.world), _language(arguments))


def _language(arguments: argparse.Namespace) -> str:
    """The language kejia plan answers in: --lang's, or the task's."""
    from kejia.grammar.language import language_of

    return getattr(arguments, "lang", None) or language_of(arguments.task or "")


def said(outcome: RequestOutcome, arguments: argparse.Namespace) -> str:
    """``--say``: the plan in words, in the task's language (or --lang's); "" for no plan."""
    from kejia.kb.world import load_world
    from kejia.workbench.dialogue.verbalise import outcome_words

    return outcome_words(outcome, load_world(arguments.world), arguments.task,
                         getattr(arguments, "lang", None), _substrate(arguments))


def macro_files(paths: Sequence[Path], substrate: Substrate | None) -> Macros | None:
    """The macros of --macros FILE… as one set (None: the substrate's own file).

    Each file is checked as rules/macros/ files are (file:line, exit 2); read before the
    worker is forked, so a mistake is reported at once.
    """
    from kejia.planner.macros import MacroError, load_macros
    from kejia.planner.macros import Macros as MacroSet
    from kejia.planner.substrate import default_substrate

    if not paths:
        return None
    substrate = substrate or default_substrate()
    paths = list(dict.fromkeys(Path(path).resolve() for path in paths))  # a file given twice
    for path in paths:
        if not path.is_file():
            raise KejiaError(f"--macros {path}: no such file")
    files = [load_macros(path, substrate) for path in paths]
    seen: dict[str, Path] = {}
    for found in files:
        for task in found.tasks:
            if task.name in seen:
                raise MacroError(f"{found.path}:{task.line}: task {task.name!r} is also in "
                                 f"{seen[task.name]}: give it another name")
            seen[task.name] = found.path
    # the primitives the macro level may use: every one if any file leaves them open
    listed = [found.primitives for found in files]
    primitives = None if any(p is None for p in listed) else tuple(
        dict.fromkeys(p for found in listed if found is not None for p in found))
    return MacroSet(files[0].path, files[0].substrate,
                  tuple(t for found in files for t in found.tasks), primitives)


def check_limits(arguments: argparse.Namespace) -> None:
    """--max-steps, --time-limit and --memory-limit within their ranges (and its default)."""
    from kejia.planner.worker import default_memory_limit

    if arguments.memory_limit is None:
        arguments.memory_limit = default_memory_limit()
    if not 0 <= getattr(arguments, "max_steps", 0) <= 200:  # teach has no plans
        raise KejiaError("--max-steps is a whole number from 0 to 200")
    if not 0 < arguments.time_limit <= 3600:
        raise KejiaError("--time-limit is a number of seconds from 0 to 3600")
    if not 64 <= arguments.memory_limit <= 2**20:
        raise KejiaError("--memory-limit is a number of megabytes from 64 to 1048576")


def _length(plan: Plan, say: Templates) -> str:
    """"4 steps"; a hierarchical plan says how close: "32 steps; at least 18, hierarchical"."""
    if plan.method == "flat":
        return say("cli_length", count=len(plan.steps))  # shortest
    if plan.lower_bound is None:
        return say("cli_length_unbounded", count=len(plan.steps), method=plan.method)
    return say("cli_length_bound", count=len(plan.steps), bound=plan.lower_bound,
               method=plan.method)


def _print_outcome(outcome: RequestOutcome, lang: str = "en", world: World | None = None
                   ) -> None:
    """A task's outcome for a reader: the plan and what it changes, or the words instead.

    In `lang` (the task's), from the reply templates (``cli_*``); the question back and
    the reason as the dialogue says them in it (about `world`'s things), the planner's
    English in English.
    """
    from kejia.planner.outcomes import Infeasible, Plan
    from kejia.workbench.dialogue.explain import assumption_said, outcome_said
    from kejia.workbench.dialogue.outcomes import Clarification
    from kejia.workbench.dialogue.templates import replies, steps_listed
    from kejia.workbench.dialogue.verbalise import task_words

    say = replies(lang)
    said = outcome_said(outcome, world, lang) if world is not None else outcome.said
    match outcome:
        case Plan():
            for assumption in outcome.assumed:
                taken = assumption_said(say, assumption)
                print(say("assumed", assumption=taken[:1].upper() + taken[1:]))
            print(say("cli_plan", length=_length(outcome, say),
                      ms=f"{outcome.time_s * 1000:.0f}"))
            for step in outcome.steps:
                print(f"  {step.t:>2}. {step.action}")
            for use in outcome.procedures:  # the taught procedures it went through
                doing = task_words(world, say, use.task) if world is not None else use.task
                print(say("cli_planned", procedure=use.name, task=use.task, doing=doing,
                          steps=steps_listed(say, [t for _, t in use.steps])))
            before, after = set(outcome.initial_state), set(outcome.final_state)
            print(say("cli_changes", changes=" ".join([
                *(f"+{f}" for f in sorted(after - before)),
                *(f"-{f}" for f in sorted(before - after))])))
        case Clarification():
            print(say("cli_question", english=outcome.question, said=said))
            if outcome.candidates:
                print(say("cli_answer_with",
                          candidates=say("list_separator").join(outcome.candidates)))
        case _:
            ended = said.endswith((".", "?", say("full_stop")))
            status = outcome.status.value
            text = say("cli_no_plan", status=status.replace("_", " "),
                       label=say(f"label_{status}"), english=outcome.said, said=said,
                       sentence=said + ("" if ended else say("full_stop")))
            for culprit in outcome.culprits if isinstance(outcome, Infeasible) else ():
                text += say("because_of", what=culprit.sentence or culprit.fact,
                            source=culprit.source)
            print(text)


def run_world(arguments: argparse.Namespace) -> int:
    """Print a world's facts (or its data as JSON)."""
    from kejia.kb.world import load_world

    world = load_world(arguments.path)
    if arguments.json:
        print(json.dumps({"schema": 1, "source": world.source, "rooms": world.rooms,
                          "things": world.things, "facts": world.asp().splitlines()}))
    else:
        print(f"% {world.source}")
        print(world.asp())
    return EXIT_OK


def run_run(arguments: argparse.Namespace) -> int:
    """Run an example's scenario and dialogue: each outcome, and whether it is as expected."""
    from kejia.workbench.runners.dialogues import DIALOGUE, dialogue_files

    folder = arguments.folder
    has_scenario = (folder / "scenario.yaml").is_file()
    dialogues = dialogue_files(folder)  # dialogue.yaml, then dialogue.zh.yaml
    has_dialogue = bool(dialogues)
    if not has_scenario and not has_dialogue:
        raise KejiaError(f"{folder}: no scenario.yaml or {DIALOGUE} there (an example folder "
                         "such as examples/balance)")
    transformer = _transformer(arguments)
    substrate = _substrate(arguments)
    if substrate is not None and has_dialogue:
        raise KejiaError(f"{folder}: --substrate applies to a scenario; a dialogue's KB "
                         "plans with the household substrate")
    passed = failed = 0
    if has_scenario:
        passed, failed = _run_scenario(transformer, folder, substrate)
    for dialogue in dialogues:
        ok, bad = _run_dialogue(transformer, folder, dialogue.name)
        passed, failed = passed + ok, failed + bad
    print(f"{passed} passed, {failed} failed")
    return EXIT_OK if not failed else EXIT_NEGATIVE


def _run_scenario(transformer: Transformer, folder: Path, substrate: Substrate | None = None
                  ) -> tuple[int, int]:
    from kejia.planner.outcomes import Plan
    from kejia.workbench.runners.scenarios import differences, load_scenario, run_case

    world_file, cases = load_scenario(folder)
    failed = 0
    for case in cases:
        outcome = run_case(transformer, world_file, case, substrate)
        problems = differences(case, outcome)
        failed += bool(problems)
        taught = "".join(f"\n    taught: {t}" for t in case.teach)
        print(f"{'ok  ' if not problems else 'FAIL'} {case.task}{taught}")
        if isinstance(outcome, Plan):
            if outcome.steps:
                print("    plan: " + ", ".join(s.action for s in outcome.steps))
        else:
            print(f"    {outcome.status.value}: {outcome.said}")
        for problem in problems:
            print(f"    ! {problem}")
    return len(cases) - failed, failed


def _run_dialogue(transformer: Transformer, folder: Path, name: str) -> tuple[int, int]:
    from kejia.workbench.runners.dialogues import differences, load_dialogue, run_dialogue

    world_file, turns = load_dialogue(folder, name)
    print(f"dialogue ({folder / name}):")
    failed = 0
    for turn, reply in run_dialogue(transformer, world_file, turns):
        if reply is None:
            print("  -- restart: the KB is closed and opened again")
            continue
        problems = differences(turn, reply)
        failed += bool(problems)
        print(f"{'ok  ' if not problems else 'FAIL'} > {turn.say}  [{reply.kind}]")
        for problem in problems:
            print(f"    ! {problem}")
    said = sum(turn.say is not None for turn in turns)
    return said - failed, failed


from kejia.workbench.kb_commands import run_ask, run_kb, run_teach, run_tui  # noqa: E402

__all__ = ["run_ask", "run_kb", "run_teach", "run_tui"]
