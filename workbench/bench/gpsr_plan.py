"""``kejia bench gpsr-plan``: GPSR commands planned on two arena layouts, judged by intent.

Every generated Category I, II and III command is split into what it asks (`gpsr_judge`:
from the generator's JSON, not from our own parse) and its plan judged part by part:
handed to the person, on the named furniture, looked before telling, went to the beacon
before speaking, seen in the named room. A command that gets no plan is judged by what it
should have got: complete commands a plan (a question back or an error is wrong), Category
III's incomplete ones a question, its erroneous ones an error.
"""

from __future__ import annotations

import json
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from kejia.grammar.errors import KejiaError
from kejia.kb.world import World, load_world
from kejia.planner.outcomes import Plan
from kejia.transform.engine import Transformer
from kejia.workbench.bench import gpsr_judge as judging
from kejia.workbench.dialogue.outcomes import Clarification, RequestError
from kejia.workbench.dialogue.request import plan_request

LAYOUTS = ("gpsr_arena", "gpsr_arena_2")
GRAMMARS = ("category1", "category2", "category3")
TIME_LIMIT = {"category1": 5.0, "category2": 3.0, "category3": 3.0}
MAX_STEPS = 12
# (understood, right) shares the issue asks for; Category I decides the exit code.
TARGETS = {"category1": (0.99, 0.99), "category2": (0.95, 0.90), "category3": (0.85, 0.75)}
# Planning a Category I command, in process, in CPU time (the process's, clingo's solving
# thread included): the machine may be shared, and waiting for a core is not planning.
TIME_TARGETS = {"median_s": 0.1, "worst_s": 1.0}


def generated(folder: Path, seeds: tuple[int, ...], n: int, grammar: str = "category1"
              ) -> list[dict[str, Any]]:
    """The generator's JSON lines for `grammar`, `n` per seed."""
    lines = []
    for seed in seeds:
        result = subprocess.run([sys.executable, str(folder / "gpsr_gen.py"), "--grammar",
                                 grammar, "--n", str(n), "--seed", str(seed), "--json"],
                                capture_output=True, text=True, check=False, timeout=120)
        if result.returncode != 0:
            raise KejiaError(f"gpsr_gen.py failed: {result.stderr.strip()[:300]}")
        lines += [json.loads(line) for line in result.stdout.splitlines() if line.strip()]
    return lines


def layout_of(world: World) -> judging.Layout:
    """The rooms, furniture rooms and object categories of a world, for the judge."""
    categories = {o["id"]: str(o.get("category", "")) for o in world.data.get("objects", [])}
    placed = frozenset(p["id"] for p in world.data.get("people", []) if p.get("at"))
    positions = {o["id"]: (str(o["on"]), float(o["position"]))
                 for o in world.data.get("objects", []) if "position" in o and "on" in o}
    return judging.Layout(frozenset(world.rooms), dict(world.located), categories, placed,
                          positions)


def _said(outcome: Any) -> str:
    text = str(getattr(outcome, "said", "") or getattr(outcome, "reason", ""))
    return text.splitlines()[0] if text else ""


def _not_planned(wanted: str, status: str, said: str) -> str:
    """Why an outcome that is no plan is wrong for a command that wanted `wanted`."""
    if status == "rejected":
        return f"not understood: {said}"
    if wanted == "plan":
        kind = {"clarify": "asked back", "unknown_referent": "nothing fits",
                "error": "an error", "unknown": "no plan within the limits",
                "infeasible": "called infeasible"}.get(status, status)
        return f"{kind}, but the command is complete: {said}"
    return f"{status} where {'a question' if wanted == 'question' else 'an error'} was due: {said}"


