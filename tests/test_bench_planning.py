"""The planning benchmark's families: worlds the workbench reads and tasks it plans."""

from __future__ import annotations

import pytest

from kejia.kb.predicates import Belongs
from kejia.kb.world import load_world
from kejia.workbench.bench.families import cluttered, gripper, household, suite
from kejia.workbench.bench.planning import Run, flat, report


def test_every_thing_of_a_household_starts_out_of_its_place_in_another_room(tmp_path):
    instance = household(8, 8, seed=3)
    world = load_world(instance.write(tmp_path))
    assert len(world.rooms) == 8
    for thing, target in instance.goals:
        where = world.whereabouts(thing)
        assert where is not None
        assert world.room_of(where[1]) != world.room_of(target)
    assert instance.task.startswith(f"Put {instance.goals[0][0]} on {instance.goals[0][1]} and")
    assert household(8, 8, seed=3) == instance  # deterministic in its seed


def test_a_tree_home_has_one_door_fewer_than_rooms(tmp_path):
    world = household(7, 2, shape="tree").world
    assert world.count("between:") == 6
    assert "{between: [room1, room3]" in world and "{between: [room3, room7]" in world


def test_the_flat_planner_carries_two_balls_at_a_time_in_gripper(tmp_path):
    instance = gripper(4)
    run = flat(instance, instance.write(tmp_path), 60.0)
    assert run.length == 11 == instance.optimal  # the IPC optimum, 3n - 1


def test_the_table_says_not_built_and_no_plan_without_inventing_figures():
    rows = [Run("flat", None, 61.0, "no plan within 60 s"), Run("hierarchical", None, 0.0,
            "not built"), Run("fd-opt", 47, 1.6, "plan"), Run("lama", 53, 0.7, "plan")]
    result = {"time_limit_s": 60.0, "fast_downward": True, "instances": [
        {"instance": "household-x", "family": "household", "size": {}, "optimal": 47,
         "runs": [vars(r) for r in rows]}]}
    [_, _, line, *_] = report(result).splitlines()
    assert "no plan within 60 s" in line and "not built" in line
    assert "1.13" in line  # LAMA's length over the optimum
    assert line.split()[-2] == "-"  # no flat plan: no ratio


def test_the_quick_suite_is_small_and_the_full_one_reaches_long_plans():
    quick, full = suite(quick=True), suite()
    assert len(quick) <= 4 and all(i.size.get("things", i.size.get("balls", 0)) <= 4
                                   for i in quick)
    assert any(i.size.get("things", 0) >= 16 for i in full)
    assert any(i.size.get("balls", 0) >= 20 for i in full)


def test_each_thing_out_of_place_belongs_where_the_task_puts_it(tmp_path):
    for instance in (household(6, 4, seed=2), gripper(3)):
        world = load_world(instance.write(tmp_path))
        assert {(str(b.thing), str(b.place)) for b in world.facts.query(Belongs).all()} \
            == set(instance.goals)


def test_the_gripper_optimum_of_an_odd_number_of_balls_is_found_by_the_flat_planner(tmp_path):
    instance = gripper(3)
    run = flat(instance, instance.write(tmp_path), 60.0)
    assert run.length == instance.optimal


def test_a_cluttered_home_is_the_same_task_with_things_nobody_mentions(tmp_path):
    plain, cluttered_home = cluttered(0), cluttered(40)
    assert cluttered_home.task == plain.task and cluttered_home.goals == plain.goals
    world = load_world(cluttered_home.write(tmp_path))
    assert len([t for t, kind in world.things.items() if kind == "object"]) == 42
    runs = [flat(i, i.write(tmp_path / i.name), 60.0) for i in (plain, cluttered_home)]
    assert runs[0].length is not None and runs[0].length == runs[1].length


def test_a_thing_lying_on_another_is_lifted_off_and_put_where_it_belongs_first(tmp_path):
    plain, stacked = household(3, 2), household(3, 2, stacked=1)
    [(top, place)] = [goal for goal in stacked.goals if goal not in plain.goals]
    world = load_world(stacked.write(tmp_path))
    below = world.whereabouts(top)
    assert below is not None and below[1] in {thing for thing, _ in plain.goals}
    assert world.whereabouts(below[1])[1] == place  # it belongs on what it lies over
    runs = [flat(i, i.write(tmp_path / i.name), 60.0) for i in (plain, stacked)]
    assert runs[0].length is not None and runs[1].length == runs[0].length + 2


def test_stacks_only_add_things_to_the_same_home():
    for seed in (1, 3):
        plain, stacked = household(8, 8, seed=seed), household(8, 8, seed=seed, stacked=3)
        assert stacked.world.startswith(plain.world)
        assert stacked.goals[:8] == plain.goals and len(stacked.goals) == 11


def test_the_full_suite_has_the_papers_47_step_home():
    [home] = [i for i in suite() if i.optimal == 47 and i.family == "household"]
    assert (home.size["rooms"], home.size["things"], home.size["hands"]) == (8, 8, 1)
    assert home not in suite(quick=True)


@pytest.mark.slow
def test_fast_downward_proves_the_47_step_homes_optimum(tmp_path):
    pytest.importorskip("up_fast_downward")
    from kejia.workbench.bench.planning import fast_downward
    from kejia.workbench.pddl import export_task

    [home] = [i for i in suite() if i.optimal == 47 and i.family == "household"]
    domain, problem = export_task(home.write(tmp_path), home.task).write(tmp_path / "pddl")
    assert fast_downward("fd-opt", domain, problem, 600.0).length == 47


def test_the_table_shows_the_hierarchical_plans_bound():
    rows = [Run("flat", None, 61.0, "no plan within 60 s"),
            Run("hierarchical", 49, 0.8, "plan", 29), Run("fd-opt", 47, 1.6, "plan"),
            Run("lama", 53, 0.7, "plan")]
    result = {"time_limit_s": 60.0, "fast_downward": True, "instances": [
        {"instance": "household-x", "family": "household", "size": {}, "optimal": 47,
         "runs": [vars(r) for r in rows]}]}
    [header, _, line, *_] = report(result).splitlines()
    assert header.split()[4] == "bound"
    assert line[header.index("bound"):].split()[0] == "29"


def test_a_planner_that_ignores_the_limit_is_killed_at_it_and_its_cpu_counted(tmp_path,
                                                                             monkeypatch):
    import time

    from kejia.workbench.bench import planning

    def spin(*_arguments, **_options):  # a grounding that never looks at the clock
        while True:
            pass

    monkeypatch.setattr(planning, "flat", spin)
    instance = gripper(2)
    start = time.monotonic()
    run = planning.bounded_run(instance, instance.write(tmp_path), 0.5)
    assert time.monotonic() - start < 3.0  # the limit, the worker's grace, a fork
    assert run.length is None and run.status == "killed at 0.5 s"
    assert run.cpu_s > 0.2  # the worker's CPU time, though it never answered


def test_a_planner_in_its_worker_gives_its_plan_and_the_workers_cpu_time(tmp_path):
    from kejia.workbench.bench.planning import bounded_run

    instance = gripper(2)
    run = bounded_run(instance, instance.write(tmp_path), 60.0)
    assert run.length == instance.optimal and run.status == "plan" and run.cpu_s > 0
