"""``kejia bench``: speed and coverage figures, medians of several runs.

- ``transform``: sentences per second through parse → DRS → ASP → clingo validation,
  warm, over the golden corpus and generated GPSR commands;
- ``gpsr``: the share of 500 GPSR commands of each category (100 each over 5 seeds) that
  parse and transform into a goal program, with the failures grouped by their first error;
- ``gpsr-plan``: Category I, II and III commands planned on two arena layouts and judged
  by what they ask, per intent (``gpsr_plan.py``, ``gpsr_judge.py``);
- ``planning``: the flat planner against Fast Downward on generated household and
  gripper families (``planning.py``, ``families.py``);
- ``cli``: wall time of a whole ``kejia transform "…"`` process;
- ``session``: feedback as the user types, and a sentence taught into the KB
  (``session.py``);
- ``batch``, ``teach``, ``why``: costs that stay flat as the input grows (``costs.py``).
"""

from __future__ import annotations

import argparse
import json
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from kejia.grammar.errors import KejiaError, MissingRoleError
from kejia.transform.engine import Transformer
from kejia.transform.golden import golden_files, load_suite
from kejia.transform.ruleset import load_rules

GPSR_SEEDS = (1, 2, 3, 4, 5)
GPSR_PER_SEED = 100
GPSR_CATEGORIES = ("category1", "category2", "category3")
GPSR_TARGETS = {"category1": 0.95, "category2": 0.95, "category3": 0.85}
ZH_RATIO = 2.0  # issue 13: Chinese throughput within 2x of English
TARGETS = {"transform": 2000.0, "gpsr": 0.95, "cli": 0.5, "plan": 0.05}
# Issue 9: incomplete commands asked back, incongruent ones refused naming the mismatch.
DIALOGUE_TARGETS = {"incomplete": 0.98, "incongruent": 1.0}
# gpsr-plan's targets (per grammar, and the planning time) are in gpsr_plan.TARGETS.


def find_gpsr(explicit: Path | None) -> Path | None:
    """The GPSR generator folder: --gpsr, else ../shared/gpsr beside the checkout."""
    if explicit is not None:
        if not (explicit / "gpsr_gen.py").is_file():
            raise KejiaError(f"{explicit}: no gpsr_gen.py there")
        return explicit
    here = Path(__file__).resolve()
    for base in (Path.cwd(), *here.parents):
        candidate = base.parent / "shared" / "gpsr"
        if (candidate / "gpsr_gen.py").is_file():
            return candidate
    return None


def gpsr_commands(folder: Path, grammar: str = "category1",
                  seeds: tuple[int, ...] = GPSR_SEEDS, n: int = GPSR_PER_SEED) -> list[str]:
    """Commands from the GPSR generator (a plain Python script, run as a child process)."""
    commands: list[str] = []
    for seed in seeds:
        result = subprocess.run(
            [sys.executable, str(folder / "gpsr_gen.py"), "--grammar", grammar, "--n", str(n),
             "--seed", str(seed)], capture_output=True, text=True, check=False, timeout=120)
        if result.returncode != 0:
            raise KejiaError(f"gpsr_gen.py failed: {result.stderr.strip()[:300]}")
        commands.extend(line for line in result.stdout.splitlines() if line.strip())
    return commands


def golden_sentences(root: Path = Path("tests/golden")) -> list[str]:
    """The sentences of the golden cases that expect ASP."""
    if not root.exists():
        return []
    sentences: list[str] = []
    for path in golden_files([root]):
        suite = load_suite(path)
        if suite is not None and not suite.rules:
            sentences.extend(c.sentence for c in suite.cases if c.asp is not None)
    return sentences


def bench_transform(transformer: Transformer, sentences: list[str], runs: int) -> dict[str, Any]:
    """Sentences per second through the whole transformation, warm, over several runs."""
    for sentence in sentences:  # warm up: lark's tables, clingo, caches
        transformer.translate(sentence)
    rates = []
    for _ in range(runs):
        start = time.perf_counter()
        for sentence in sentences:
            transformer.translate(sentence)
        rates.append(len(sentences) / (time.perf_counter() - start))
    return {"sentences": len(sentences), "runs": runs, "median_per_s": statistics.median(rates),
            "min_per_s": min(rates), "max_per_s": max(rates)}


