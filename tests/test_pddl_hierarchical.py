"""`kejia plan --pddl … --planner hierarchical --macros FILE`: PDDL planned with learned macros.

The plans are checked by unified-planning's own plan validator (not the workbench's
check), and are compared with the flat planner's optimal plan of the same problem.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

pytest.importorskip("unified_planning")

from test_macro_learning import GRIPPER_PDDL, gripper_problem  # noqa: E402


def valid(domain: Path, problem: Path, plan: Path) -> bool:
    """Whether unified-planning's sequential plan validator accepts the IPC plan."""
    from unified_planning.engines import ValidationResultStatus
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import PlanValidator, get_environment

    get_environment().credits_stream = None
    reader = PDDLReader()
    parsed = reader.parse_problem(str(domain), str(problem))
    found = reader.parse_plan(parsed, str(plan))
    with PlanValidator(problem_kind=parsed.kind, plan_kind=found.kind) as validator:
        return bool(validator.validate(parsed, found).status == ValidationResultStatus.VALID)


@pytest.fixture(scope="module")
def gripper(tmp_path_factory):
    """The gripper domain, problems of 2–6 balls, and macros learned from 2, 4 and 3."""
    from kejia.workbench.cli import main

    folder = tmp_path_factory.mktemp("gripper")
    (folder / "domain.pddl").write_text(GRIPPER_PDDL, encoding="utf-8")
    for balls in (2, 3, 4, 8, 16):
        (folder / f"p{balls}.pddl").write_text(gripper_problem(balls), encoding="utf-8")
    with pytest.raises(SystemExit) as done:
        main(["macros", "learn", "--pddl", str(folder / "domain.pddl"),
              *(str(folder / f"p{b}.pddl") for b in (2, 4, 3)), "-o", str(folder / "m.yaml")])
    assert done.value.code == 0
    return folder


def plan(cli, folder: Path, problem: str, *options: str) -> dict:
    done = cli("plan", "--pddl", str(folder / "domain.pddl"), str(folder / problem), "--json",
               "--plan-out", str(folder / f"{problem}.plan"), *options)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def test_gripper_with_learned_macros_plans_hierarchically_a_valid_plan_near_flat(cli, gripper):
    flat = plan(cli, gripper, "p4.pddl", "--planner", "flat")
    assert flat["method"] == "flat" and valid(gripper / "domain.pddl", gripper / "p4.pddl",
                                              gripper / "p4.pddl.plan")
    found = plan(cli, gripper, "p4.pddl", "--planner", "hierarchical", "--macros",
                 str(gripper / "m.yaml"))
    assert found["method"] == "hierarchical"
    assert valid(gripper / "domain.pddl", gripper / "p4.pddl", gripper / "p4.pddl.plan")
    assert found["length"] <= flat["length"] * 1.05


def test_eight_balls_plan_hierarchically_near_the_optimum_flat_needs_long_for(cli, gripper):
    # the flat planner's plan would be the optimum, 3n - 1 = 23 steps (over 10 s to find)
    found = plan(cli, gripper, "p8.pddl", "--planner", "hierarchical", "--macros",
                 str(gripper / "m.yaml"))
    assert found["method"] == "hierarchical"
    assert valid(gripper / "domain.pddl", gripper / "p8.pddl", gripper / "p8.pddl.plan")
    assert found["length"] <= 23 * 1.05


def test_sixteen_balls_plan_hierarchically_near_the_optimum_within_the_default_limit(cli,
                                                                                   gripper):
    # 47 steps optimal; the macro level once searched thousands of conflicts for a first
    # plan here (the macros alone, then a learned pick-and-move tried before going back)
    found = plan(cli, gripper, "p16.pddl", "--planner", "hierarchical", "--macros",
                 str(gripper / "m.yaml"))
    assert found["method"] == "hierarchical"
    assert valid(gripper / "domain.pddl", gripper / "p16.pddl", gripper / "p16.pddl.plan")
    assert found["length"] <= 47 * 1.05


