"""Relevance: the planner acts only on what a request can need, and its plans stay the same.

Each case is planned twice: as the planner does (the actions offered only for the
relevant things) and with every thing relevant (``everything.``), which is the planner
without relevance. The two plans must be the same: relevance never makes a plan longer,
another or impossible, and the states still list every thing.
"""

from __future__ import annotations

import shutil
from dataclasses import replace
from pathlib import Path

import pytest

from kejia.grammar.errors import KejiaError
from kejia.kb.world import World, load_world
from kejia.planner import feasibility
from kejia.planner.compose import compose
from kejia.planner.incremental import IncrementalPlanner
from kejia.planner.outcomes import Plan
from kejia.planner.substrate import Substrate, default_folder, load_substrate
from kejia.transform.engine import Transformer
from kejia.workbench.bench import families
from kejia.workbench.dialogue.request import plan_request
from kejia.workbench.world_words import rules_for

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
ARENA = EXAMPLES / "gpsr_arena"
BOARD_RULES = ("An object will fall if it is on the sticking-out end of a board and there "
               "is nothing on the other end of the board.", "Nothing may fall.")


@pytest.fixture(scope="module")
def everything(tmp_path_factory) -> Substrate:
    """The household substrate with every thing relevant: the planner without relevance."""
    folder = tmp_path_factory.mktemp("substrate") / "household"
    shutil.copytree(default_folder(), folder)
    program = folder / "household.lp"
    program.write_text(program.read_text(encoding="utf-8").replace(
        "#program base.\n", "#program base.\neverything.\n", 1), encoding="utf-8")
    return load_substrate(folder)


def planned(transformer, world: World, task: str, teach: tuple[str, ...] = (),
            substrate: Substrate | None = None) -> Plan:
    """The plan of a task, as a request (in the given substrate)."""
    result = plan_request(transformer, world, task, teach, max_steps=12, substrate=substrate)
    assert isinstance(result, Plan), result
    return result


def same_as_without_relevance(transformer, everything: Substrate, world: World, task: str,
                              teach: tuple[str, ...] = ()) -> list[str]:
    """The plan's actions, checked against the plan without relevance.

    Both are shortest; among equally good plans the solver may take another order
    (the coke before the sprite), so the same actions and the same end are asked.
    """
    plan = planned(transformer, world, task, teach)
    full = planned(transformer, world, task, teach, everything)
    actions = [s.action for s in plan.steps]
    assert sorted(actions) == sorted(s.action for s in full.steps)
    assert plan.final_state == full.final_state
    return actions


def write_world(folder: Path, text: str) -> World:
    (folder / "world.yaml").write_text(text, encoding="utf-8")
    return load_world(folder)


HALL_AND_KITCHEN = """schema: 1
rooms: [hall, kitchen]
doors: [{between: [hall, kitchen]}]
robot: {at: hall, hands: HANDS}
user: {at: hall}
furniture:
  - {id: table1, sort: table, at: kitchen}
  - {id: shelf1, sort: shelf, at: kitchen}
objects:
  - {id: can1, sort: can, on: table1}
  - {id: cup1, sort: cup, on: shelf1}
"""


def test_a_thing_on_top_of_the_one_to_fetch_is_moved_first(transformer, everything, tmp_path):
    world = write_world(tmp_path, HALL_AND_KITCHEN.replace("HANDS", "2")
                        + "  - {id: book1, sort: book, on: can1}\n")
    actions = same_as_without_relevance(transformer, everything, world, "Bring me the can.")
    assert actions.index("pick_up(book1)") < actions.index("pick_up(can1)")
    assert actions[-1] == "hand_over(can1,user)"


def test_a_full_hand_at_the_start_is_emptied_first(transformer, everything, tmp_path):
    # The robot holds a mug the task does not mention, and has one hand. (A world file
    # cannot say so; a state the robot is in can.)
    world = write_world(tmp_path, HALL_AND_KITCHEN.replace("HANDS", "1"))
    held = ("object(mug1).", "mug(mug1).", "small(mug1).", "size(mug1,small).",
            "holds(holding(mug1),0).")
    world = replace(world, extra=world.extra + held, _asp="")
    actions = same_as_without_relevance(transformer, everything, world, "Bring me the can.")
    freed = [a for a in actions if "mug1" in a]
    assert freed and actions.index(freed[0]) < actions.index("pick_up(can1)")


