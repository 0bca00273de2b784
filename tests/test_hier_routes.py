"""Hierarchical plans near the shortest with closed doors, stacks and two hands.

Every plan is checked again against the flat model with everything taught; lengths are
compared with the flat planner's optimum, planned in the same test where the instance is
small enough for it, else with the optimum Fast Downward's A*+LM-cut proved on the
instance's PDDL export (the README's planning benchmark).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from kejia.kb.world import load_world
from kejia.planner.hier_check import check
from kejia.planner.hier_order import Home, Item, _bound, _run, _Trace, _universe, simulate
from kejia.planner.macros import MacroError, default_macros, load_macros
from kejia.planner.outcomes import Plan
from kejia.planner.solving import Limits
from kejia.planner.substrate import default_substrate
from kejia.transform.engine import Transformer
from kejia.transform.ruleset import load_rules
from kejia.workbench.bench.families import TIDY, Instance, household
from kejia.workbench.dialogue.request import Understood, plan_request, understand
from kejia.workbench.world_words import rules_for


def _plan(instance: Instance, folder: Path, how: str) -> Plan:
    world = load_world(instance.write(folder))
    transformer = Transformer(rules_for(load_rules([]), world))
    plan = plan_request(transformer, world, instance.task, max_steps=60, time_limit=60,
                        strategy=how)
    assert isinstance(plan, Plan), plan
    return plan


def _valid(instance: Instance, folder: Path, plan: Plan) -> bool:
    world = load_world(instance.write(folder))
    transformer = Transformer(rules_for(load_rules([]), world))
    understood = understand(transformer, world, instance.task)
    assert isinstance(understood, Understood)
    substrate = default_substrate()
    return check(understood.world, understood.parts(substrate), substrate,
                 [s.action for s in plan.steps], Limits.within(30)) is not None


def test_the_47_step_stacked_home_plans_hierarchically_within_49_steps(tmp_path):
    # 8 rooms, 5 of 7 doors closed, 8 things out of place, 6 of them under something
    # that belongs on the furniture below (lifted off first): 47 steps optimal (Fast
    # Downward A*+LM-cut); the paper's macro planner found 48.
    instance = household(8, 8, closed=0.7, seed=1, stacked=6)
    plan = _plan(instance, tmp_path, "hierarchical")
    assert plan.method == "hierarchical"
    assert len(plan.steps) <= 49
    assert _valid(instance, tmp_path, plan)
    for thing, place in instance.goals:
        assert f"holds(on({thing},{place}))" in plan.final_state


def test_the_47_step_home_said_for_all_its_things_plans_at_the_optimum(tmp_path):
    # "Put each thing where it belongs." is the same goal as the instance's conjunction;
    # its macro-level plans differ, and local search that moved one step at a time was
    # stuck at 48: moving a fetch and the next together (a stack's two things) gets 47
    instance = household(8, 8, closed=0.7, seed=1, stacked=6)
    plan = _plan(replace(instance, task=TIDY), tmp_path, "hierarchical")
    assert plan.method == "hierarchical"
    assert len(plan.steps) == 47  # Fast Downward A*+LM-cut's optimum
    assert _valid(instance, tmp_path, plan)


def test_a_thing_under_another_is_fetched_after_the_one_on_top(tmp_path):
    instance = household(3, 2, closed=0.0, stacked=1)
    flat = _plan(instance, tmp_path, "flat")
    hier = _plan(instance, tmp_path, "hierarchical")
    assert hier.method == "hierarchical"
    assert len(hier.steps) <= 1.05 * len(flat.steps)
    actions = [s.action for s in hier.steps]
    top = next(t for t, _ in instance.goals if t.startswith("magazine"))
    under = next(line for line in instance.world.splitlines() if f"id: {top}," in line)
    below = under.split("on: ")[1].split(",")[0]
    assert actions.index(f"pick_up({top})") < actions.index(f"pick_up({below})")


@pytest.mark.parametrize("instance", [household(6, 3, closed=0.7, seed=4),
                                      household(4, 3, closed=0.7, seed=6)],
                         ids=lambda i: i.name)
def test_a_home_with_closed_doors_plans_within_5_percent_of_the_optimum(tmp_path, instance):
    # the robot opens a door when it is in a room the door joins anyway (picking a thing
    # up there), not with a goto there later: the flat optimum does so
    flat = _plan(instance, tmp_path, "flat")
    hier = _plan(instance, tmp_path, "hierarchical")
    assert hier.method == "hierarchical"
    assert len(hier.steps) <= 1.05 * len(flat.steps), [s.action for s in hier.steps]
    assert _valid(instance, tmp_path, hier)


def test_two_hands_carry_two_things_within_5_percent_of_the_optimum(tmp_path):
    # 30 steps optimal (Fast Downward A*+LM-cut on its PDDL export, README benchmark)
    instance = household(8, 8, hands=2)
    plan = _plan(instance, tmp_path, "hierarchical")
    assert plan.method == "hierarchical"
    assert len(plan.steps) <= 31
    assert _valid(instance, tmp_path, plan)


def _home(**changes: object) -> Home:
    rooms = {"a": "r1", "b": "r2", "c": "r3", "r1": "r1", "r2": "r2", "r3": "r3"}
    fields: dict[str, object] = {
        "start": "a", "room_of": rooms,
        "routes": {("r1", "r3"): (("d23", "r2"),), ("r2", "r3"): (("d23", "r2"),)},
        "state": frozenset({"on(x,b)", "on(y,a)"}), "inertial": frozenset({"on"}),
        "opener": "open"} | changes
    return Home(**fields)  # type: ignore[arg-type]


def _fetch(thing: str, start: str, spot: str, goal: str) -> Item:
    macros = default_macros(default_substrate())
    assert macros is not None
    fetch = macros.task("fetch")
    assert fetch is not None
    method = fetch.methods[0]
    assert method.subtasks == ("goto(S)", "pick_up(O)", "goto(Q)", "put_on(O,P)")
    return Item(f"fetch({thing},{goal})", method,
                {"O": thing, "P": goal, "X": start, "S": start, "Q": spot})


def test_a_door_on_the_way_is_opened_where_the_robot_already_was():
    # x from b (room r2) to a (r1), then y from a to c (r3, behind the closed door d23
    # of r2): the robot was in r2 for x, so it opened d23 then, not with a goto back
    plan = simulate([_fetch("x", "b", "a", "a"), _fetch("y", "a", "c", "c")], _home())
    assert plan == ["goto(b)", "open(d23)", "pick_up(x)", "goto(a)", "put_on(x,a)",
                    "pick_up(y)", "goto(c)", "put_on(y,c)"]


def test_a_door_is_opened_from_its_room_when_the_robot_was_never_there():
    # y from a (r1) to c (r3): the robot was never in r2, it goes there to open d23
    plan = simulate([_fetch("y", "a", "c", "c")], _home())
    assert plan == ["pick_up(y)", "goto(r2)", "open(d23)", "goto(c)", "put_on(y,c)"]


def test_an_order_run_from_another_orders_first_steps_is_the_order_run_alone():
    # local search resumes each order it tries from the best order's recorded state
    # after the steps they share; that must be what running the order alone gives
    home = _home(state=frozenset({"on(x,b)", "on(y,a)", "on(z,c)"}))
    items = [_fetch("x", "b", "a", "a"), _fetch("y", "a", "c", "c"),
             _fetch("z", "c", "b", "b")]
    universe = _universe(items, home)
    bound = [_bound(item, home, universe, n) for n, item in enumerate(items)]
    trace = _Trace()
    assert _run(bound, home, record=trace) is not None
    for same, order in ((1, [0, 2, 1]), (0, [2, 0, 1]), (0, [1, 0, 2]), (2, [0, 1, 2])):
        candidate = [bound[n] for n in order]
        alone = _run(candidate, home)
        assert alone is not None
        assert _run(candidate, home, None, trace, same) == alone
        # an order no shorter than a limit is given up; one shorter is not
        assert _run(candidate, home, len(alone), trace, same) is None
        assert _run(candidate, home, len(alone) + 1, trace, same) == alone


def test_an_order_that_takes_a_thing_from_under_another_is_refused():
    home = _home(state=frozenset({"on(x,b)", "on(y,x)"}))
    assert simulate([_fetch("x", "b", "a", "a")], home) is None  # y lies on x


def test_routes_name_an_action_of_the_substrate(tmp_path):
    path = tmp_path / "household.yaml"
    path.write_text("macros: 1\nsubstrate: household\nroutes:\n  connects: connects\n"
                    "  room_of: room_of\n  open: unlock\ntasks:\n  - task: fetch\n"
                    "    parameters: [O]\n    methods:\n      - method: m\n"
                    "        where: [object(O)]\n        subtasks: [pick_up(O)]\n"
                    "        effects: [holding(O)]\n", encoding="utf-8")
    with pytest.raises(MacroError, match=r"household\.yaml:6: .*'open' of 'routes'"):
        load_macros(path, default_substrate())


def _routes(facts: str) -> dict[tuple[str, str], tuple[tuple[str, str], ...]]:
    from kejia.planner.hier_routes import routes_between
    from kejia.planner.macros import Routes
    from kejia.planner.solving import Solver

    solver = Solver(Limits.none())
    solver.add("base", [], facts)
    solver.ground([("base", [])])
    return routes_between(solver.control, Routes("connects", "room_of", "open"))


def _doors(*spec: tuple[str, str, str, bool]) -> str:
    return "".join(f"connects({d},{a},{b}). connects({d},{b},{a}). "
                   + ("" if closed else f"holds(open({d}),0). ") for d, a, b, closed in spec)


def test_a_route_lists_its_closed_doors_in_order_with_the_room_each_is_opened_from():
    found = _routes(_doors(("d12", "r1", "r2", False), ("d23", "r2", "r3", True),
                           ("d34", "r3", "r4", True)))
    assert found["r1", "r4"] == (("d23", "r2"), ("d34", "r3"))
    assert found["r4", "r2"] == (("d34", "r4"), ("d23", "r3"))
    assert found["r1", "r2"] == ()


def test_a_route_goes_round_a_closed_door_through_open_ones():
    # r1 to r2: through r3 and two open doors, not through the closed door between them
    found = _routes(_doors(("d12", "r1", "r2", True), ("d13", "r1", "r3", False),
                           ("d32", "r3", "r2", False)))
    assert found["r1", "r2"] == ()