def test_auto_with_macros_is_hierarchical_and_the_ipc_file_says_its_cost(cli, gripper):
    found = plan(cli, gripper, "p4.pddl", "--macros", str(gripper / "m.yaml"))
    lines = (gripper / "p4.pddl.plan").read_text(encoding="utf-8").splitlines()
    assert found["method"] == "hierarchical" and lines[-1] == f"; cost = {found['length']}"
    assert found["length"] == 11  # the optimum: 3n - 1


def test_a_file_whose_primitives_are_too_few_still_plans_hierarchically(cli, gripper, tmp_path):
    import yaml

    data = yaml.safe_load((gripper / "m.yaml").read_text(encoding="utf-8"))
    assert "move" in data["primitives"]  # learned: the actions the plans took beside macros
    data["primitives"] = ["pick"]  # no move back: the macro level with it alone has no plan
    few = tmp_path / "few.yaml"
    few.write_text(yaml.safe_dump(data), encoding="utf-8")
    found = plan(cli, gripper, "p4.pddl", "--planner", "hierarchical", "--macros", str(few))
    assert found["method"] == "hierarchical" and found["length"] == 11


def test_macros_of_another_domain_are_bad_input(cli, gripper, tmp_path):
    other = tmp_path / "other.yaml"
    other.write_text((gripper / "m.yaml").read_text().replace("substrate: gripper_typed",
                                                              "substrate: household"))
    done = cli("plan", "--pddl", str(gripper / "domain.pddl"), str(gripper / "p4.pddl"),
               "--planner", "hierarchical", "--macros", str(other))
    assert done.returncode == 2 and "not 'gripper_typed'" in done.stderr


def test_a_missing_macro_file_is_bad_input(cli, gripper, tmp_path):
    done = cli("plan", "--pddl", str(gripper / "domain.pddl"), str(gripper / "p4.pddl"),
               "--planner", "hierarchical", "--macros", str(tmp_path / "none.yaml"))
    assert done.returncode == 2 and "no such macro file" in done.stderr


@pytest.mark.slow  # learning on six homes, then three plans: about 6 s
def test_a_household_export_with_macros_of_its_home_plans_valid_and_near_flat(cli, tmp_path):
    """Macros learned on small tasks of one home (its export is one domain), used on a larger."""
    import shutil

    from kejia.workbench.bench.families import household
    from kejia.workbench.pddl import export_task

    problems = []
    for seed in range(10, 16):
        instance = household(3, 2, seed=seed, closed=0.0)
        domain, problem = export_task(instance.write(tmp_path / "w"), instance.task).write(
            tmp_path / f"x{seed}")
        problems.append(shutil.copy(problem, tmp_path / f"p{seed}.pddl"))
    shutil.copy(domain, tmp_path / "domain.pddl")
    learned = cli("macros", "learn", "--pddl", str(tmp_path / "domain.pddl"),
                  *map(str, problems), "-o", str(tmp_path / "m.yaml"), "--min-payoff", "0.05")
    assert learned.returncode in (0, 1), learned.stderr
    instance = household(3, 3, seed=30, closed=0.0)
    _, problem = export_task(instance.write(tmp_path / "w"), instance.task).write(tmp_path / "y")
    shutil.copy(problem, tmp_path / "big.pddl")
    flat = plan(cli, tmp_path, "big.pddl", "--planner", "flat")
    options = ("--macros", str(tmp_path / "m.yaml")) if learned.returncode == 0 else ()
    found = plan(cli, tmp_path, "big.pddl", "--planner", "auto", *options)
    assert valid(tmp_path / "domain.pddl", tmp_path / "big.pddl", tmp_path / "big.pddl.plan")
    assert found["length"] <= flat["length"] * 1.05


