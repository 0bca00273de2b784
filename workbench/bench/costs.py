"""``kejia bench batch|teach|why``: costs that must stay flat as the input grows.

Each figure comes with a baseline measured in the same run, since the machine may be
shared and slow:

- ``batch``: sentences per second through the whole transformation for 200, 2,000 and
  20,000 lines, of one sentence repeated and of the golden sentences in turn, each
  batch with a fresh Transformer (as a ``kejia transform --file`` process has); the
  baseline is the rate at 200 lines, the target 20,000 lines at 0.7 of it or better;
- ``teach``: a sentence taught (``Session.say``: checked in a worker, saved) into the
  empty KB (the baseline) and into KBs of 10, 100 and 1,000 sentences, in CPU time of
  the process and its workers, then undone (timed apart); target 30 ms at 1,000. As the
  TUI does, `Session.prepare` forks the next request's worker after each turn, while
  the user types: that CPU time is shown apart as the background's, and the sentence
  taught with a worker forked in its own path (a one-shot ``kejia teach``) beside it;
- ``why``: "Why?" after a plan in KBs of 10, 100 and 611 sentences, against one plan of
  the same task, and after a question against one answer to it, in CPU time of the
  process and its workers; target within 5 plans (5 answers) at 611.
"""

from __future__ import annotations

import itertools
import resource
import statistics
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from kejia.grammar.errors import KejiaError
from kejia.kb import taught as kb_taught
from kejia.transform.engine import Transformer
from kejia.transform.ruleset import RuleSet
from kejia.workbench.bench.suites import golden_sentences
from kejia.workbench.dialogue import teaching
from kejia.workbench.dialogue.session import Session, open_session

SAME = "The book is on the table."
BATCHES = (200, 2_000, 20_000)
TARGETS = {"batch": 0.7, "teach": 0.03, "why": 5.0}
LARGE = 1_000  # sentences in the KB a sentence is taught into
SIZES = (10, 100, LARGE)  # the KB grows through these, so the growth is visible
WHY_KB = 611  # sentences in the largest KB "Why?" explains from (issue 14's)
WHY_SIZES = (10, 100, WHY_KB)
PROBES = ("A heavy red cup will fall if it is on the sticking-out end of a board.",
          "There is a red cup on the board.",
          "The green can is on the table.")
TASK = "Put the green can on the table."
QUESTION = "What is on the board?"
RELEVANT = ("An object will fall if it is on the sticking-out end of a board and there is "
            "nothing on the other end of the board.", "Nothing may fall.")


# --- batch ----------------------------------------------------------------------------
def bench_batch(rules: RuleSet, runs: int) -> dict[str, Any]:
    """Sentences per second at each batch size, for one sentence repeated and mixed ones."""
    mixed = golden_sentences()
    if not mixed:
        raise KejiaError("no golden sentences: run from the project folder (tests/golden)")
    figures: dict[str, Any] = {}
    for kind in ("same", "mixed"):
        rates = {}
        for size in BATCHES:
            lines = [SAME] * size if kind == "same" else list(itertools.islice(
                itertools.cycle(mixed), size))
            rates[str(size)] = statistics.median(_batch_rate(rules, lines) for _ in range(runs))
        figures[kind] = {"per_s": rates, "ratio": rates[str(BATCHES[-1])] / rates[str(BATCHES[0])]}
    return {"runs": runs, **figures}


def _batch_rate(rules: RuleSet, lines: list[str]) -> float:
    transformer = Transformer(rules)  # a fresh one, as each transform process has
    start = time.perf_counter()
    for line in lines:
        transformer.translate(line)
    return len(lines) / (time.perf_counter() - start)


def batch_report(result: dict[str, Any]) -> tuple[str, bool]:
    """The batch figures in words; met when 20,000 lines keep 0.7 of the 200-line rate."""
    lines = []
    for kind in ("same", "mixed"):
        rates = result[kind]["per_s"]
        lines.append(f"{kind:5}: " + ", ".join(f"{int(n):,} lines {rates[n]:,.0f}/s"
                                              for n in rates)
                     + f"; 20,000 at {result[kind]['ratio']:.2f} of 200")
    lines.append(f"medians of {result['runs']} runs, a fresh Transformer per batch; target: "
                 f"20,000 lines at {TARGETS['batch']} of the rate at 200 or better")
    ok = all(result[k]["ratio"] >= TARGETS["batch"] for k in ("same", "mixed"))
    return "\n".join(lines), ok


# --- a KB of many sentences -----------------------------------------------------------
_SIZES = ("small", "large", "heavy", "light", "")
_COLORS = ("red", "green", "blue", "yellow", "white", "black", "orange")
_NOUNS = ("book", "bottle", "can", "beer", "cup", "box")


def _phrase(*words: str) -> str:
    return " ".join(w for w in words if w)


