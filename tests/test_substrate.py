"""A substrate is a folder of data: a toy one plans with no Python, a bad one is exit 2."""

from __future__ import annotations

import json
import shutil
import threading
from pathlib import Path

import clingo
import pytest

from kejia.grammar.errors import KejiaError
from kejia.kb.world import load_world
from kejia.planner.compose import compose
from kejia.planner.incremental import IncrementalPlanner
from kejia.planner.outcomes import NoPlanWithin
from kejia.planner.solving import Limits, PlanningError, Solver, initial_model
from kejia.planner.substrate import default_substrate, load_substrate
from kejia.workbench.cli import main

TOY = Path(__file__).parent / "fixtures" / "toy_lamps"
TOY_ARGS = ("--substrate", str(TOY / "substrate"), "--rules", str(TOY / "rules"),
            "--world", str(TOY / "world.yaml"))


def run(capsys, *argv: str) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as exited:
        main(list(argv))
    out, err = capsys.readouterr()
    return int(exited.value.code), out, err


def test_a_toy_substrate_from_a_folder_plans_its_own_action(capsys):
    code, out, _ = run(capsys, "plan", *TOY_ARGS, "--answer", "lamp1", "--json",
                       "Illuminate the lamp.")
    data = json.loads(out)
    assert code == 0 and data["status"] == "plan"
    assert [s["action"] for s in data["steps"]] == ["flip(switch2)"]  # the switch of lamp1
    # lit/1 is declared inertial, so it is one of the plan's states
    assert data["final_state"] == ["holds(lit(lamp1))", "holds(lit(lamp2))"]


def test_the_toy_task_is_impossible_in_the_household_substrate(capsys):
    without = [a for a in TOY_ARGS if "substrate" not in a]
    code, out, _ = run(capsys, "plan", *without, "--answer", "lamp1", "--json",
                       "Illuminate the lamp.")
    assert code == 1 and json.loads(out)["status"] == "infeasible"  # no flip, no lit there


def test_kejia_run_takes_the_substrate_for_a_scenario(capsys):
    code, out, _ = run(capsys, "run", str(TOY), *TOY_ARGS[:4])
    assert code == 0 and "3 passed, 0 failed" in out and "plan: flip(switch2)" in out


def _copy(tmp_path: Path) -> Path:
    folder = tmp_path / "lamps"
    shutil.copytree(TOY / "substrate", folder)
    return folder


def test_an_unknown_key_in_a_substrate_is_exit_2_with_file_and_line(tmp_path, capsys):
    folder = _copy(tmp_path)
    declaration = folder / "substrate.yaml"
    declaration.write_text(declaration.read_text("utf-8").replace(
        "lit: {arity: 1, kind: inertial}", "lit: {arity: 1, kind: inertial, shwon: true}"),
        encoding="utf-8")
    code, out, err = run(capsys, "plan", *TOY_ARGS[2:], "--substrate", str(folder),
                         "Illuminate the lamp.")
    assert code == 2 and out == "" and "Traceback" not in err
    assert f"{declaration}:5: unknown key 'shwon' for fluent 'lit'" in err


def test_a_missing_program_file_is_exit_2_with_file_and_line(tmp_path, capsys):
    folder = _copy(tmp_path)
    (folder / "lamps.lp").unlink()
    code, _, err = run(capsys, "plan", *TOY_ARGS[2:], "--substrate", str(folder),
                       "Illuminate the lamp.")
    assert code == 2 and f"{folder / 'substrate.yaml'}:3: no file 'lamps.lp'" in err


def test_a_folder_without_a_declaration_is_named(tmp_path, capsys):
    code, _, err = run(capsys, "plan", *TOY_ARGS[2:], "--substrate", str(tmp_path),
                       "Illuminate the lamp.")
    assert code == 2 and "not a substrate folder (no substrate.yaml there)" in err


def test_a_goal_need_must_name_a_declared_fluent(tmp_path):
    folder = _copy(tmp_path)
    with (folder / "substrate.yaml").open("a", encoding="utf-8") as out:
        out.write("goals:\n  glowing: {needs: power}\n")
    with pytest.raises(KejiaError, match=r"substrate.yaml:9: 'glowing' is no fluent"):
        load_substrate(folder)


def test_the_household_declares_what_plans_show_and_what_goals_need():
    household = default_substrate()
    assert [f.name for f in household.shown] == ["at", "on", "in", "holding", "with", "open",
                                                 "pushed", "looked", "seen", "poured",
                                                 "displays"]
    assert {(g.fluent, g.needs) for g in household.goals} == {
        ("told", "topic"), ("with", "recipient"), ("delivered", "recipient"),
        ("samelocation", "paired"), ("seen", "sought"), ("looked", "looking"),
        ("answered", "asked"), ("accompanied", "led"), ("followed", "led"),
        ("poured", "pouring"),
        # relevance: what a plan may act on (several needs for one fluent)
        *((f, "relevant") for f in ("with", "delivered", "samelocation", "at", "on", "in",
                                    "holding", "poured"))}
    assert household.relaxed is not None and household.relaxed.name == "household_relaxed.lp"


def test_a_grounding_error_is_a_planning_error_quoting_clingo():
    solver = Solver()
    solver.add("base", [], "p(X) :- not q(X).")
    with pytest.raises(PlanningError, match="could not be grounded: error: .*unsafe"):
        solver.ground([("base", [])])


def test_one_deadline_covers_the_whole_request(transformer):
    world = load_world(Path("examples/two_beers"))
    parts = compose(transformer.translate("Fetch two beers from the dining room."))
    spent = Limits.within(0.0)  # the request arrived, and its time is already up
    result = IncrementalPlanner(world, parts, limits=spent).plan()
    assert isinstance(result, NoPlanWithin)
    assert result.reason == "no plan found within the time limit of 0 s (0 steps tried)"


def test_a_solve_without_deadline_can_be_cancelled_from_another_thread():
    solver = Solver()
    # pigeons into fewer holes: unsatisfiable, and hard to prove so
    solver.add("base", [], "1 { in(P,1..13) } 1 :- P = 1..14. :- in(P,H), in(Q,H), P < Q.")
    solver.ground([("base", [])])
    threading.Timer(0.2, solver.cancel).start()
    result = solver.solve()
    assert result is not None and result.interrupted and solver.cancelled


def test_the_initial_model_holds_the_substrate_state_at_zero():
    world = load_world(TOY / "world.yaml")
    toy = load_substrate(TOY / "substrate")
    atoms = initial_model(world, ["bright(L) :- holds(lit(L),0)."], substrate=toy)
    assert atoms is not None
    assert clingo.Function("bright", [clingo.Function("lamp2")]) in atoms
    assert clingo.Function("bright", [clingo.Function("lamp1")]) not in atoms


def test_a_task_is_not_proven_impossible_when_the_time_is_up(transformer):
    from kejia.planner import feasibility

    world = load_world(Path("examples/general_service"))
    task = transformer.translate("Give Jim the fridge.")
    assert feasibility.check(world, [], task) is not None  # provably impossible in time
    assert feasibility.check(world, [], task, limits=Limits.within(0.0)) is None


def test_a_model_that_had_no_time_is_not_taken_for_no_model():
    from kejia.planner.solving import OutOfTime

    world = load_world(TOY / "world.yaml")
    with pytest.raises(OutOfTime):
        initial_model(world, [], substrate=load_substrate(TOY / "substrate"),
                      limits=Limits.within(0.0))