def bench_gpsr(transformer: Transformer, commands: list[str]) -> dict[str, Any]:
    """How many GPSR commands transform into a program with a goal rule; the failures."""
    failures = []
    questions = 0  # failures that are a question back naming the missing part
    for command in commands:
        try:
            translations = transformer.translate(command)
        except KejiaError as error:
            questions += isinstance(error, MissingRoleError)
            failures.append({"command": command, "error": str(error).splitlines()[0]})
            continue
        heads = {str(r.rule.head) for t in translations for r in t.rules if r.rule.head}
        if "goal" not in heads:
            failures.append({"command": command, "error": "no goal rule"})
    share = 1 - len(failures) / len(commands) if commands else 0.0
    return {"commands": len(commands), "transformed": len(commands) - len(failures),
            "share": share, "questions": questions, "failures": failures,
            "groups": failure_groups(failures)}


def failure_groups(failures: list[dict[str, str]]) -> list[dict[str, Any]]:
    """The failures grouped by their error, with quoted words kept but positions dropped.

    Biggest group first, so the largest gap in the language shows at the top.
    """
    groups: dict[str, list[str]] = {}
    for failure in failures:
        key = _error_key(failure["error"])
        groups.setdefault(key, []).append(failure["command"])
    ordered = sorted(groups.items(), key=lambda item: (-len(item[1]), item[0]))
    return [{"error": key, "count": len(commands), "commands": commands}
            for key, commands in ordered]


def _error_key(error: str) -> str:
    """An error message as a group key, so alike failures fall together.

    Without its line:column, its case and the question back (which names the person).
    """
    return re.sub(r"^\d+:\d+:\s*|: [^:]*\?$", "", error).strip().lower()


def gpsr_report(results: dict[str, dict[str, Any]], examples: int = 2) -> tuple[str, bool]:
    """The text of ``kejia bench gpsr``: a figure per category, then the failure groups."""
    lines = []
    for grammar, result in results.items():
        target = GPSR_TARGETS.get(grammar, TARGETS["gpsr"])
        lines.append(f"GPSR {grammar}: {result['transformed']} of {result['commands']} commands "
                     f"({result['share']:.1%}) parse and transform into a goal program; target "
                     f"{target:.0%}")
        if result["questions"]:
            understood = result["transformed"] + result["questions"]
            lines.append(f"  and {result['questions']} ask back what they leave out: "
                         f"{understood / result['commands']:.1%} understood")
        for group in result["groups"]:
            lines.append(f"  {group['count']:4d} × {group['error']}")
            lines += [f"         e.g. {c}" for c in group["commands"][:examples]]
    ok = all(r["share"] >= GPSR_TARGETS.get(g, TARGETS["gpsr"]) for g, r in results.items())
    return "\n".join(lines), ok


def bench_cli(runs: int) -> dict[str, Any]:
    """Wall time of a whole ``kejia transform`` process, after a run to warm the file cache."""
    command = [sys.executable, "-m", "kejia.workbench", "transform", "The book is on the table."]
    times = []
    for _ in range(runs + 1):
        start = time.perf_counter()
        subprocess.run(command, capture_output=True, check=True, timeout=60)
        times.append(time.perf_counter() - start)
    times = times[1:]  # the first run fills the OS file cache
    return {"runs": runs, "median_s": statistics.median(times), "min_s": min(times),
            "max_s": max(times)}


def bench_plan(transformer: Transformer, runs: int) -> dict[str, Any]:
    """Median time of each example case, from sentences to outcome (teach, ground, solve)."""
    from kejia.workbench.runners.scenarios import load_scenario, run_case

    examples = Path("examples")
    if not examples.is_dir():
        raise KejiaError("no examples/ folder here: run from the project folder")
    cases: list[dict[str, Any]] = []
    for folder in sorted(examples.iterdir()):
        if (folder / "scenario.yaml").is_file():
            world_file, scenario = load_scenario(folder)
            for case in scenario:
                times = []
                for _ in range(runs + 1):
                    start = time.perf_counter()
                    outcome = run_case(transformer, world_file, case)
                    times.append(time.perf_counter() - start)
                cases.append({"example": folder.name, "task": case.task,
                              "taught": len(case.teach), "status": outcome.status.value,
                              "median_s": statistics.median(times[1:])})
    return {"runs": runs, "cases": cases,
            "slowest_s": max((c["median_s"] for c in cases), default=0.0)}