def test_the_balance_board_with_the_falling_rule_moves_the_red_can_first(transformer,
                                                                          everything):
    world = load_world(EXAMPLES / "balance")
    actions = same_as_without_relevance(transformer, everything, world,
                                        "Put the green can on the table.", BOARD_RULES)
    assert actions == ["pick_up(red_can)", "put_on(red_can,table1)", "pick_up(green_can)",
                       "put_on(green_can,table1)"]


def test_a_board_end_taken_by_an_unnamed_thing_is_cleared(transformer, tmp_path):
    # The only place left for the cup is the end where the can is: the can must move.
    world = write_world(tmp_path, """schema: 1
rooms: [hall]
robot: {at: hall, hands: 1}
user: {at: hall}
furniture:
  - {id: bench1, sort: bench, surface: false, at: hall}
  - id: board1
    sort: board
    at: bench1
    ends: [{id: end1, sticking_out: true}]
objects:
  - {id: can1, sort: can, on: end1}
  - {id: cup1, sort: cup, at: hall}
""")
    translations = transformer.translate("Bring me the cup.")
    parts = compose(translations)
    parts.check = ["goal(t) :- holds(on(cup1,end1),t).", ":- query(t), not goal(t)."]
    result = IncrementalPlanner(world, parts, max_steps=8).plan()
    assert isinstance(result, Plan)
    actions = [s.action for s in result.steps]
    assert "pick_up(can1)" in actions and actions[-1] == "put_on(cup1,end1)"


@pytest.mark.parametrize("task", [
    "Bring me the potato chips.",
    "Give the coke to Alex at the desk.",
    "Bring the coke to the bookcase.",
    "Tell me how many sausages there are on the cupboard.",
    "Find the sponge in the bedroom.",
    "Bring me the coke and the sprite.",
    "Tell me the name of the person in the bedroom.",
])
def test_relevance_changes_no_arena_plan(transformer, everything, task):
    same_as_without_relevance(transformer, everything, load_world(ARENA), task)


def cluttered(folder: Path, unrelated: int) -> World:
    """The two-beers home with `unrelated` things the task does not mention, in every room."""
    text = (EXAMPLES / "two_beers" / "world.yaml").read_text(encoding="utf-8")
    shelves = "".join(f"  - {{id: shelf_{room}, sort: shelf, at: {room}}}\n"
                      for room in ("living_room", "dining_room", "kitchen"))
    text = text.replace("furniture:\n", "furniture:\n" + shelves)
    rooms = ("living_room", "dining_room", "kitchen")
    things = "".join(f"  - {{id: box{i}, sort: box, on: shelf_{rooms[i % 3]}}}\n"
                     for i in range(unrelated))
    folder.mkdir(exist_ok=True)
    return write_world(folder, text.rstrip("\n") + "\n" + things)


def step_atoms(planner: IncrementalPlanner) -> int:
    """How many ground atoms the planner holds for its steps after time 0."""
    return sum(1 for a in planner.solver.control.symbolic_atoms
               if a.symbol.arguments and a.symbol.arguments[-1].type.name == "Number"
               and a.symbol.arguments[-1].number > 0)


def test_unrelated_things_cost_one_atom_each_per_step(transformer, tmp_path):
    translations = transformer.translate("Fetch two beers from the dining room.")
    planners = [IncrementalPlanner(cluttered(tmp_path / name, n), compose(translations), 12)
                for name, n in (("few", 0), ("many", 300))]
    few, many = (planner.plan() for planner in planners)
    assert isinstance(few, Plan) and isinstance(many, Plan)
    assert [s.action for s in many.steps] == [s.action for s in few.steps]
    assert "holds(on(box297,shelf_living_room))" in many.steps[-1].state  # every thing shown
    # Per step, an unrelated thing has its place (inertia) and its stillness, nothing else.
    extra = step_atoms(planners[1]) - step_atoms(planners[0])
    assert extra <= 4 * 300 * len(many.steps)


