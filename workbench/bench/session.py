"""``kejia bench session``: how fast the dialogue answers as the user types and teaches.

- feedback: ``Session.check`` on every prefix of each sentence, as the TUI calls it on
  each keystroke (a parse error with its caret, or accepted); target 50 ms;
- taught: ``Session.say`` of a sentence of knowledge until it is in the KB on disk
  (translated, checked for contradictions, written atomically with fsync); target 100 ms.
  Each taught sentence is undone (untimed) so every run teaches into the same KB.

Times are CPU seconds of the process and its finished workers (the machine may be shared).
"""

from __future__ import annotations

import statistics
import tempfile
from pathlib import Path
from typing import Any

from kejia.grammar.errors import KejiaError
from kejia.kb.store import TaughtRule, open_kb
from kejia.workbench.bench.costs import cpu
from kejia.workbench.dialogue.session import builtin_world, open_session

KNOWLEDGE = (
    "An object will fall if it is on the sticking-out end of a board and there is nothing "
    "on the other end of the board.",
    "Nothing may fall.",
    "The green can is on the table.",
    "There is a red can on the table.",
    "A cup is on the table.",
    "The door is not open.",
)
TARGETS = {"feedback": 0.05, "taught": 0.1}
LARGE = 500  # sentences already in the KB for the second teaching figure


def _percentile(values: list[float], share: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(share * len(ordered)))]


def bench_session(runs: int, rules: list[Path]) -> dict[str, Any]:
    """Feedback and teaching times over `runs` runs, in a fresh KB on the built-in world."""
    with tempfile.TemporaryDirectory(prefix="kejia-bench-") as folder:
        session = open_session(Path(folder) / "kb", rules=rules)
        try:
            prefixes = [s[:n] for s in KNOWLEDGE for n in range(1, len(s) + 1)]
            for text in prefixes:  # warm up
                session.check(text)
            feedback: list[float] = []
            taught: list[float] = []
            for _ in range(runs):
                for text in prefixes:
                    start = cpu()
                    session.check(text)
                    feedback.append(cpu() - start)
                for sentence in KNOWLEDGE:
                    start = cpu()
                    reply = session.say(sentence)
                    taught.append(cpu() - start)
                    if reply.kind != "learned":
                        raise KejiaError(f"bench session: {sentence!r} was not taught: "
                                         f"{reply.text}")
                    session.undo()
        finally:
            session.close()
        large = _taught_into_large_kb(Path(folder) / "large", runs, rules)
    return {"runs": runs, "keystrokes": len(prefixes), "sentences": len(KNOWLEDGE),
            "large_kb_sentences": LARGE, "large_taught_median_s": statistics.median(large),
            "feedback_median_s": statistics.median(feedback),
            "feedback_p95_s": _percentile(feedback, 0.95), "feedback_max_s": max(feedback),
            "taught_median_s": statistics.median(taught),
            "taught_p95_s": _percentile(taught, 0.95), "taught_max_s": max(taught)}


def _taught_into_large_kb(folder: Path, runs: int, rules: list[Path]) -> list[float]:
    """Teaching times into a KB that already holds LARGE sentences (stored facts)."""
    kb = open_kb(folder, None, builtin_world())
    for n in range(LARGE):
        kb.add(f"Fact {n}.", "assertion/state", [TaughtRule(f"bench_fact({n}).", "bench", "")],
               {})
    kb.close()
    session = open_session(folder, rules=rules)
    times = []
    try:
        for _ in range(runs):
            for sentence in KNOWLEDGE:
                start = cpu()
                session.say(sentence)
                times.append(cpu() - start)
                session.undo()
    finally:
        session.close()
    return times


def report(result: dict[str, Any]) -> tuple[str, bool]:
    """The figures in words, and whether both targets are met (by the medians)."""
    ok = (result["feedback_median_s"] < TARGETS["feedback"]
          and result["taught_median_s"] < TARGETS["taught"])
    ms = {k: v * 1000 for k, v in result.items() if k.endswith("_s")}
    text = (f"feedback as you type: median {ms['feedback_median_s']:.2f} ms, p95 "
            f"{ms['feedback_p95_s']:.2f} ms, max {ms['feedback_max_s']:.1f} ms over "
            f"{result['keystrokes']} keystrokes × {result['runs']} runs; target < 50 ms\n"
            f"sentence taught into the KB (on disk): median {ms['taught_median_s']:.1f} ms, p95 "
            f"{ms['taught_p95_s']:.1f} ms, max {ms['taught_max_s']:.1f} ms over "
            f"{result['sentences']} sentences × {result['runs']} runs; target < 100 ms\n"
            f"the same into a KB of {result['large_kb_sentences']} sentences: median "
            f"{ms['large_taught_median_s']:.1f} ms")
    return text, ok
