"""PDDL out: a world and a task as a STRIPS domain and problem that classical planners solve.

The export is checked by what a user of another planner gets: the goal and the facts of
the world in the problem, the taught rules it cannot say named, clear refusals, and (with
the [bench] extra) Fast Downward's optimal plan as long as the workbench's own.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.grammar.errors import KejiaError
from kejia.workbench.bench.families import gripper, household
from kejia.workbench.bench.planning import flat
from kejia.workbench.pddl import export_task

HOME = """schema: 1
rooms: [room1, room2, room3]
doors:
  - {between: [room1, room2]}
  - {between: [room2, room3], closed: true}
robot: {at: room1, hands: 1}
user: {at: room1}
furniture:
  - {id: table1, sort: table, at: room1}
  - {id: shelf3, sort: shelf, at: room3}
objects:
  - {id: cup1, sort: cup, color: red, on: table1}
  - {id: cup2, sort: cup, color: blue, on: shelf3}
"""


@pytest.fixture()
def home(tmp_path) -> Path:
    path = tmp_path / "home.yaml"
    path.write_text(HOME, encoding="utf-8")
    return path


def test_the_problem_holds_the_world_and_the_goal_the_sentence_names(home):
    written = export_task(home, "Put the red cup on shelf3 and put cup2 on table1.")
    assert "(:goal (and (on cup1 shelf3) (on cup2 table1)))" in written.problem
    for fact in ("(on cup1 table1)", "(at-agent room1)", "(door-open door-room1-room2)",
                 "(free hand1)", "(small cup1)", "(in-room shelf3 room3)"):
        assert fact in written.problem
    assert "(door-open door-room2-room3)" not in written.problem  # closed in the world
    assert written.notes == []


def test_going_through_two_doors_is_one_goto_along_a_route_that_needs_both_open(home):
    written = export_task(home, "Put cup2 on table1.")
    route = [line.strip() for line in written.problem.splitlines()
             if line.strip().startswith("(route-door route-room1-room3 ")]
    assert route[:2] == ["(route-door route-room1-room3 slot-1 door-room1-room2)",
                         "(route-door route-room1-room3 slot-2 door-room2-room3)"]
    # the slots past the route's end hold padding doors, open from the start
    assert all("no-door-" in line for line in route[2:]) and len(route) > 2
    [goto] = [b for b in written.domain.split("(:action") if b.startswith(" go\n")]
    for slot in range(1, len(route) + 1):
        assert f"(route-door ?rt slot-{slot} ?d{slot})" in goto
        assert f"(door-open ?d{slot})" in goto


def test_the_domain_is_the_same_text_for_different_homes(tmp_path):
    """Lifted: no room, door or route of a world in it (macros learned on one home apply)."""
    small, large = household(3, 2, seed=3), household(8, 6, hands=2, shape="tree", seed=5)
    first = export_task(small.write(tmp_path), small.task)
    second = export_task(large.write(tmp_path), large.task)
    assert first.problem != second.problem
    assert first.domain == second.domain
    assert "room1" not in first.domain and "door-room" not in first.domain


def test_a_taught_rule_is_named_not_dropped(home):
    written = export_task(home, "Put cup2 on table1.", ["Nothing may fall."])
    [note] = written.notes
    assert "falling" in note and "STRIPS" in note
    assert written.problem.startswith("; taught rule not in the PDDL")


def test_a_goal_some_of_several_things_meet_is_refused(home):
    with pytest.raises(KejiaError, match="several things"):
        export_task(home, "Put a cup on table1.")


def test_the_cli_writes_both_files_and_says_what_it_left_out(cli, home, tmp_path):
    done = cli("export", "pddl", "--world", str(home), "--teach", "Nothing may fall.",
               "Put cup1 on shelf3.", "-o", str(tmp_path / "out"))
    assert done.returncode == 0
    assert (tmp_path / "out" / "domain.pddl").is_file()
    assert "(on cup1 shelf3)" in (tmp_path / "out" / "problem.pddl").read_text()
    assert "note: taught rule not in the PDDL" in done.stderr


def test_the_cli_refuses_what_it_cannot_write_with_exit_2(cli, tmp_path):
    two_beers = Path(__file__).resolve().parent.parent / "examples" / "two_beers"
    done = cli("export", "pddl", "--world", str(two_beers),
               "Fetch two beers from the dining room.", "-o", str(tmp_path / "out"))
    assert done.returncode == 2
    assert "no STRIPS form" in done.stderr


@pytest.mark.parametrize("instance", [household(3, 2), household(4, 3, shape="tree"),
                                      household(3, 2, stacked=2), gripper(4)],
                         ids=lambda i: i.name)
def test_fast_downward_optimal_plans_are_as_long_as_the_flat_planners(instance, tmp_path):
    pytest.importorskip("unified_planning")
    pytest.importorskip("up_fast_downward")
    from kejia.workbench.bench.planning import fast_downward

    world = instance.write(tmp_path)
    domain, problem = export_task(world, instance.task).write(tmp_path / "pddl")
    ours = flat(instance, world, 60.0)
    theirs = fast_downward("fd-opt", domain, problem, 60.0)
    assert ours.length is not None and ours.length == theirs.length


STACKED = HOME.replace("  - {id: cup2, sort: cup, color: blue, on: shelf3}\n",
                       "  - {id: cup2, sort: cup, color: blue, on: shelf3}\n"
                       "  - {id: napkin1, sort: napkin, on: cup2}\n")


def test_a_thing_lying_on_another_must_be_lifted_off_before_that_one_is_picked_up(tmp_path):
    path = tmp_path / "stacked.yaml"
    path.write_text(STACKED, encoding="utf-8")
    written = export_task(path, "Put cup2 on table1.")
    for fact in ("(on-thing napkin1 cup2)", "(covered cup2)", "(under-spot cup2 shelf3)"):
        assert fact in written.problem
    picks = [b for b in written.domain.split("(:action") if b.startswith(" pick_up_")]
    assert len(picks) == 4 and all("(not (covered ?o))" in b for b in picks)
    assert "(not (covered ?x))" in next(b for b in picks if b.startswith(" pick_up_off"))
    plain = export_task(_plain(tmp_path), "Put cup2 on table1.")
    assert "covered" not in plain.domain  # a home without stacks: the domain as before


def _plain(folder: Path) -> Path:
    path = folder / "plain.yaml"
    path.write_text(HOME, encoding="utf-8")
    return path


def test_two_things_lying_on_one_are_refused(tmp_path):
    path = tmp_path / "two.yaml"
    path.write_text(STACKED + "  - {id: letter1, sort: letter, on: cup2}\n", encoding="utf-8")
    with pytest.raises(KejiaError, match="at most one thing lying on another"):
        export_task(path, "Put cup2 on table1.")


def test_a_world_file_with_dots_in_its_name_gives_a_problem_pddl_reads(tmp_path):
    path = tmp_path / "home-c0.7.yaml"
    path.write_text(HOME, encoding="utf-8")
    assert "(define (problem home-c0-7)" in export_task(path, "Put cup2 on table1.").problem
