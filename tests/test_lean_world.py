"""A hierarchical request's later Controls read the world without the things no plan moves.

incremental.lean_world leaves out the facts of unmoved things that no other fact names,
and the plan's states show them where they were (as the flat planner's do).
"""

from __future__ import annotations

from kejia.kb.world import load_world
from kejia.planner.outcomes import Plan
from kejia.transform.engine import Transformer
from kejia.transform.ruleset import load_rules
from kejia.workbench.bench.families import cluttered
from kejia.workbench.dialogue.request import plan_request
from kejia.workbench.world_words import rules_for


def _plan(instance, tmp_path, strategy):
    world = load_world(instance.write(tmp_path))
    transformer = Transformer(rules_for(load_rules([]), world))
    return plan_request(transformer, world, instance.task, max_steps=40, strategy=strategy)


def test_a_cluttered_home_plans_hierarchically_with_every_thing_in_its_states(tmp_path):
    instance = cluttered(10)
    flat = _plan(instance, tmp_path / "f", "flat")
    found = _plan(instance, tmp_path / "h", "hierarchical")
    assert isinstance(flat, Plan) and isinstance(found, Plan)
    assert found.method == "hierarchical" and len(found.steps) == len(flat.steps)
    # the unrelated things stay where they were, in the first and the last state
    for state in (found.initial_state, found.steps[-1].state):
        assert any(s.startswith("holds(on(thing3,") for s in state)
    assert set(found.steps[-1].state) == set(flat.steps[-1].state)
    assert set(found.initial_state) == set(flat.initial_state)


def test_lean_world_leaves_out_only_unmoved_things_nothing_else_names(tmp_path):
    from kejia.planner.compose import compose
    from kejia.planner.incremental import IncrementalPlanner, lean_world
    from kejia.planner.substrate import default_substrate

    instance = cluttered(10)
    world = load_world(instance.write(tmp_path))
    planner = IncrementalPlanner(world, compose([], default_substrate()), 5)
    planner.solver.ground([("base", [])])
    lean, staying = lean_world(world, planner.solver, default_substrate())
    text = lean.asp()
    assert "thing3" not in text and any(s.startswith("holds(on(thing3,") for s in staying)
    # with no goal every thing is unmoved: all left out, the furniture they stood on kept
    assert "table1" in text and "shelf2" in text and "holds(at(agent," in text
    assert not any(thing in text for thing, _ in instance.goals)


def test_a_task_planned_flat_does_not_make_the_lean_world(tmp_path, monkeypatch):
    import kejia.workbench.dialogue.request as request

    made = []
    monkeypatch.setattr(request, "lean_world",
                        lambda *arguments: made.append(1) or (arguments[0], ()))
    instance = cluttered(10)
    assert isinstance(_plan(instance, tmp_path / "a", "auto"), Plan)  # two things: flat
    assert made == []
    found = _plan(instance, tmp_path / "h", "hierarchical")
    assert isinstance(found, Plan) and found.method == "hierarchical" and made == [1]
