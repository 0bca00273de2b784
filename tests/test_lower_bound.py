"""The lower bound on the optimal plan length (delete relaxation, h+, and the gotos).

A bound a user can trust is never above the optimum, and one worth showing says more
than "some steps": every thing out of place needs at least a pick and a put.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from kejia.kb.world import load_world
from kejia.planner.lower_bound import lower_bound
from kejia.planner.outcomes import Plan
from kejia.planner.solving import Limits
from kejia.transform.engine import Transformer
from kejia.workbench.bench.families import TIDY, Instance, gripper, household
from kejia.workbench.dialogue.request import Understood, plan_request, understand
from kejia.workbench.world_words import rules_for

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def bound_and_optimum(rules, instance: Instance, task: str, folder: Path
                      ) -> tuple[int | None, int]:
    """The bound of the task, and the flat planner's (optimal) plan length."""
    world = load_world(instance.write(folder))
    transformer = Transformer(rules_for(rules, world))
    understood = understand(transformer, world, task)
    assert isinstance(understood, Understood)
    plan = plan_request(transformer, world, task, max_steps=20, time_limit=30)
    assert isinstance(plan, Plan), plan
    return lower_bound(understood.world, understood.parts()), len(plan.steps)


@pytest.mark.parametrize("instance", [household(3, 2), household(4, 3, shape="tree"),
                                      gripper(2), gripper(4)], ids=lambda i: i.name)
@pytest.mark.parametrize("said", ["named", "tidy"])
def test_the_bound_is_never_above_the_optimum_and_counts_a_pick_and_a_put(
        rules, instance, said, tmp_path):
    task = instance.task if said == "named" else TIDY
    bound, optimum = bound_and_optimum(rules, instance, task, tmp_path)
    assert bound is not None
    assert 2 * len(instance.goals) <= bound <= optimum


def test_a_task_out_of_reach_even_relaxed_has_no_bound(transformer):
    world = load_world(EXAMPLES / "two_beers")
    understood = understand(transformer, world, "Bring me the fridge.")
    assert lower_bound(understood.world, understood.parts()) is None


def test_no_time_left_gives_no_bound(transformer):
    world = load_world(EXAMPLES / "two_beers")
    understood = understand(transformer, world, "Fetch two beers from the dining room.")
    parts = understood.parts()
    assert lower_bound(understood.world, parts, limits=Limits.within(0.0)) is None
    assert lower_bound(understood.world, parts) == 5  # two picks, two hand-overs, to table1


def test_a_goal_already_true_needs_no_step(rules):
    world = load_world(EXAMPLES / "two_beers")
    transformer = Transformer(rules_for(rules, world))
    understood = understand(transformer, world, "Put beer1 on the table.")
    assert isinstance(understood, Understood)
    assert lower_bound(understood.world, understood.parts()) == 0


def test_a_hierarchical_plan_says_how_close_to_the_optimum_it_is(rules, tmp_path):
    instance = household(4, 4, shape="tree")
    world = load_world(instance.write(tmp_path))
    transformer = Transformer(rules_for(rules, world))
    found = {how: plan_request(transformer, world, TIDY, max_steps=30, time_limit=60,
                               strategy=how) for how in ("flat", "hierarchical")}
    flat, hier = found["flat"], found["hierarchical"]
    assert isinstance(flat, Plan) and isinstance(hier, Plan)
    assert flat.to_json()["lower_bound"] == flat.to_json()["length"]  # shortest, proven
    assert hier.method == "hierarchical" and hier.lower_bound is not None
    assert 2 * len(instance.goals) <= hier.to_json()["lower_bound"] <= len(flat.steps)


def test_the_plan_text_gives_a_hierarchical_plans_bound(cli, tmp_path):
    world = household(4, 4, shape="tree").write(tmp_path)
    done = cli("plan", "--world", str(world), "--planner", "hierarchical", TIDY)
    assert done.returncode == 0, done.stderr
    first = done.stdout.splitlines()[0]
    length, bound = (int(n) for n in re.findall(r"(\d+) steps; at least (\d+)", first)[0])
    assert bound <= length and first.endswith("hierarchical (" + first.split(" (")[-1])


