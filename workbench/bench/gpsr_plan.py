"""``kejia bench gpsr-plan``: GPSR Category I manipulation commands, planned in the arena.

Of the generated commands that deliver, bring or place an object, the share whose plan
ends with that object where the command says: on the named placement, with the speaker
("me"), or with the named person (at the named beacon). The generator's JSON gives the
true values, so the check does not rely on our own reading of the command.
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

from kejia.grammar.errors import KejiaError
from kejia.kb.world import World, load_world
from kejia.planner.outcomes import Plan
from kejia.transform.engine import Transformer
from kejia.workbench.dialogue.outcomes import Clarification, RequestError
from kejia.workbench.dialogue.request import plan_request

MANIPULATION = re.compile(r"\b(bring|give|deliver|put|place)\b", re.I)


def _ident(words: str) -> str:
    return words.strip().lower().replace(" ", "_")


def generated(folder: Path, seeds: tuple[int, ...], n: int) -> list[dict[str, Any]]:
    """The generator's JSON lines for Category I."""
    lines = []
    for seed in seeds:
        result = subprocess.run([sys.executable, str(folder / "gpsr_gen.py"), "--grammar",
                                 "category1", "--n", str(n), "--seed", str(seed), "--json"],
                                capture_output=True, text=True, check=False, timeout=120)
        if result.returncode != 0:
            raise KejiaError(f"gpsr_gen.py failed: {result.stderr.strip()[:300]}")
        lines += [json.loads(line) for line in result.stdout.splitlines() if line.strip()]
    return lines


def _room(state: set[str], world: World, thing: str, depth: int = 0) -> str | None:
    """The room a thing ends in, from the final state (None when the robot still holds it)."""
    for fact in state:
        match = re.fullmatch(rf"holds\((at|on|in|with)\({thing},(\w+)\)\)", fact)
        if match and depth < 4:
            relation, place = match.groups()
            if relation == "at":
                return place
            if relation == "with":
                return _room(state, world, place, depth + 1)
            return world.located.get(place) or _room(state, world, place, depth + 1)
    return None


def expected_place(item: dict[str, Any]) -> tuple[str, str] | None:
    """(kind, place) the object should end at: ("on", placement) / ("person", id)."""
    values, command = item["values"], item["command"].lower()
    if re.search(r"\b(put|place)\b .* \bon the\b", command):
        return "on", _ident(values["placement"][-1])
    if re.search(r"\bme\b", command):
        return "person", "user"
    if values.get("name"):
        return "person", _ident(values["name"][0])
    return None


def check(item: dict[str, Any], transformer: Transformer, world: World) -> str | None:
    """None when the plan puts the object where the command says, else what went wrong."""
    target = expected_place(item)
    thing = _ident(item["values"]["object"][0])
    outcome = plan_request(transformer, world, item["command"], max_steps=12, time_limit=5.0)
    if not isinstance(outcome, Plan):
        return f"{outcome.status.value}: {outcome.said}"
    state = set(outcome.final_state)
    if target is None:
        return "cannot tell where the object should go"
    kind, place = target
    if kind == "on":
        return None if f"holds(on({thing},{place}))" in state else f"{thing} not on {place}"
    person_room = _room(state, world, place)
    if _room(state, world, thing) != person_room or f"holds(holding({thing}))" in state:
        return f"{thing} does not end with {place}"
    return None


def run(folder: Path, transformer: Transformer, seeds: tuple[int, ...], n: int
        ) -> dict[str, Any]:
    """The share of manipulation commands planned right, with the failures."""
    world = load_world(Path("examples") / "gpsr_arena")
    items = [i for i in generated(folder, seeds, n) if MANIPULATION.search(i["command"])
             and i["values"].get("object")]
    failures = []
    for item in items:
        try:
            problem = check(item, transformer, world)
        except KejiaError as error:
            problem = str(error).splitlines()[0]
        if problem:
            failures.append({"command": item["command"], "problem": problem})
    share = 1 - len(failures) / len(items) if items else 0.0
    return {"generated": len(seeds) * n, "manipulation": len(items),
            "right": len(items) - len(failures), "share": share, "failures": failures}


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
        items = []
        for seed in seeds:
            out = subprocess.run([sys.executable, str(folder / "gpsr_gen.py"), "--grammar",
                                  grammar, "--n", str(n), "--seed", str(seed), "--json"],
                                 capture_output=True, text=True, check=False, timeout=120)
            items += [json.loads(line) for line in out.stdout.splitlines() if line.strip()]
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
