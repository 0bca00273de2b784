"""The paper's pick_up listing: refused as printed, and right once it has domains."""

from __future__ import annotations

import re
from pathlib import Path

import clingo

from kejia.transform.validation import Validator

LISTING = (Path(__file__).parent / "golden" / "paper_pick_up.lp").read_text(encoding="utf-8")


def _with_domains(listing: str) -> str:
    """Add object(A) and time(T) to every rule body, as a runnable encoding must."""
    rules = [line for line in listing.splitlines() if line and not line.startswith("%")]
    return "\n".join(re.sub(r"\.$", ", object(A), time(T).", rule) for rule in rules)


def _models(program: str) -> list[set[str]]:
    control = clingo.Control(["0", "--warn=none"])
    control.add("base", [], program)
    control.ground([("base", [])])
    models: list[set[str]] = []
    control.solve(on_model=lambda m: models.append({str(s) for s in m.symbols(atoms=True)}))
    return models


def test_as_printed_clingo_refuses_it():
    messages = Validator().check(LISTING.replace("lasttime", "1"), "paper")
    assert any("'A' is unsafe" in m for m in messages)
    assert any("'T' is unsafe" in m for m in messages)


WORLD = ("#const lasttime = 1. time(0..1). object(book). object(fridge). size(book,small). "
         "size(fridge,large). holds(samelocation(agent,book),0). "
         "holds(samelocation(agent,fridge),0). holds(handempty,0).\n")


def test_a_small_thing_at_hand_can_be_picked_up():
    models = _models(WORLD + _with_domains(LISTING) + "\n:- not occurs(pick_up(book),0).")
    assert models and all("holds(holding(book),1)" in m for m in models)
    assert all("-holds(handempty,1)" in m for m in models)


def test_a_large_thing_is_never_held():
    models = _models(WORLD + _with_domains(LISTING) + "\n:- not occurs(pick_up(fridge),0).")
    assert models and not any("holds(holding(fridge),1)" in m for m in models)


def test_nothing_is_picked_up_without_being_at_the_same_place():
    world = WORLD.replace("holds(samelocation(agent,book),0). ", "")
    assert _models(world + _with_domains(LISTING) + "\n:- not occurs(pick_up(book),0).") == []