SMALL = [household(2, 2, hands=2, seed=2), household(3, 2, stacked=1, seed=3),
         household(3, 3, hands=2, shape="tree", closed=0.8, seed=2),
         household(4, 2, closed=0.8, seed=1), household(3, 1, stacked=1, closed=0.0),
         gripper(3), gripper(5)]


@pytest.mark.parametrize("instance", SMALL, ids=lambda i: i.name)
def test_the_bound_with_gotos_is_never_above_the_flat_optimum_on_small_worlds(
        rules, instance, tmp_path):
    bound, optimum = bound_and_optimum(rules, instance, instance.task, tmp_path)
    assert bound is not None and bound <= optimum


@pytest.mark.slow  # Fast Downward on four exports: about 6 s
def test_the_bound_is_never_above_fast_downwards_proven_optima_of_the_quick_suite(
        rules, tmp_path):
    pytest.importorskip("up_fast_downward")
    from kejia.workbench.bench.families import suite
    from kejia.workbench.bench.planning import fast_downward
    from kejia.workbench.pddl import export_task

    for instance in suite(quick=True):
        world = instance.write(tmp_path)
        domain, problem = export_task(world, instance.task).write(tmp_path / instance.name)
        optimum = fast_downward("fd-opt", domain, problem, 60.0).length
        assert optimum is not None
        loaded = load_world(world)
        understood = understand(Transformer(rules_for(rules, loaded)), loaded, instance.task)
        bound = lower_bound(understood.world, understood.parts())
        assert bound is not None and bound <= optimum, instance.name


def test_the_bound_counts_a_goto_to_each_place_things_are_or_go_but_the_start(rules,
                                                                              tmp_path):
    instance = household(6, 4, seed=2)
    world = load_world(instance.write(tmp_path))
    starts = {world.whereabouts(thing)[1] for thing, _ in instance.goals}
    spots = (starts | {place for _, place in instance.goals}) - {"room1"}  # robot: room1
    understood = understand(Transformer(rules_for(rules, world)), world, instance.task)
    bound = lower_bound(understood.world, understood.parts())
    assert bound is not None and bound >= 2 * len(instance.goals) + len(spots)


def test_the_bound_of_gripper_counts_its_trips_there_and_back(rules, tmp_path):
    # 8 balls, two hands: 8 picks, 8 puts, 4 trips to room b and 3 back: the optimum
    instance = gripper(8)
    world = load_world(instance.write(tmp_path))
    understood = understand(Transformer(rules_for(rules, world)), world, instance.task)
    assert lower_bound(understood.world, understood.parts()) == 8 + 8 + 4 + 3


def test_the_gotos_counted_are_weight_constraints_not_a_count_per_value(rules, tmp_path,
                                                                         monkeypatch):
    # The 47-step stacked home: 45 with the gotos counted both ways (its h+ alone is 33).
    # Counting arrivals and stays as an assigned #count made an aggregate per spot and
    # possible value (7,665 rules after preprocessing, 58 ms of a 0.8 s plan); as a
    # weight constraint per needed stay, under 5,000.
    import kejia.planner.lower_bound as bound_module

    sizes: list[int] = []
    solve = bound_module.Solver.solve

    def counted(self, *arguments, **keywords):  # type: ignore[no-untyped-def]
        found = solve(self, *arguments, **keywords)
        sizes.append(int(self.control.statistics["problem"]["lp"]["rules"]))
        return found

    monkeypatch.setattr(bound_module.Solver, "solve", counted)
    instance = household(8, 8, closed=0.7, seed=1, stacked=6)
    world = load_world(instance.write(tmp_path))
    understood = understand(Transformer(rules_for(rules, world)), world, instance.task)
    assert isinstance(understood, Understood)
    sizes.clear()
    assert lower_bound(understood.world, understood.parts()) == 45
    assert len(sizes) == 1 and sizes[0] < 5000, sizes  # the first level, proven at once
