"""Planning in process stays fast and the plans stay what they were.

The planner grounds several steps a call (each guarded by ``kejia_active(t)``) and
checks feasibility in its own program; a relocated world re-sorts only what moved. Each
shortcut must give what the slow way gives: the shortest plan, the same infeasibility,
the same ASP text of the world.
"""

from __future__ import annotations

from pathlib import Path

import clingo
import pytest

from kejia.kb.world import load_world
from kejia.planner import feasibility, incremental, solving
from kejia.planner.compose import only_needed
from kejia.planner.outcomes import Infeasible, Plan
from kejia.workbench.dialogue import referents
from kejia.workbench.dialogue.request import plan_request

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def clorm_text(world) -> str:
    """The world's ASP text as clorm renders it, sorted, each fact once (what World.asp() is).

    The world keeps its sorts as pairs (no clorm class per word); here each becomes a
    clorm fact of its own class, as the facts were before.
    """
    from clorm import FactBase, simple_predicate

    classes = {name: simple_predicate(name, 1) for name, _ in world.unary}
    facts = FactBase([*world.facts, *(classes[name](clingo.Function(thing))
                                      for name, thing in world.unary)])
    lines = dict.fromkeys(facts.asp_str(sorted=True).splitlines(keepends=True))
    return "".join(lines) + "".join(f"{f}\n" for f in world.extra)


def test_a_relocated_world_is_the_world_with_the_thing_moved():
    world = load_world(EXAMPLES / "gpsr_arena")
    assert world.asp() == clorm_text(world)
    moved = world.relocated("coke", "bookcase").relocated("coke", "kitchen")
    assert moved.asp() == clorm_text(moved)
    assert moved.whereabouts("coke") == ("at", "kitchen")
    assert "holds(at(coke,kitchen),0)." in moved.asp().splitlines()
    assert not [line for line in moved.asp().splitlines() if line.startswith("holds(on(coke,")]
    assert world.whereabouts("coke") != ("at", "kitchen")  # the world itself is unchanged


@pytest.mark.parametrize("folder", sorted(p.parent.name for p in EXAMPLES.glob("*/world.yaml")))
def test_a_world_text_is_clorms_sorted_text_fact_for_fact(folder):
    # World.asp() renders every fact in one call into clingo; the text is clorm's.
    world = load_world(EXAMPLES / folder)
    assert world.asp() == clorm_text(world)


def test_a_large_world_asks_each_question_of_a_control_of_its_own(transformer, monkeypatch):
    # Every pair of things at time 0 grows with the square of the things: a world of more
    # than NOW_MAX_THINGS keeps none, and its questions are answered the same.
    world = load_world(EXAMPLES / "gpsr_arena")
    task = "Bring me the coke from the kitchen."
    kept = [plan_request(transformer, world, task, max_steps=8) for _ in range(3)]
    monkeypatch.setattr(solving, "NOW_MAX_THINGS", 10)
    assert solving.now_of(world) is None and solving.now_of(world) is None
    alone = plan_request(transformer, world, task, max_steps=8)
    assert isinstance(alone, Plan) and all(isinstance(k, Plan) for k in kept)
    assert [s.action for s in alone.steps] == [s.action for s in kept[-1].steps]


@pytest.mark.parametrize("steps", [1, 4])
def test_a_plan_longer_than_a_grounding_is_still_the_shortest(transformer, monkeypatch, steps):
    # Two beers in one trip is six steps: more than one call's worth of steps.
    monkeypatch.setattr(incremental, "STEPS_PER_GROUND", steps)
    world = load_world(EXAMPLES / "two_beers")
    plan = plan_request(transformer, world, "Bring me two beers.", max_steps=12)
    assert isinstance(plan, Plan), plan
    actions = [s.action for s in plan.steps]
    assert len(actions) == 6  # one trip: there, both beers, back, both handed over
    assert actions[0] == "goto(table1)"
    assert sorted(actions[1:3]) == ["pick_up(beer1)", "pick_up(beer2)"]
    assert sorted(actions[4:]) == ["hand_over(beer1,user)", "hand_over(beer2,user)"]


def test_no_plan_within_the_steps_when_the_steps_run_out(transformer, monkeypatch):
    monkeypatch.setattr(incremental, "STEPS_PER_GROUND", 4)
    world = load_world(EXAMPLES / "two_beers")
    outcome = plan_request(transformer, world, "Bring me two beers.", max_steps=5)
    assert not isinstance(outcome, Plan)
    assert "no plan within 5 steps" in outcome.reason


def test_an_impossible_task_is_explained_as_the_check_on_its_own_does(transformer):
    world = load_world(EXAMPLES / "general_service")
    task = "Give Jim the fridge."
    outcome = plan_request(transformer, world, task, max_steps=10)
    assert isinstance(outcome, Infeasible), outcome
    assert "the fridge is large" in outcome.reason
    alone = feasibility.check(world, [], transformer.translate(task))
    assert alone is not None and outcome.reason == alone.reason


# Descriptions of now in the arena: a thing where it is, a category in a room, things on
# furniture counted, a thing the bed does not hold (none fits).
DESCRIBED = ["Bring me the coke from the counter.", "Find the food in the kitchen.",
             "Bring me the crackers from the bookcase.",
             "Tell me how many snacks there are on the cupboard.",
             "Bring me the coke from the bed."]


@pytest.mark.parametrize("command", DESCRIBED)
def test_a_world_asked_again_answers_from_its_kept_time_0_as_a_control_of_its_own(
        transformer, command):
    # The second question of a world is answered by its kept grounding (solving.Now),
    # which must find what a Control of its own finds (only the pairs the query names).
    world = load_world(EXAMPLES / "gpsr_arena")
    drs = next(d for d in transformer.drs(command) if d.mood == "command")
    rules, names = transformer.rules, list(drs.referents)
    for places_too in (True, False):
        alone = referents.candidates(rules, drs, world, names, places_too)  # maybe the first
        kept = referents.candidates(rules, drs, world, names, places_too)
        assert solving.now_of(world) is not None  # asked before: kept
        assert {k: v for k, v in kept.items() if v} == {k: v for k, v in alone.items() if v}
        interpretation = referents.Interpretation(drs, referents.Unit(drs.shape, "positive"),
                                                  rules.lexicon, rules.compiled)
        own = {}
        for name in names:
            query = referents._query(rules, drs, interpretation, name, name, places_too)
            if query is not None:
                own.update(referents._solve(world, only_needed([query])))
        assert {k: v for k, v in kept.items() if v} == {k: v for k, v in own.items() if v}
    assert command.endswith("from the bed.") or any(
        len(v) for v in referents.candidates(rules, drs, world, names, True).values())
