"""The ``kejia`` command line.

Exit codes: 0 success; 1 a negative answer (test failures, a benchmark below its
target); 2 bad input or usage, with a message on stderr and never a traceback.
Modules are imported inside the commands so that a call stays fast.
"""

from __future__ import annotations

import argparse
import gc
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any, NoReturn

from kejia.workbench.exits import EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_OK, quiet_stdout


def _add_rules_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--rules", metavar="DIR", action="append", default=[], type=Path,
                        help="a folder of lexicon/transformation modules on top of the "
                             "defaults (repeatable)")


def _add_lang_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--lang", choices=["en", "zh"], default=None,
                        help="the language of the sentences (default: Chinese when a sentence "
                        "holds CJK characters, English otherwise)")


def _add_substrate_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--substrate", metavar="DIR", type=Path,
                        help="a substrate folder (its substrate.yaml and programs); "
                             "default: the household robot's")


def _add_limit_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--max-steps", type=int, default=30, help="longest plan tried (30)")
    _add_bound_options(parser)


def _add_bound_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--time-limit", type=float, default=10.0, metavar="SECONDS",
                        help="seconds from a request to its answer, reading the world, "
                             "grounding and solving included (10)")
    parser.add_argument("--memory-limit", type=int, default=None, metavar="MB",
                        help="megabytes a request may use (default: half the machine's "
                             "memory, at most 4096)")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of every verb."""
    parser = argparse.ArgumentParser(prog="kejia", description="KeJia Workbench: sentences of a "
                                     "limited segment of English → DRS → Answer Set Programs.")
    parser.add_argument("--version", action=_Version, nargs=0,
                        help="show the program's version number and exit")
    verbs = parser.add_subparsers(dest="verb", metavar="VERB", required=True)

    demo = verbs.add_parser("demo", help="run the paper's sentences and show DRS and ASP")
    _add_rules_option(demo)

    parse = verbs.add_parser("parse", help="show the DRS of sentences")
    parse.add_argument("text", nargs="?", help="one or more sentences")
    parse.add_argument("--file", type=Path, help="read sentences from a file, one per line "
                       "('-' for standard input)")
    parse.add_argument("--json", action="store_true", help="print JSON (one line per sentence)")
    _add_rules_option(parse)
    _add_lang_option(parse)

    transform = verbs.add_parser("transform", help="turn sentences into ASP with provenance")
    transform.add_argument("text", nargs="?", help="one or more sentences")
    transform.add_argument("--file", type=Path, help="one sentence per line ('-' for standard "
                           "input); bad lines are reported and skipped")
    transform.add_argument("--json", action="store_true",
                           help="print one JSON line per sentence (its ASP or its error)")
    _add_rules_option(transform)
    _add_lang_option(transform)

    test = verbs.add_parser("test", help="run golden suites (sentence → expected ASP)")
    test.add_argument("paths", nargs="*", type=Path, help="golden files or folders "
                      "(default: tests/golden)")
    test.add_argument("--update", action="store_true",
                      help="after showing the differences, write the new outputs into the files")
    test.add_argument("-q", "--quiet", action="store_true", help="show failures only")
    _add_rules_option(test)

    plan = verbs.add_parser("plan", help="plan a task in a world (shortest sequential plan)")
    plan.add_argument("task", nargs="?",
                      help="the task, e.g. \"Fetch two beers from the dining room.\"")
    plan.add_argument("--world", type=Path,
                      help="a world file, or an example folder holding world.yaml")
    plan.add_argument("--pddl", nargs=2, type=Path, metavar=("DOMAIN", "PROBLEM"),
                      help="plan a STRIPS PDDL problem instead of a task (needs [bench])")
    plan.add_argument("--plan-out", type=Path, metavar="FILE",
                      help="with --pddl: write the plan in the IPC format")
    plan.add_argument("--teach", action="append", default=[], metavar="SENTENCE",
                      help="knowledge to use (repeatable), e.g. a causal rule")
    plan.add_argument("--answer", metavar="ANSWER",
                      help="the answer to the question back, e.g. \"the red one\" or an id")
    _add_limit_options(plan)
    plan.add_argument("--planner", choices=["flat", "hierarchical", "auto"], default="auto",
                      help="flat (shortest plans), hierarchical (macro-actions, for long "
                           "tasks), or auto: hierarchical for a large goal (default)")
    plan.add_argument("--macros", action="append", type=Path, metavar="FILE",
                      help="plan with this macro file (repeatable; e.g. one of `kejia macros "
                           "learn`) instead of rules/macros/<substrate>.yaml")
    plan.add_argument("--json", action="store_true", help="print the plan as JSON (schema 1)")
    plan.add_argument("--say", action="store_true", help="say the plan in words too")  # replies
    _add_rules_option(plan)
    _add_lang_option(plan)
    _add_substrate_option(plan)

    _add_dialogue_verbs(verbs)

    run = verbs.add_parser("run", help="run an example folder's scenario and check it")
    run.add_argument("folder", type=Path, help="e.g. examples/balance")
    _add_rules_option(run)
    _add_substrate_option(run)

    world = verbs.add_parser("world", help="show a world file as ASP facts")
    world.add_argument("action", choices=["show"])
    world.add_argument("path", type=Path, help="a world file or an example folder")
    world.add_argument("--json", action="store_true", help="print the world as JSON")

    export = verbs.add_parser("export", help="write a world and a task as PDDL")
    export.add_argument("format", choices=["pddl"])
    export.add_argument("task", help="the task, e.g. \"Put cup1 on shelf2.\"")
    export.add_argument("--world", type=Path, required=True,
                        help="a world file, or an example folder holding world.yaml")
    export.add_argument("--teach", action="append", default=[], metavar="SENTENCE",
                        help="knowledge (repeatable); rules STRIPS cannot say are named")
    export.add_argument("-o", "--output", type=Path, required=True, metavar="DIR",
                        help="the folder for domain.pddl and problem.pddl")
    _add_rules_option(export)
    _add_lang_option(export)

    from kejia.workbench.macros_command import add_parser as add_macros_parser

    add_macros_parser(verbs)  # kejia macros learn

    read = verbs.add_parser("read", help="learn from a manual, sentence by sentence")
    read.add_argument("file", type=Path, help="a manual: plain text or Markdown")
    read.add_argument("--dry-run", action="store_true",
                      help="show what would be learned; the KB is not changed")
    read.add_argument("--json", action="store_true", help="print the reading as JSON (schema 1)")
    _add_bound_options(read)  # each sentence's check, as kejia teach's
    _add_kb_options(read)  # kejia read FILE (issue 12: workbench/read_command.py)

    from kejia.workbench.sim_command import add_parser as add_sim_parser

    add_sim_parser(verbs)  # kejia sim (pybullet: the [sim] extra)

    bench = verbs.add_parser("bench", help="measure speed and coverage")
    bench.add_argument("what", choices=["transform", "gpsr", "cli", "plan", "gpsr-plan",
                                        "gpsr-dialogue", "session", "batch", "teach", "why",
                                        "planning", "sim"])
    bench.add_argument("--runs", type=int, default=5, help="runs to take the median of")
    bench.add_argument("--gpsr", type=Path, metavar="DIR",
                       help="the GPSR generator folder (default: ../shared/gpsr when present)")
    bench.add_argument("--grammar", choices=["category1", "category2", "category3"],
                       help="gpsr: one GPSR category only (default: all three)")
    bench.add_argument("--json", action="store_true", help="print the figures as JSON")
    bench.add_argument("--failures", type=int, default=5, metavar="N",
                       help="gpsr-plan: list the first N wrong plans per intent (default 5)")
    bench.add_argument("--per-seed", type=int, metavar="N",
                       help="gpsr-plan, sim: commands per seed and grammar (default 100)")
    bench.add_argument("--quick", action="store_true",
                       help="planning: a few small instances (for CI)")
    bench.add_argument("--plot", type=Path, metavar="FILE.png",
                       help="planning: draw time and plan length against size (needs [bench])")
    bench.add_argument("--time-limit", type=float, default=60.0, metavar="SECONDS",
                       help="planning: seconds each planner may take per instance (60)")
    bench.add_argument("--lang", choices=["en", "zh"], default=None,
                       help="transform: one language's corpus only (default: English, then "
                       "the golden pairs in English and in Chinese, compared in the same run)")
    _add_rules_option(bench)
    return parser


def _add_kb_options(parser: argparse.ArgumentParser, world: bool = True) -> None:
    parser.add_argument("--kb", metavar="DIR", type=Path,
                        help="the knowledge base folder (default: ./.kejia/kb, or $KEJIA_KB)")
    if world:
        parser.add_argument("--world", type=Path, help="the world a new KB starts with: a "
                            "world file, an example folder or a built-in world (balance, the "
                            "default); a KB keeps the world it was started with")
        _add_substrate_option(parser)  # kept by the KB, like its world and rules
    _add_rules_option(parser)
    _add_lang_option(parser)


def _add_dialogue_verbs(verbs: Any) -> None:
    teach = verbs.add_parser("teach", help="teach the KB knowledge (or take it back)")
    teach.add_argument("text", nargs="*", help="sentences, e.g. \"Nothing may fall.\"; each "
                       "argument is one turn (also \"Forget that …\", \"Undo.\")")
    teach.add_argument("--file", type=Path, help="one turn per line ('-' for standard input; "
                       "blank lines and # lines are skipped)")
    teach.add_argument("--json", action="store_true", help="print one JSON line per turn")
    _add_bound_options(teach)  # the consistency check of a large KB is bounded too
    _add_kb_options(teach)

    ask = verbs.add_parser("ask", help="ask a question, give a task, or ask \"Why?\"")
    ask.add_argument("text", nargs="+", help="e.g. \"Where is the red can?\" or \"Put the "
                     "green can on the table.\"; each argument is one turn")
    ask.add_argument("--json", action="store_true", help="print one JSON line per turn")
    ask.add_argument("--say", action="store_true", help="say a plan in words too")  # replies
    _add_limit_options(ask)
    _add_kb_options(ask)

    kb = verbs.add_parser("kb", help="show, change or export the knowledge base")
    kb.add_argument("action", choices=["show", "history", "forget", "undo", "on", "off",
                                       "export", "recover"])
    kb.add_argument("what", nargs="?", help="forget/on/off: a sentence id or its words")
    kb.add_argument("--all", action="store_true", help="show: forgotten sentences too")
    kb.add_argument("-o", "--output", type=Path, help="export: the .lp file to write "
                    "(default: standard output)")
    kb.add_argument("--json", action="store_true", help="print JSON")
    kb.add_argument("--new", action="store_true", help="recover: start knowledge.yaml empty "
                    "(keeping the damaged file) instead of rebuilding it from the history")
    _add_kb_options(kb, world=False)

    tui = verbs.add_parser("tui", help="open the workbench in the terminal")
    _add_limit_options(tui)
    _add_kb_options(tui)


class _Version(argparse.Action):
    """``--version``: the version is looked up only when asked for.

    importlib.metadata costs a start-up tens of milliseconds (it imports email, zipfile,
    csv); argparse's own version action needs the string when the parser is built.
    """

    def __call__(self, parser: argparse.ArgumentParser, namespace: argparse.Namespace,
                 values: Any, option_string: str | None = None) -> None:
        print(f"kejia {_version()}")
        parser.exit()


def _version() -> str:
    """The installed distribution's version, from its METADATA file.

    The file importlib.metadata reads, found the way it finds it (the first
    ``kejia-*.dist-info`` on sys.path), without importing it.
    """
    for entry in sys.path:
        folder = Path(entry or ".")
        if not folder.is_dir():
            continue
        for info in sorted(folder.glob("kejia-*.dist-info")):
            try:
                metadata = (info / "METADATA").read_text(encoding="utf-8", errors="replace")
            except OSError:
                continue
            for line in metadata.splitlines():
                if line.startswith("Version:"):
                    return line.split(":", 1)[1].strip()
                if not line:  # the headers end at the first empty line
                    break
    return "unknown"


def _parse(parser: argparse.ArgumentParser, argv: Sequence[str] | None) -> argparse.Namespace:
    """The arguments, with options anywhere: ``kejia kb off --kb DIR 2`` as ``kb off 2 --kb DIR``.

    argparse takes a verb's positionals in one go, so a sentence id after an option is left
    over; it is the ``what`` that was still missing.
    """
    arguments, extra = parser.parse_known_args(argv)
    if extra and getattr(arguments, "what", "") is None \
            and not any(word.startswith("-") for word in extra):
        arguments.what = " ".join(extra)
    elif extra:
        parser.error(f"unrecognized arguments: {' '.join(extra)}")
    return arguments


# Objects allocated between two collections of the youngest generation (Python's default:
# 700). A command allocates hundreds of thousands while it imports and reads its rules
# (ASTs, grammars, facts), nearly all of them kept: at 700, a plan of the 47-step home
# spent 0.04 s of its CPU (4 %) in 117 collections that found next to nothing to free.
YOUNG_GENERATION = 10_000


def young_collections_less_often() -> None:
    """Collect the youngest generation every `YOUNG_GENERATION` allocations, not 700."""
    _, middle, oldest = gc.get_threshold()
    gc.set_threshold(YOUNG_GENERATION, middle, oldest)


def main(argv: Sequence[str] | None = None) -> NoReturn:
    """Run the CLI and exit with its exit code (this function does not return)."""
    young_collections_less_often()
    arguments = _parse(build_parser(), argv)
    from kejia.grammar.errors import KejiaError

    try:
        code = _dispatch(arguments)
    except KejiaError as error:
        print(f"kejia {arguments.verb}: {error}", file=sys.stderr)
        code = EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("kejia: interrupted", file=sys.stderr)
        code = 130
    except BrokenPipeError:  # the reader of our output went away (| head): not an error
        quiet_stdout()
        code = EXIT_OK
    except Exception as error:  # noqa: BLE001 - a bug must not show the user a traceback
        if os.environ.get("KEJIA_DEBUG"):
            raise
        print(f"kejia {arguments.verb}: internal error: {type(error).__name__}: {error}\n"
              "This is a bug in kejia; run again with KEJIA_DEBUG=1 for the traceback and "
              "report it.", file=sys.stderr)
        code = EXIT_INTERNAL
    sys.exit(code)


def _dispatch(arguments: argparse.Namespace) -> int:
    if getattr(arguments, "lang", None) and arguments.verb != "bench":
        from kejia.grammar.language import force_language

        force_language(arguments.lang)  # --lang: every sentence in that language
        try:
            return _dispatch_verb(arguments)
        finally:
            force_language(None)  # main() may be called again in the same process (tests)
    return _dispatch_verb(arguments)


def _dispatch_verb(arguments: argparse.Namespace) -> int:
    if arguments.verb == "macros":
        from kejia.workbench.macros_command import run_macros

        return run_macros(arguments)
    if arguments.verb == "sim":
        from kejia.workbench.sim_command import run_sim

        return run_sim(arguments)
    if arguments.verb == "read":
        from kejia.workbench.read_command import run_read

        return run_read(arguments)
    if arguments.verb == "export":
        from kejia.workbench.pddl import run_export

        return run_export(arguments)
    if arguments.verb == "plan":
        if arguments.pddl is not None:  # PDDL (and networkx) only for a PDDL problem
            from kejia.workbench.pddl import run_plan_pddl

            return run_plan_pddl(arguments)
        if arguments.world is None or arguments.task is None:
            from kejia.grammar.errors import KejiaError

            raise KejiaError("give a task and --world W (or --pddl DOMAIN PROBLEM)")
    from kejia.workbench import commands

    return int(getattr(commands, f"run_{arguments.verb}")(arguments))
