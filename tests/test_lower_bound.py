"""The lower bound on the optimal plan length (delete relaxation, h+).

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
    assert lower_bound(understood.world, parts) == 4  # two picks, two hand-overs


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