def generated(count: int, keep: Callable[[str], bool] = lambda _: True) -> list[str]:
    """`count` different sentences of knowledge that `keep` lets through.

    Four causal rules, then one new thing ("There is a small red cup on the table.").
    """
    causal = [f"A {_phrase(s, c, n)} will {v} if it is on a {p}." for v, p, s, c, n in
              itertools.product(("fall", "break"), ("board", "table"), _SIZES, _COLORS, _NOUNS)]
    things = [f"There is a {_phrase(s, c, n)} on the {p}." for p, s, c, n in
              itertools.product(("table", "board"), _SIZES, _COLORS, _NOUNS)]
    mixed = _interleaved(causal, things)
    made = [s.replace(" a orange", " an orange") for s in mixed if keep(s)]
    if len(made) < count:
        raise KejiaError(f"bench: only {len(made)} different sentences to teach, not {count}")
    return made[:count]


def _interleaved(causal: list[str], things: list[str]) -> list[str]:
    return [s for n, one in enumerate(things) for s in (*causal[4 * n:4 * n + 4], one)]


def _unrelated(sentence: str) -> bool:
    """Knowledge that neither makes the task's cans ambiguous nor makes anything fall."""
    return " can " not in sentence and "fall" not in sentence


def _filled(session: Session, sentences: list[str]) -> None:
    """Teach the sentences without checking each (untimed set-up: they are consistent).

    The world is kept here, move by move, so that setting up a large KB costs the same
    whatever the version of the code measured.
    """
    world = session.world()
    taken: set[str] = set()
    for text in sentences:
        for drs in session.transformer.drs(text):
            translation = kb_taught.fresh_constants(session.transformer.compile(drs),
                                                    session.kb, taken)
            taken |= {n for r in translation.rules for n in kb_taught.invented(r.text)}
            placed = tuple(teaching._introduced(session, drs, translation, world))
            for placement in placed:
                world = placement.applied(world)
            session.kb.add(drs.text, drs.shape, kb_taught.taught_rules(translation),
                           kb_taught.versions(translation), placed)
    session.changed()


