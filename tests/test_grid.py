"""The grid of places: deliveries into hands or onto furniture, looking before telling."""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.kb.world import WorldError, load_world
from kejia.planner.compose import compose
from kejia.planner.incremental import IncrementalPlanner
from kejia.planner.outcomes import Infeasible, Plan
from kejia.workbench.dialogue.request import plan_request

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"
ARENA = EXAMPLES / "gpsr_arena"


def planned(transformer, task, world=ARENA):
    outcome = plan_request(transformer, load_world(world), task, (), None, max_steps=10)
    assert isinstance(outcome, Plan), outcome
    return [s.action for s in outcome.steps], set(outcome.final_state)


def test_bring_me_hands_the_thing_over_even_in_my_room(transformer):
    actions, final = planned(transformer, "Bring me the potato chips.")
    assert actions[0] == "goto(bookcase)" and actions[-1] == "hand_over(potato_chips,user)"
    assert "holds(with(potato_chips,user))" in final


def test_give_to_someone_at_furniture_hands_it_to_them_there(transformer):
    actions, final = planned(transformer, "Give the coke to Alex at the desk.")
    assert actions[-2:] == ["goto(desk)", "hand_over(coke,alex)"]
    assert "holds(with(coke,alex))" in final and not any("on(coke" in f for f in final)


def test_give_jim_in_his_hands(transformer):
    actions, final = planned(transformer, "Give Jim the green can.", EXAMPLES / "general_service")
    assert actions[-1] == "hand_over(can2,jim)" and "holds(with(can2,jim))" in final


def test_bring_to_the_furniture_puts_it_on_that_furniture(transformer):
    actions, final = planned(transformer, "Bring the coke to the bookcase.")
    assert actions[-1] == "put_on(coke,bookcase)" and "holds(on(coke,bookcase))" in final


def test_counting_looks_at_the_place_then_tells_me_where_i_am(transformer):
    actions, _ = planned(transformer, "Tell me how many sausages there are on the cupboard.")
    assert actions == ["goto(cupboard)", "look(cupboard)", "goto(living_room)",
                       "tell(user,how_many(sausages,on,cupboard))"]


def test_a_name_needs_the_person_seen_first(transformer):
    actions, _ = planned(transformer, "Tell me the name of the person in the bedroom.")
    assert actions.index("goto(bedroom)") < actions.index("look(bedroom)") \
        < actions.index("tell(user,name(someone_1))")


def test_finding_ends_with_the_thing_seen(transformer):
    actions, final = planned(transformer, "Find the sponge in the bedroom.")
    assert "holds(seen(sponge))" in final and actions[-1] in ("look(bedroom)",
                                                               "look(side_table)")
    assert "holds(seen(agent))" not in final


def test_a_thing_on_a_board_on_the_table_is_reached_from_the_table(transformer):
    actions, _ = planned(transformer, "Put the green can on the table.", EXAMPLES / "balance")
    assert actions == ["pick_up(green_can)", "put_on(green_can,table1)"]


def test_a_fridge_is_still_provably_out_of_reach(transformer):
    outcome = plan_request(transformer, load_world(EXAMPLES / "general_service"),
                           "Give Jim the fridge.", (), None, max_steps=10)
    assert isinstance(outcome, Infeasible) and "the fridge is large" in outcome.reason


def test_people_and_the_robot_may_stand_at_furniture(tmp_path):
    (tmp_path / "world.yaml").write_text(
        "schema: 1\nrooms: [hall]\nrobot: {at: desk}\nuser: {at: desk}\n"
        "people: [{id: ann, at: desk}]\nfurniture: [{id: desk, at: hall}]\n", encoding="utf-8")
    asp = load_world(tmp_path).asp()
    assert "holds(at(agent,desk),0)." in asp and "holds(at(ann,desk),0)." in asp


def test_furniture_beside_unknown_furniture_is_an_error(tmp_path):
    (tmp_path / "world.yaml").write_text(
        "schema: 1\nrooms: [hall]\nrobot: {at: hall}\nuser: {at: hall}\n"
        "furniture: [{id: board, at: shelf}]\n", encoding="utf-8")
    with pytest.raises(WorldError, match="world.yaml:5: unknown room or furniture 'shelf'"):
        load_world(tmp_path)


def test_unrelated_things_add_no_samelocation_after_time_zero(transformer, tmp_path):
    things = "".join(f"  - {{id: box{i}, sort: box, on: shelf}}\n" for i in range(60))
    (tmp_path / "world.yaml").write_text(
        "schema: 1\nrooms: [hall]\nrobot: {at: hall}\nuser: {at: hall}\n"
        "furniture: [{id: shelf, at: hall}, {id: desk, at: hall}]\n"
        "objects:\n  - {id: cup1, sort: cup, on: desk}\n" + things, encoding="utf-8")
    planner = IncrementalPlanner(load_world(tmp_path),
                                 compose(transformer.translate("Bring me the cup.")))
    result = planner.plan()
    assert isinstance(result, Plan)
    assert [s.action for s in result.steps] == ["goto(desk)", "pick_up(cup1)", "goto(hall)",
                                                "hand_over(cup1,user)"]
    later = [a for a in planner.solver.control.symbolic_atoms.by_signature("holds", 2)
             if a.symbol.arguments[0].name == "samelocation"
             and a.symbol.arguments[1].number > 0
             and "agent" not in str(a.symbol.arguments[0])]
    assert later == []