def run(arguments: argparse.Namespace) -> int:
    """Run one benchmark and print its figure; exit 1 when it misses its target."""
    if arguments.runs < 1:
        raise KejiaError("--runs must be at least 1")
    if arguments.what == "plan":
        result = bench_plan(Transformer(load_rules(arguments.rules)), arguments.runs)
        ok = result["slowest_s"] < TARGETS["plan"]
        lines = [f"{c['median_s'] * 1000:6.1f} ms  {c['example']}: {c['task']}"
                 + (f" (+{c['taught']} taught)" if c["taught"] else "") + f" → {c['status']}"
                 for c in result["cases"]]
        lines.append(f"median of {result['runs']} runs each, in process, sentences to outcome; "
                     f"target < {TARGETS['plan'] * 1000:.0f} ms each")
        return _report(arguments, result, "\n".join(lines), ok)
    if arguments.what == "planning":  # figures only, not gated
        from kejia.workbench.bench import planning

        result, text = planning.main_text(arguments)
        print(json.dumps({"benchmark": "planning", **result}) if arguments.json else text)
        return 0
    if arguments.what == "session":
        from kejia.workbench.bench.session import bench_session, report

        result = bench_session(arguments.runs, arguments.rules)
        return _report(arguments, result, *report(result))
    if arguments.what in ("batch", "teach", "why"):
        return _costs(arguments)
    if arguments.what == "cli":
        result = bench_cli(arguments.runs)
        ok = result["median_s"] < TARGETS["cli"]
        text = (f"kejia transform as a process: median {result['median_s'] * 1000:.0f} ms over "
                f"{result['runs']} runs (min {result['min_s'] * 1000:.0f}, max "
                f"{result['max_s'] * 1000:.0f}); target < {TARGETS['cli'] * 1000:.0f} ms")
        return _report(arguments, result, text, ok)
    transformer = Transformer(load_rules(arguments.rules))
    folder = find_gpsr(arguments.gpsr)
    if arguments.what == "gpsr-plan":
        from kejia.workbench.bench import gpsr_plan

        result = gpsr_plan.run(_need(folder), transformer, GPSR_SEEDS,
                               arguments.per_seed or GPSR_PER_SEED,
                               grammars=(arguments.grammar,) if arguments.grammar
                               else gpsr_plan.GRAMMARS)
        return _report(arguments, result, gpsr_plan.report(result, arguments.failures),
                       gpsr_plan.target_met(result))
    if arguments.what == "sim":  # the pybullet bridge (workbench/bench/sim.py)
        from kejia.workbench.bench import sim

        result = sim.bench_sim(_need(folder), GPSR_SEEDS, arguments.per_seed or GPSR_PER_SEED,
                               load_rules(arguments.rules))
        return _report(arguments, result, sim.report(result, arguments.failures),
                       sim.target_met(result))
    if arguments.what == "gpsr-dialogue":
        from kejia.workbench.bench import gpsr_plan

        result = gpsr_plan.dialogue(_need(folder), transformer, GPSR_SEEDS, GPSR_PER_SEED)
        lines = []
        for grammar, figures in result.items():
            lines.append(f"GPSR {grammar}: {figures['right']} of {figures['commands']} "
                         f"({figures['share']:.1%}) get {figures['wanted']}; target "
                         f"{DIALOGUE_TARGETS[grammar]:.0%}")
            lines += [f"  {o['status']}: {o['command']} | {o['said']}" for o in figures["others"]]
        ok = all(f["share"] >= DIALOGUE_TARGETS[g] for g, f in result.items())
        return _report(arguments, result, "\n".join(lines), ok)
    if arguments.what == "gpsr":
        grammars = (arguments.grammar,) if arguments.grammar else GPSR_CATEGORIES
        results = {g: bench_gpsr(transformer, gpsr_commands(_need(folder), g))
                   for g in grammars}
        text, ok = gpsr_report(results)
        return _report(arguments, {"categories": results}, text, ok)
    if arguments.lang is not None or not _pairs_corpus():
        return _transform_one(arguments, transformer, folder)
    return _transform_languages(arguments, transformer, folder)


def _pairs_corpus(root: Path = Path("tests/golden/zh")) -> list[tuple[str, str]]:
    """The golden pairs' (English, Chinese) sentences: one meaning in both languages."""
    from kejia.workbench.runners.zh_golden import load_pairs

    if not root.is_dir():
        return []
    pairs = []
    for path in sorted(root.glob("*.yaml")):
        pairs += [(p.english, p.sentence) for p in load_pairs(path) or [] if p.english]
    return pairs