def evaluate(item: dict[str, Any], transformer: Transformer, world: World,
             layout: judging.Layout) -> dict[str, Any]:
    """One command planned and judged: its parts, each right or why not, and its CPU time."""
    tasks = judging.tasks(item, layout)
    wanted = judging.wanted_outcome(item, layout)
    started, cpu = time.perf_counter(), time.process_time()
    try:
        outcome: Any = plan_request(transformer, world, item["command"], max_steps=MAX_STEPS,
                                    time_limit=TIME_LIMIT.get(item["grammar"], 3.0))
        status, said = outcome.status.value, _said(outcome)
    except KejiaError as error:
        outcome, status, said = None, "rejected", str(error).splitlines()[0]
    elapsed, wall = time.process_time() - cpu, time.perf_counter() - started
    steps: list[str] = []
    if wanted == "plan" and isinstance(outcome, Plan):
        steps = [s.action for s in outcome.steps]
        view = judging.PlanView.of(steps, [s.state for s in outcome.steps],
                                   outcome.initial_state)
        parts = [{"intent": t.intent, "judged": t.intent not in judging.NOT_JUDGED,
                  "why": judging.judge(t, view, layout)} for t in tasks]
        understood = True
    else:
        kinds = {"question": (Clarification,), "error": (RequestError,),
                 "refusal": (Clarification, RequestError), "plan": ()}[wanted]
        understood = isinstance(outcome, kinds)
        why = None if understood else _not_planned(wanted, status, said)
        parts = [{"intent": t.intent, "judged": True, "why": why} for t in tasks]
    right = understood and all(p["why"] is None for p in parts)
    return {"command": item["command"], "grammar": item["grammar"], "seed": item["seed"],
            "index": item["index"], "outcome": status, "said": said, "steps": steps,
            "understood": understood, "judged": all(p["judged"] for p in parts),
            "right": right, "parts": parts, "time_s": round(elapsed, 4),
            "wall_s": round(wall, 4)}


def summary(results: list[dict[str, Any]]) -> dict[str, Any]:
    """Figures for one grammar on one layout: commands, understood, right, per intent."""
    intents: dict[str, dict[str, int]] = {}
    for result in results:
        for part in result["parts"]:
            row = intents.setdefault(part["intent"], {"total": 0, "understood": 0, "right": 0,
                                                      "judged": int(part["judged"])})
            row["total"] += 1
            row["understood"] += int(result["understood"])
            row["right"] += int(result["understood"] and part["judged"] and part["why"] is None)
    judged = [r for r in results if r["judged"]]
    times = sorted(r["time_s"] for r in results) or [0.0]
    walls = sorted(r.get("wall_s", 0.0) for r in results) or [0.0]
    return {"commands": len(results), "understood": sum(r["understood"] for r in results),
            "judged": len(judged), "right": sum(r["right"] for r in judged),
            "intents": intents,
            "time": {"median_s": statistics.median(times), "worst_s": times[-1],
                     "wall_median_s": statistics.median(walls), "wall_worst_s": walls[-1]},
            "failures": [r for r in results if not r["right"] and r["judged"]],
            "not_judged": [r["command"] for r in results if not r["judged"]]}


def run(folder: Path, transformer: Transformer, seeds: tuple[int, ...], n: int,
        layouts: tuple[str, ...] = LAYOUTS, grammars: tuple[str, ...] = GRAMMARS,
        examples: Path = Path("examples")) -> dict[str, Any]:
    """Every grammar's commands on every layout, judged; figures and failures by layout."""
    items = {g: generated(folder, seeds, n, g) for g in grammars}
    figures: dict[str, dict[str, Any]] = {}
    for name in layouts:
        try:
            world = load_world(examples / name)
        except KejiaError as error:  # e.g. people at beacons, before the grid of places
            figures[name] = {"error": str(error).splitlines()[0]}
            continue
        layout = layout_of(world)
        figures[name] = {g: summary([evaluate(i, transformer, world, layout) for i in found])
                         for g, found in items.items()}
    return {"seeds": list(seeds), "per_seed": n, "layouts": figures,
            "targets": {g: {"understood": u, "right": r} for g, (u, r) in TARGETS.items()},
            "time_targets": TIME_TARGETS}


def share(part: int, whole: int) -> float:
    """The share `part` is of `whole` (0 for nothing)."""
    return part / whole if whole else 0.0


def target_met(result: dict[str, Any]) -> bool:
    """Whether Category I is right by intent at least 99 % on every layout."""
    wanted = TARGETS["category1"][1]
    return all("error" not in f and share(f["category1"]["right"], f["category1"]["judged"])
               >= wanted for f in result["layouts"].values() if "category1" in f or "error" in f)


