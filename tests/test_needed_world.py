"""A request's Controls see only the objects a plan of it can need (incremental.needed_world).

Decided before the first Control of the planner: an object neither the goal nor a taught
rule names, of no sort they or the substrate read, lying where it is on furniture, is
left out of the world the Controls read; the plan's states still show it where it was.
"""

from __future__ import annotations

from kejia.kb.world import load_world
from kejia.planner.incremental import needed_world
from kejia.planner.outcomes import Plan
from kejia.planner.substrate import default_substrate
from kejia.transform.engine import Transformer
from kejia.transform.ruleset import load_rules
from kejia.workbench.bench.families import cluttered
from kejia.workbench.dialogue.request import plan_request
from kejia.workbench.world_words import rules_for

GOAL = ["relevant(X) :- cup1(X).", "relevant(Z) :- book2(Z).",
        "goal(t) :- holds(on(X,Y),t), holds(on(Z,U),t), cup1(X), table1(Y), book2(Z), "
        "shelf2(U)."]


def _world(tmp_path, extra: str = "", unrelated: int = 12):
    instance = cluttered(unrelated)
    path = instance.write(tmp_path)
    path.write_text(path.read_text(encoding="utf-8") + extra, encoding="utf-8")
    return load_world(path)


def test_unrelated_things_are_left_out_and_stay_where_they_were(tmp_path):
    world = _world(tmp_path)
    needed, staying = needed_world(world, GOAL, default_substrate())
    text = needed.asp()
    assert "thing3" not in text and "thing3" not in needed.things
    assert "cup1" in text and "book2" in text and "holds(at(agent," in text
    # the furniture in turn: table1, shelf1, table2, shelf2, …; thing3 on the fourth
    assert "holds(on(thing3,shelf2))" in staying
    assert len(staying) == 12


def test_what_lies_on_a_thing_or_is_in_a_hand_or_on_a_board_end_is_kept(tmp_path):
    world = _world(tmp_path, "  - {id: lid1, sort: lid, on: thing5}\n"
                             "  - {id: tray1, sort: tray, on: table1, container: true}\n")
    needed, staying = needed_world(world, GOAL, default_substrate())
    text = needed.asp()
    # thing5 carries lid1 (an object on an object): both kept; a tray can carry things
    assert "lid1" in text and "thing5" in text and "tray1" in text
    assert "thing4" not in text and not any("thing5" in s for s in staying)


def test_a_sort_the_goal_names_or_a_task_that_looks_keeps_every_thing(tmp_path):
    world = _world(tmp_path)
    every_cup = [*GOAL, "relevant(X) :- cup(X)."]
    needed, _ = needed_world(world, every_cup, default_substrate())
    cups = [t for p, t in world.unary if p == "cup" and t.startswith("thing")]
    assert cups and all(cup in needed.asp() for cup in cups)
    looking = [*GOAL, "goal(t) :- holds(seen(X),t), cup1(X)."]
    assert needed_world(world, looking, default_substrate()) == (world, ())
    everything = [*GOAL, "everything."]
    assert needed_world(world, everything, default_substrate()) == (world, ())


def test_a_cluttered_plan_is_the_plan_of_the_home_without_them_with_them_in_its_states(
        tmp_path):
    plans = []
    for unrelated in (0, 250):
        instance = cluttered(unrelated)
        world = load_world(instance.write(tmp_path))
        transformer = Transformer(rules_for(load_rules([]), world))
        plans.append(plan_request(transformer, world, instance.task, max_steps=20,
                                  strategy="flat"))
    plain, cluttered_plan = plans
    assert isinstance(plain, Plan) and isinstance(cluttered_plan, Plan)
    assert [s.action for s in plain.steps] == [s.action for s in cluttered_plan.steps]
    for state in (cluttered_plan.initial_state, *(s.state for s in cluttered_plan.steps)):
        assert sum(f.startswith("holds(on(thing") for f in state) == 250


def test_the_referents_control_of_a_large_world_reads_only_what_a_description_can_fit(
        tmp_path, monkeypatch):
    import kejia.workbench.dialogue.referents as referents

    seen = []
    real = referents.initial_model
    monkeypatch.setattr(referents, "initial_model",
                        lambda world, *rest, **named: seen.append(world.asp())
                        or real(world, *rest, **named))
    instance = cluttered(600)  # more than a kept time 0 takes: a Control of its own
    world = load_world(instance.write(tmp_path))
    transformer = Transformer(rules_for(load_rules([]), world))
    found = plan_request(transformer, world, "Bring me a cup.", max_steps=12, strategy="flat")
    cups = sorted(t for p, t in world.unary if p == "cup")
    assert isinstance(found, Plan) and seen
    # "a cup" fits every cup: all kept; the books, cans and bottles are not read
    assert all(f"cup({cup})" in seen[0] for cup in cups)
    books = [t for p, t in world.unary if p == "book" and t.startswith("thing")]
    assert books and not any(f"({book})" in seen[0] for book in books)


def test_the_needed_world_is_the_world_without_those_things_and_reads_only_named_sorts(
        tmp_path):
    world = _world(tmp_path)
    needed, _ = needed_world(world, GOAL, default_substrate())
    left = {f"thing{i}" for i in range(1, 13)}
    assert needed.asp() == world.without_things(left).asp()
    assert needed.has("cup", "cup1") and not needed.has("cup", "thing4")
    # a sort no program names is not read: the things' ids but the goal's are left out
    text = needed.asp_for({"cup1", "book2"})
    assert "cup1(cup1)." in text and "table1(table1)." not in text