def test_macros_learned_on_two_small_household_exports_load_on_a_larger_one(cli, tmp_path):
    """The export's domain names no room nor door: the learned fetch is one for every home."""
    import shutil

    from kejia.planner.macros import load_macros
    from kejia.planner.pddl_hierarchical import PddlView
    from kejia.planner.pddl_import import read
    from kejia.workbench.bench.families import household
    from kejia.workbench.pddl import export_task

    homes = {"s1": household(3, 2, seed=11), "s2": household(4, 2, seed=12, shape="tree"),
             "s3": household(3, 3, seed=13), "big": household(6, 4)}
    for name, instance in homes.items():
        domain, problem = export_task(instance.write(tmp_path / "w"), instance.task).write(
            tmp_path / name)
        shutil.copy(problem, tmp_path / f"{name}.pddl")
    learned = cli("macros", "learn", "--pddl", str(domain), *(str(tmp_path / f"s{i}.pddl")
                                                             for i in (1, 2, 3)),
                  "-o", str(tmp_path / "m.yaml"))
    assert learned.returncode == 0, learned.stderr
    # the fetch: a trip to the thing, the pick-up, a trip to its place, the put — over
    # routes of one door and of two alike
    assert "go_pick_up_on_go_put_on" in learned.stdout
    view = PddlView(read(domain, tmp_path / "big.pddl"), "household", tmp_path / "view")
    macros = load_macros(tmp_path / "m.yaml", view.substrate)
    assert [t.name for t in macros.tasks] == ["go_pick_up_on_go_put_on"]


@pytest.mark.slow  # learning on six small exports, a plan of the world and one of its export
def test_macros_learned_over_small_exports_are_used_on_a_six_room_export_near_the_world(
        cli, tmp_path):
    """A learned fetch plans a larger home's export, as short as the world file's plan + 5 %.

    The macro level's grounding of the learned trip (16 door variables) once took minutes;
    the reference is the world file's own hierarchical plan of the same home and task.
    """
    import shutil

    from kejia.planner.hierarchical import HierarchicalPlanner
    from kejia.planner.macros import load_macros
    from kejia.planner.pddl_hierarchical import PddlView
    from kejia.planner.pddl_import import read
    from kejia.planner.solving import Limits
    from kejia.workbench.bench.families import household
    from kejia.workbench.pddl import export_task

    small = [household(3, 2, seed=seed, closed=0.0) for seed in range(10, 16)]
    for number, instance in enumerate(small):
        domain, problem = export_task(instance.write(tmp_path / "w"), instance.task).write(
            tmp_path / f"x{number}")
        shutil.copy(problem, tmp_path / f"p{number}.pddl")
    shutil.copy(domain, tmp_path / "domain.pddl")
    learned = cli("macros", "learn", "--pddl", str(tmp_path / "domain.pddl"),
                  *(str(tmp_path / f"p{n}.pddl") for n in range(len(small))),
                  "-o", str(tmp_path / "m.yaml"), "--min-payoff", "0.05")
    assert learned.returncode == 0, learned.stderr
    big = household(6, 4)
    world = big.write(tmp_path / "big")
    _, problem = export_task(world, big.task).write(tmp_path / "y")
    shutil.copy(problem, tmp_path / "big.pddl")
    reference = cli("plan", "--world", str(world), big.task, "--planner", "hierarchical",
                    "--json")
    assert reference.returncode == 0, reference.stderr
    found = plan(cli, tmp_path, "big.pddl", "--planner", "hierarchical",
                 "--macros", str(tmp_path / "m.yaml"))
    assert found["method"] == "hierarchical"
    assert valid(tmp_path / "domain.pddl", tmp_path / "big.pddl", tmp_path / "big.pddl.plan")
    assert found["length"] <= json.loads(reference.stdout)["length"] * 1.05
    # and the macro level's plan is made of the learned macros
    view = PddlView(read(tmp_path / "domain.pddl", tmp_path / "big.pddl"), "household",
                    tmp_path / "view")
    macros = load_macros(tmp_path / "m.yaml", view.substrate)
    steps = HierarchicalPlanner(view.world, view.parts, [], macros, view.substrate,
                                Limits.within(30), 120).macro_plan()
    names = {task.name for task in macros.tasks}
    assert steps is not None
    assert sum(step.action.split("(")[0] in names for step in steps) >= 3  # of 4 things