def cpu() -> float:
    """CPU seconds of this process and of its finished workers (a request runs in one)."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    workers = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + workers.ru_utime + workers.ru_stime


def _timed(call: Callable[[], Any], runs: int) -> float:
    times = []
    for _ in range(runs):
        start = cpu()
        call()
        times.append(cpu() - start)
    return statistics.median(times)


def _taught(session: Session, runs: int) -> Iterator[dict[str, float]]:
    """The median CPU times of each probe taught (then undone), in each part of the turn.

    ``say``: the sentence taught with a spare worker made before it (the TUI's way);
    ``background``: making the spares (after the turn, while the user types);
    ``undo``: taking it back; ``forked``: taught with the worker forked in its path.
    """
    for sentence in PROBES:
        times: dict[str, list[float]] = {"say": [], "background": [], "undo": [],
                                         "forked": []}
        for _ in range(runs):
            for forked in (False, True):
                session.drop_spare()  # a forked turn's own worker is the only one
                start = cpu()
                if not forked:
                    session.prepare()
                made = cpu()
                reply = session.say(sentence)
                said = cpu()
                if reply.kind != "learned":
                    raise KejiaError(f"bench teach: {sentence!r} was not taught: {reply.text}")
                if not forked:
                    session.prepare()
                ready = cpu()
                session.undo()
                times["forked" if forked else "say"].append(said - made)
                if not forked:
                    times["background"].append(made - start + ready - said)
                    times["undo"].append(cpu() - ready)
        yield {part: statistics.median(values) for part, values in times.items()}


# --- teach ----------------------------------------------------------------------------
def bench_teach(runs: int, rules: list[Path]) -> dict[str, Any]:
    """A sentence taught into the empty KB (the baseline) and into KBs of SIZES sentences."""
    with tempfile.TemporaryDirectory(prefix="kejia-bench-") as folder:
        session = open_session(Path(folder) / "kb", rules=rules, time_limit=600)
        try:
            session.say(PROBES[0])
            session.undo()  # warm up
            sizes: dict[str, list[dict[str, float]]] = {"0": list(_taught(session, runs))}
            made = 0
            for size in SIZES:
                _filled(session, generated(size)[made:])
                made = size
                session.say(PROBES[0])
                session.undo()  # the first check in a KB grounds it once, whole
                sizes[str(size)] = list(_taught(session, runs))
        finally:
            session.close()
    def median(size: str, part: str = "say") -> float:
        return statistics.median(t[part] for t in sizes[size])

    return {"runs": runs, "sentences": LARGE, "probes": list(PROBES), "sizes": sizes,
            "empty_median_s": median("0"), "large_median_s": median(str(LARGE)),
            "large_forked_median_s": median(str(LARGE), "forked"),
            "large_background_median_s": median(str(LARGE), "background"),
            "large_undo_median_s": median(str(LARGE), "undo")}


def teach_report(result: dict[str, Any]) -> tuple[str, bool]:
    """The teaching figures in words; met when the median at LARGE is under 30 ms."""
    sizes = result["sizes"]
    lines = []
    for i, probe in enumerate(result["probes"]):
        lines.append(probe)
        for part, said in (("say", "taught"), ("forked", "forked in its path"),
                           ("background", "spares, background"), ("undo", "undone")):
            lines.append(f"  {said:>20}: " + ", ".join(
                f"{t[i][part] * 1000:6.1f} ms at {int(n):,}" for n, t in sizes.items()))
    ms = {k: v * 1000 for k, v in result.items() if k.endswith("_s")}
    lines.append(f"taught: median {ms['large_median_s']:.1f} ms at {result['sentences']:,} "
                 f"sentences against {ms['empty_median_s']:.1f} ms in the empty KB, with the "
                 f"request's worker forked ahead (forked in the request's path: "
                 f"{ms['large_forked_median_s']:.1f} ms; the spares' background: "
                 f"{ms['large_background_median_s']:.1f} ms per turn; undo "
                 f"{ms['large_undo_median_s']:.1f} ms)\n(CPU time of the process and its "
                 f"workers, medians of {result['runs']} runs); target < "
                 f"{TARGETS['teach'] * 1000:.0f} ms")
    return "\n".join(lines), result["large_median_s"] < TARGETS["teach"]


# --- why ------------------------------------------------------------------------------
def bench_why(runs: int, rules: list[Path]) -> dict[str, Any]:
    """"Why?" after a plan in KBs of WHY_SIZES sentences, against one plan of the task."""
    sizes: dict[str, dict[str, float]] = {}
    answer = None
    with tempfile.TemporaryDirectory(prefix="kejia-bench-") as folder:
        session = open_session(Path(folder) / "kb", rules=rules, time_limit=3600)
        try:
            sentences = [*RELEVANT, *generated(WHY_SIZES[-1] - len(RELEVANT), _unrelated)]
            made = 0
            for size in WHY_SIZES:
                _filled(session, sentences[made:size])
                made = size
                first = session.say(TASK)
                if first.kind != "plan":
                    raise KejiaError(f"bench why: {TASK!r} gave no plan: {first.text}")
                plan = _timed(lambda: session.say(TASK), runs)
                answer = session.say("Why?")
                why = _timed(lambda: session.say("Why?"), runs)
                sizes[str(size)] = {"plan_s": plan, "why_s": why, "ratio": why / plan,
                                    **_why_question(session, runs)}
        finally:
            session.close()
    large = sizes[str(WHY_KB)]
    return {"runs": runs, "sentences": WHY_KB, "task": TASK, "question": QUESTION,
            "sizes": sizes, "plan_s": large["plan_s"], "why_s": large["why_s"],
            "ratio": large["ratio"], "question_ratio": large["question_ratio"],
            "answer": answer.text if answer is not None else ""}


def _why_question(session: Session, runs: int) -> dict[str, float]:
    """"Why?" after QUESTION against one answer to it (CPU time, medians)."""
    answer = _timed(lambda: session.say(QUESTION), runs)

    def why() -> None:
        session.say(QUESTION)
        said = session.say("Why?")
        if said.kind != "explanation" or "I checked" in said.text:
            raise KejiaError(f"bench why: no whole explanation of {QUESTION!r}: {said.text}")

    asked = _timed(why, runs) - answer  # the question again, so that "Why?" explains it
    return {"answer_s": answer, "why_question_s": asked, "question_ratio": asked / answer}


def why_report(result: dict[str, Any]) -> tuple[str, bool]:
    """The "Why?" figures in words; met when it takes at most TARGETS["why"] plans."""
    lines = [f"\"Why?\" after '{result['task']}' (CPU time of the process and its workers, "
             f"medians of {result['runs']} runs):"]
    lines += [f"  {int(n):5,} sentences: {f['why_s']:.2f} s against {f['plan_s']:.2f} s for "
              f"the plan ({f['ratio']:.1f} plans)" for n, f in result["sizes"].items()]
    lines.append(f"\"Why?\" after '{result['question']}':")
    lines += [f"  {int(n):5,} sentences: {f['why_question_s']:.2f} s against "
              f"{f['answer_s']:.2f} s for the answer ({f['question_ratio']:.1f} answers)"
              for n, f in result["sizes"].items()]
    lines.append(f"target: within {TARGETS['why']:g} plans (answers) at {result['sentences']} "
                 "sentences")
    return "\n".join(lines), max(result["ratio"], result["question_ratio"]) <= TARGETS["why"]
