"""Hierarchical planning with macros: valid in the flat model, near the shortest, taught.

Every plan here is checked again in the flat model with everything taught (the plan as
occurs facts); lengths are compared with the flat planner's optimum, planned in the same
test on instances small enough for it.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from kejia.kb.world import load_world
from kejia.planner.hier_check import check
from kejia.planner.hierarchical import HierarchicalPlanner, MacroStep
from kejia.planner.macros import default_macros
from kejia.planner.outcomes import Plan
from kejia.planner.solving import Limits
from kejia.planner.substrate import default_substrate
from kejia.transform.engine import Transformer
from kejia.transform.ruleset import load_rules
from kejia.workbench.bench.families import Instance, gripper, household
from kejia.workbench.dialogue.request import Understood, plan_request, understand
from kejia.workbench.world_words import rules_for

BALANCE = Path(__file__).resolve().parent.parent / "examples" / "balance" / "world.yaml"
FALLING = ("An object will fall if it is on the sticking-out end of a board and there is "
           "nothing on the other end of the board.")


def _plans(instance: Instance, folder: Path) -> tuple[Plan, Plan, Understood]:
    world = load_world(instance.write(folder))
    transformer = Transformer(rules_for(load_rules([]), world))
    found = {how: plan_request(transformer, world, instance.task, max_steps=40,
                               time_limit=60, strategy=how) for how in ("flat", "hierarchical")}
    flat, hier = found["flat"], found["hierarchical"]
    assert isinstance(flat, Plan) and isinstance(hier, Plan), found
    understood = understand(transformer, world, instance.task)
    assert isinstance(understood, Understood)
    return flat, hier, understood


@pytest.mark.parametrize("instance", [household(4, 3, shape="tree"), household(3, 2),
                                      gripper(4)], ids=lambda i: i.name)
def test_a_hierarchical_plan_is_valid_and_near_the_flat_optimum(tmp_path, instance):
    flat, hier, understood = _plans(instance, tmp_path)
    assert hier.method == "hierarchical" and flat.method == "flat"
    assert len(hier.steps) <= 1.05 * len(flat.steps)
    substrate = default_substrate()
    again = check(understood.world, understood.parts(substrate), substrate,
                  [s.action for s in hier.steps], Limits.within(30))
    assert again is not None  # valid, and the goal holds at its end
    for thing, place in instance.goals:
        assert f"holds(on({thing},{place}))" in hier.final_state


def _two_handed_balance(tmp_path: Path) -> Path:
    path = tmp_path / "world.yaml"
    path.write_text(BALANCE.read_text(encoding="utf-8").replace("hands: 1", "hands: 2"),
                    encoding="utf-8")
    return path


def test_a_taught_norm_forces_a_macro_to_be_refined_with_primitives(tmp_path, transformer):
    """Carrying both cans in one trip, green first, would drop the red can midway.

    The macro-level state after the trip breaks no norm, its substitution does: so the
    trip is planned again with primitives (the red can first), with everything taught.
    """
    world = load_world(_two_handed_balance(tmp_path))
    task = "Put the green can on the table and put the red can on the table."
    understood = understand(transformer, world, task, teach=[FALLING, "Nothing may fall."])
    assert isinstance(understood, Understood)
    substrate = default_substrate()
    macros = default_macros(substrate)
    assert macros is not None
    planner = HierarchicalPlanner(understood.world, understood.parts(substrate),
                                  understood.translations, macros, substrate,
                                  Limits.within(30))
    method = macros.task("carry_two").methods[0]  # type: ignore[union-attr]
    assert method.subtasks[1] == "pick_up(O1)"  # the green can first
    values = {"O1": "green_can", "P1": "table1", "O2": "red_can", "P2": "table1",
              "X1": "end2", "X2": "end1", "A": "table1", "N": "2",
              **{v: "table1" for v in ("S1", "S2", "Q1", "Q2")}}
    step = MacroStep("carry_two(green_can,table1,red_can,table1)", method, values, "table1")
    substituted = planner.substitute([step])
    assert substituted[0] == "pick_up(green_can)"  # gotos to where it stands dropped
    assert check(understood.world, understood.parts(substrate), substrate, substituted,
                 Limits.within(30)) is None  # the red can would fall
    refined = planner.refine([step])
    assert refined is not None
    actions = [s.action for s in refined.steps]
    assert actions[0] == "pick_up(red_can)" and len(actions) == 4
    assert not any("falling" in f for s in refined.steps for f in s.state)


def test_the_balance_board_keeps_the_papers_plan_hierarchical_or_not(transformer):
    world = load_world(BALANCE)
    paper = ["pick_up(red_can)", "put_on(red_can,table1)", "pick_up(green_can)",
             "put_on(green_can,table1)"]
    for how in ("flat", "hierarchical", "auto"):
        plan = plan_request(transformer, world, "Put the green can on the table.",
                            teach=[FALLING, "Nothing may fall."], strategy=how)
        assert isinstance(plan, Plan)
        assert [s.action for s in plan.steps] == paper, how


def test_auto_plans_the_balance_board_flat(cli):
    done = cli("plan", "--world", str(BALANCE), "--json", "Put the green can on the table.")
    assert done.returncode == 0
    assert json.loads(done.stdout)["method"] == "flat"


def test_the_planner_is_chosen_on_the_command_line(cli, tmp_path):
    instance = household(4, 3, shape="tree")
    world = str(instance.write(tmp_path))
    for how in ("flat", "hierarchical"):
        done = cli("plan", "--world", world, "--planner", how, "--json", instance.task)
        assert done.returncode == 0, done.stderr
        data = json.loads(done.stdout)
        assert data["method"] == how and data["length"] == 13
    bad = cli("plan", "--world", world, "--planner", "greedy", instance.task)
    assert bad.returncode == 2 and "greedy" in bad.stderr


def test_the_check_refuses_an_action_the_substrate_does_not_offer(tmp_path):
    # put_in needs a container; a shelf is a surface. A macro that stowed a thing in a
    # shelf once passed the check (the plan is given as facts, so nothing chose it) and
    # made tidying plans longer; the check is also what every hierarchical plan relies on.
    instance = household(3, 2, closed=0.0)
    world = load_world(instance.write(tmp_path))
    transformer = Transformer(rules_for(load_rules([]), world))
    understood = understand(transformer, world, instance.task)
    assert isinstance(understood, Understood)
    substrate = default_substrate()
    parts = understood.parts(substrate)
    thing, place = instance.goals[0]
    start = next(line for line in instance.world.splitlines() if f"id: {thing}," in line)
    spot = start.split("on: ")[1].split(",")[0]
    valid = [f"goto({spot})", f"pick_up({thing})", f"goto({place})", f"put_on({thing},{place})"]
    invalid = [*valid[:3], f"put_in({thing},{place})"]
    no_goal = replace(parts, check=[])
    assert check(understood.world, no_goal, substrate, valid, Limits.within(30)) is not None
    assert check(understood.world, no_goal, substrate, invalid, Limits.within(30)) is None


def test_a_macro_is_offered_once_whatever_the_robots_spot():
    # the robot's spot A is read by `where` only for what the macro deletes: the rule
    # that offers the macro reads it as `_`, so one instance is grounded for any spot
    # (not one per spot the robot could stand at: for the 47-step home, 0.19 to 0.12 s)
    from kejia.planner.hier_compile import _anonymous, compile_macros, projected

    macros = default_macros(default_substrate())
    assert macros is not None
    compiled = compile_macros(macros, default_substrate())
    offers = [line for line in compiled.step.splitlines() if line.startswith("kejia_app(")]
    hidden = {h for task in macros.tasks for m in task.methods for h in projected(m)}
    assert offers and hidden == {"A"}
    assert all("holds(at(agent,_),t-1)" in line and "agent,A)" not in line
               for line in offers)
    assert _anonymous('p(A,"A",AB)', frozenset({"A"})) == 'p(_,"A",AB)'