def bench_languages(transformer: Transformer, pairs: list[tuple[str, str]], runs: int
                    ) -> dict[str, Any]:
    """English against Chinese over the same meanings, rounds alternating, in CPU time.

    Each round translates every English sentence, then every Chinese one (the order
    swapped each round), so both languages see the same state of the machine.
    """
    english = [e for e, _ in pairs]
    chinese = [c for _, c in pairs]
    for sentence in english + chinese:  # warm up: both grammars' tables, clingo, caches
        transformer.translate(sentence)
    rates: dict[str, list[float]] = {"en": [], "zh": []}
    for round_ in range(runs):
        order = (("en", english), ("zh", chinese))
        for language, sentences in order if round_ % 2 == 0 else order[::-1]:
            start = time.process_time()
            for sentence in sentences:
                transformer.translate(sentence)
            rates[language].append(len(sentences) / max(time.process_time() - start, 1e-9))
    medians = {lang: statistics.median(r) for lang, r in rates.items()}
    return {"pairs": len(pairs), "runs": runs, "en_median_per_s": medians["en"],
            "zh_median_per_s": medians["zh"], "ratio": medians["en"] / medians["zh"],
            "en_per_s": rates["en"], "zh_per_s": rates["zh"]}


def _transform_languages(arguments: argparse.Namespace, transformer: Transformer,
                         folder: Path | None) -> int:
    """The English corpus as always, then the golden pairs in both languages (issue 13)."""
    text, ok, figures = _transform_figures(arguments, transformer, folder)
    result = bench_languages(transformer, _pairs_corpus(), arguments.runs)
    within = result["ratio"] <= ZH_RATIO
    text += (f"\nthe golden pairs (tests/golden/zh), {result['pairs']} meanings in both "
             f"languages, CPU time, rounds alternating: English {result['en_median_per_s']:,.0f} "
             f"sentences/s, Chinese {result['zh_median_per_s']:,.0f} sentences/s (medians of "
             f"{result['runs']}): English/Chinese {result['ratio']:.2f}; target Chinese within "
             f"{ZH_RATIO:.0f}x of English")
    return _report(arguments, {**figures, "languages": result}, text, ok and within)


def _transform_one(arguments: argparse.Namespace, transformer: Transformer,
                   folder: Path | None) -> int:
    """``bench transform`` over one language's corpus (--lang), reported."""
    text, ok, result = _transform_figures(arguments, transformer, folder)
    return _report(arguments, result, text, ok)


def _transform_figures(arguments: argparse.Namespace, transformer: Transformer,
                       folder: Path | None) -> tuple[str, bool, dict[str, Any]]:
    """Sentences per second over the golden corpus (and GPSR commands) of one language."""
    if arguments.lang == "zh":
        sentences = [c for _, c in _pairs_corpus()]
    else:
        sentences = golden_sentences()
        if folder is not None:
            sentences += gpsr_commands(folder)
    if not sentences:
        raise KejiaError("no sentences to measure: run from the project folder (tests/golden) "
                         "or pass --gpsr DIR")
    result = bench_transform(transformer, sentences, arguments.runs)
    ok = result["median_per_s"] >= TARGETS["transform"]
    text = (f"transform: {result['median_per_s']:,.0f} sentences/s (median of {result['runs']} "
            f"runs over {result['sentences']} sentences, warm; min {result['min_per_s']:,.0f}, "
            f"max {result['max_per_s']:,.0f}); target {TARGETS['transform']:,.0f}/s"
            + (" (the Chinese golden pairs)" if arguments.lang == "zh" else ""))
    return text, ok, result


def _costs(arguments: argparse.Namespace) -> int:
    """``batch``, ``teach`` and ``why``: costs that stay flat as the input grows (costs.py)."""
    from kejia.workbench.bench import costs

    if arguments.what == "batch":
        result = costs.bench_batch(load_rules(arguments.rules), arguments.runs)
        return _report(arguments, result, *costs.batch_report(result))
    if arguments.what == "teach":
        result = costs.bench_teach(arguments.runs, arguments.rules)
        return _report(arguments, result, *costs.teach_report(result))
    result = costs.bench_why(arguments.runs, arguments.rules)
    return _report(arguments, result, *costs.why_report(result))


def _need(folder: Path | None) -> Path:
    """The GPSR generator folder, or a clear error."""
    if folder is None:
        raise KejiaError("the GPSR generator was not found: pass --gpsr DIR (the folder "
                         "holding gpsr_gen.py, e.g. ../shared/gpsr)")
    return folder


def _report(arguments: argparse.Namespace, result: dict[str, Any], text: str, ok: bool) -> int:
    if arguments.json:
        print(json.dumps({"benchmark": arguments.what, "target_met": ok, **result}))
    else:
        print(text)
        print("target met" if ok else "TARGET MISSED")
    return 0 if ok else 1