def report(result: dict[str, Any], failures: int) -> str:
    """The table per layout and grammar, then the first `failures` failures per intent."""
    lines: list[str] = []
    for name, grammars in result["layouts"].items():
        if "error" in grammars:
            lines.append(f"{name}: the layout cannot be loaded: {grammars['error']}")
            continue
        for grammar, figures in grammars.items():
            lines += _table(name, grammar, figures, result["targets"].get(grammar))
    if failures:
        for name, grammars in result["layouts"].items():
            for grammar, figures in grammars.items():
                if grammar != "error":
                    lines += _failures(name, grammar, figures, failures)
    return "\n".join(lines)


def _table(name: str, grammar: str, figures: dict[str, Any],
           targets: dict[str, float] | None) -> list[str]:
    time_s = figures["time"]
    head = (f"{name} · {grammar}: {figures['commands']} commands, understood "
            f"{figures['understood']} ({share(figures['understood'], figures['commands']):.1%}), "
            f"right by intent {figures['right']} of {figures['judged']} judged "
            f"({share(figures['right'], figures['judged']):.1%})")
    if targets:
        head += f"; targets {targets['understood']:.0%} / {targets['right']:.0%}"
    lines = [head, f"  planning time per command (CPU): median {time_s['median_s'] * 1000:.0f} ms, "
                   f"worst {time_s['worst_s'] * 1000:.0f} ms"
                   + ("  (targets < 100 ms, < 1 s)" if grammar == "category1" else "")
                   + f"; wall time: median {time_s.get('wall_median_s', 0) * 1000:.0f} ms, "
                     f"worst {time_s.get('wall_worst_s', 0) * 1000:.0f} ms"]
    lines.append(f"  {'intent':44} {'understood':>12} {'right':>16}")
    for intent, row in sorted(figures["intents"].items(), key=lambda kv: -kv[1]["total"]):
        right = (f"{row['right']}/{row['total']} ({share(row['right'], row['total']):.0%})"
                 if row["judged"] else "not judged")
        lines.append(f"  {intent:44} {row['understood']:>5}/{row['total']:<6} {right:>16}")
    if figures["not_judged"]:
        lines.append(f"  not judged (no judge for a part): {len(figures['not_judged'])}")
    return lines


def _failures(name: str, grammar: str, figures: dict[str, Any], limit: int) -> list[str]:
    shown: dict[str, int] = {}
    lines: list[str] = []
    for result in figures["failures"]:
        for part in result["parts"]:
            if part["why"] is None or shown.get(part["intent"], 0) >= limit:
                continue
            if not shown:
                lines.append(f"wrong plans, {name} · {grammar} (first {limit} per intent):")
            shown[part["intent"]] = shown.get(part["intent"], 0) + 1
            plan = " ".join(result["steps"]) or "(no steps)"
            lines.append(f"  [{part['intent']}] seed {result['seed']} #{result['index']} "
                         f"{result['command']!r}: {part['why']}"
                         + (f"\n      plan: {plan}" if result["outcome"] == "plan" else ""))
    return lines


def dialogue(folder: Path, transformer: Transformer, seeds: tuple[int, ...], n: int
             ) -> dict[str, Any]:
    """Shares of incomplete commands asked back, and of incongruent ones refused.

    Incongruent ones count when the error names the mismatch (the role and the wrong kind
    of thing); the other outcomes are listed.
    """
    world = load_world(Path("examples") / "gpsr_arena")
    result: dict[str, Any] = {}
    kinds: tuple[tuple[str, type[Clarification | RequestError]], ...] = (
        ("incomplete", Clarification), ("incongruent", RequestError))
    for grammar, wanted in kinds:
        items = generated(folder, seeds, n, grammar)
        others: list[dict[str, str]] = []
        right = 0
        for item in items:
            try:
                outcome = plan_request(transformer, world, item["command"], max_steps=10,
                                       time_limit=3.0)
            except KejiaError as error:
                others.append({"command": item["command"], "status": "rejected",
                               "said": str(error).splitlines()[0]})
                continue
            if isinstance(outcome, wanted):
                right += 1
            else:
                others.append({"command": item["command"], "status": outcome.status.value,
                               "said": outcome.said})
        result[grammar] = {"commands": len(items), "right": right,
                           "wanted": wanted.status.value,
                           "share": right / len(items) if items else 0.0, "others": others}
    return result
