"""PDDL in: `kejia plan --pddl` plans STRIPS problems with the incremental ASP planner."""

from __future__ import annotations

import pytest

pytest.importorskip("unified_planning")

GRIPPER = """(define (domain gripper-typed)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types room ball gripper)
  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room) (free ?g - gripper)
               (carry ?o - ball ?g - gripper))
  (:action move
    :parameters (?from ?to - room)
    :precondition (and (at-robby ?from) (not (= ?from ?to)))
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick
    :parameters (?obj - ball ?room - room ?gripper - gripper)
    :precondition (and (at ?obj ?room) (at-robby ?room) (free ?gripper))
    :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))
  (:action drop
    :parameters (?obj - ball ?room - room ?gripper - gripper)
    :precondition (and (carry ?obj ?gripper) (at-robby ?room) (not (free ?gripper)))
    :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))
"""

PROBLEM = """(define (problem gripper-4)
  (:domain gripper-typed)
  (:objects rooma roomb - room ball1 ball2 ball3 ball4 - ball left right - gripper)
  (:init (at-robby rooma) (free left) (free right)
         (at ball1 rooma) (at ball2 rooma) (at ball3 rooma) (at ball4 rooma))
  (:goal (and (at ball1 roomb) (at ball2 roomb) (at ball3 roomb) (at ball4 roomb))))
"""


@pytest.fixture()
def gripper_files(tmp_path):
    (tmp_path / "domain.pddl").write_text(GRIPPER, encoding="utf-8")
    (tmp_path / "problem.pddl").write_text(PROBLEM, encoding="utf-8")
    return tmp_path / "domain.pddl", tmp_path / "problem.pddl"


def test_gripper_with_four_balls_takes_the_optimal_eleven_steps_in_ipc_format(cli, gripper_files,
                                                                              tmp_path):
    domain, problem = gripper_files
    done = cli("plan", "--pddl", str(domain), str(problem), "--plan-out", str(tmp_path / "p"))
    assert done.returncode == 0, done.stderr
    lines = (tmp_path / "p").read_text().splitlines()
    assert lines[-1] == "; cost = 11"
    steps = lines[:-1]
    assert len(steps) == 11 and sum(s.startswith("(move ") for s in steps) == 3
    assert steps[0].startswith("(pick ball")
    assert steps[0].endswith((" rooma left)", " rooma right)"))


def test_a_goal_out_of_reach_within_the_horizon_is_no_plan(cli, gripper_files):
    domain, problem = gripper_files
    done = cli("plan", "--pddl", str(domain), str(problem), "--max-steps", "10")
    assert done.returncode == 1
    assert "no plan within 10 steps" in done.stdout


def test_a_file_that_is_not_pddl_is_bad_input(cli, gripper_files, tmp_path):
    domain, _ = gripper_files
    (tmp_path / "bad.pddl").write_text("(define (problem x", encoding="utf-8")
    done = cli("plan", "--pddl", str(domain), str(tmp_path / "bad.pddl"))
    assert done.returncode == 2 and "not readable as PDDL" in done.stderr


def test_the_export_of_a_household_read_back_plans_as_long_as_the_task(tmp_path):
    from kejia.planner.pddl_import import PddlPlanner, read
    from kejia.workbench.bench.families import household
    from kejia.workbench.bench.planning import flat
    from kejia.workbench.pddl import export_task

    instance = household(3, 2)
    world = instance.write(tmp_path)
    domain, problem = export_task(world, instance.task).write(tmp_path / "pddl")
    plan = PddlPlanner(read(domain, problem), 30, 60.0).plan()
    assert len(plan.steps) == flat(instance, world, 60.0).length == 9


def test_a_stacked_homes_export_read_back_lifts_the_top_thing_off_first(tmp_path):
    from kejia.planner.pddl_import import PddlPlanner, read
    from kejia.workbench.bench.families import household
    from kejia.workbench.bench.planning import flat
    from kejia.workbench.pddl import export_task

    instance = household(3, 2, stacked=1)
    world = instance.write(tmp_path)
    domain, problem = export_task(world, instance.task).write(tmp_path / "pddl")
    plan = PddlPlanner(read(domain, problem), 30, 60.0).plan()
    actions = [step.action for step in plan.steps]
    lift = next(i for i, a in enumerate(actions) if a.startswith("pick_up_off(magazine1,"))
    below = actions[lift].split(",")[1]
    assert lift < next(i for i, a in enumerate(actions) if a.startswith(f"pick_up_on({below},"))
    assert len(actions) == flat(instance, world, 60.0).length


def test_hierarchical_planning_of_pddl_without_macros_is_refused_not_done_flat(cli,
                                                                              gripper_files):
    domain, problem = gripper_files
    done = cli("plan", "--pddl", str(domain), str(problem), "--planner", "hierarchical")
    assert done.returncode == 2 and "needs --macros FILE" in done.stderr
    assert "kejia macros learn --pddl" in done.stderr


def test_a_grounding_longer_than_the_time_limit_is_stopped_at_it(cli, tmp_path):
    """Issue 14, point 1: the limit holds from request to answer, grounding included.

    Every pair of 24 objects in four places: 330,000 actions, whose grounding clingo
    cannot interrupt (over 15 s before the request ran in a worker killed at the limit).
    """
    import json
    import time

    objects = " ".join(f"o{i}" for i in range(24))
    (tmp_path / "d.pddl").write_text(
        "(define (domain heavy) (:requirements :strips :typing) (:types obj)\n"
        " (:predicates (p ?x - obj) (q ?x - obj))\n"
        " (:action a :parameters (?x1 ?x2 ?x3 ?x4 - obj)\n"
        "  :precondition (and (p ?x1) (p ?x2) (p ?x3) (p ?x4))\n"
        "  :effect (and (q ?x1) (not (p ?x4)))))\n", encoding="utf-8")
    (tmp_path / "p.pddl").write_text(
        f"(define (problem h) (:domain heavy) (:objects {objects} - obj)\n"
        f" (:init {' '.join(f'(p o{i})' for i in range(24))})\n"
        f" (:goal (and {' '.join(f'(q o{i})' for i in range(24))})))\n", encoding="utf-8")
    start = time.monotonic()
    done = cli("plan", "--pddl", str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl"),
               "--time-limit", "1", "--json")
    assert time.monotonic() - start < 3  # the limit, the worker's grace, reading the files
    assert done.returncode == 1
    assert json.loads(done.stdout)["reason"] == "no answer within 1 s"