def test_unrelated_things_are_shown_where_they_were_in_every_state(transformer, tmp_path):
    # The steps ground nothing of them; each state still lists where each one is.
    translations = transformer.translate("Fetch two beers from the dining room.")
    planners = [IncrementalPlanner(cluttered(tmp_path / name, n), compose(translations), 12)
                for name, n in (("few", 0), ("many", 40))]
    few, many = (planner.plan() for planner in planners)
    assert isinstance(few, Plan) and isinstance(many, Plan)
    boxes = {f"holds(on(box{i},shelf_{('living_room', 'dining_room', 'kitchen')[i % 3]}))"
             for i in range(40)}
    assert boxes <= set(many.initial_state)
    for mine, plain in zip(many.steps, few.steps, strict=True):
        assert set(mine.state) == set(plain.state) | boxes
    assert step_atoms(planners[1]) - step_atoms(planners[0]) < 40  # not one per thing


def test_a_hierarchical_plan_shows_the_unrelated_things_too(transformer, tmp_path):
    home = families.cluttered(12)
    world = load_world(home.write(tmp_path))
    named = Transformer(rules_for(transformer.rules, world))  # "cup1" is a word here
    plan = plan_request(named, world, home.task, max_steps=30, strategy="hierarchical")
    assert isinstance(plan, Plan) and plan.method == "hierarchical"
    placed = [f for f in plan.initial_state if f.startswith("holds(on(thing")]
    assert len(placed) == 12
    assert all(set(placed) <= set(s.state) for s in plan.steps)


def test_the_feasibility_check_still_proves_the_fridge_out_of_reach(transformer, tmp_path):
    world = cluttered(tmp_path, 50)
    translations = transformer.translate("Bring me the fridge.")
    found = feasibility.check(world, [], translations)
    assert found is not None and "large" in found.reason


def test_a_goal_fluent_may_list_several_needs_and_a_flag_is_true_or_false(tmp_path):
    folder = tmp_path / "household"
    shutil.copytree(default_folder(), folder)
    declaration = folder / "substrate.yaml"
    text = declaration.read_text(encoding="utf-8")
    assert "  holding: {needs: relevant, about: 1, otherwise: everything, negated: true}" in text
    declaration.write_text(text.replace("negated: true}\n\n", "negated: yes please}\n\n"),
                           encoding="utf-8")
    with pytest.raises(KejiaError, match=r"substrate.yaml:\d+: 'negated' is true or false"):
        load_substrate(folder)
    on = [g for g in load_substrate(default_folder()).goals if g.fluent == "on"]
    assert [(g.needs, g.about, g.negated) for g in on] == [("relevant", (1,), True),
                                                           ("relevant", (2,), True)]


def test_a_rule_about_things_in_general_makes_every_thing_relevant(transformer):
    assert "everything." in compose(transformer.translate(BOARD_RULES[0])).base
    named = compose(transformer.translate("Bring me the can.")).base
    assert any(r.startswith("relevant(X) :- can(X)") for r in named) and "everything." not in named


def test_a_thing_on_an_unnamed_thing_is_fetched_from_another_room(transformer, everything,
                                                                  tmp_path):
    # The can under the book is no part of the task, yet the robot must go to it.
    world = write_world(tmp_path, HALL_AND_KITCHEN.replace("HANDS", "1")
                        + "  - {id: book1, sort: book, on: can1}\n")
    actions = same_as_without_relevance(transformer, everything, world, "Bring me the book.")
    assert actions[0] == "goto(table1)" and actions[-1] == "hand_over(book1,user)"


def test_a_button_among_the_things_is_pushed_after_walking_to_it(transformer, everything,
                                                                 tmp_path):
    world = write_world(tmp_path, HALL_AND_KITCHEN.replace("HANDS", "1")
                        + "  - {id: button1, sort: button, size: large, on: shelf1}\n")
    actions = same_as_without_relevance(transformer, everything, world, "Push the button.")
    assert actions == ["goto(shelf1)", "push(button1)"]
