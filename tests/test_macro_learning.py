"""Macros learned from small instances (`kejia macros learn`): found, correct, paying off.

The instances are generated household homes (one hand, things to put back where they
belong) and gripper (two hands, balls from one table to the other); each is planned
optimally by the flat planner. A learned macro is checked in the flat model itself: its
subtasks, substituted where its `where` and `pre` hold, are a valid plan that ends with its
effects true and its deletes false.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml

from kejia.kb.world import World, load_world
from kejia.planner.compose import Parts
from kejia.planner.incremental import IncrementalPlanner
from kejia.planner.macro_learning import Macro, Result, Settings, canonical, learn, saved
from kejia.planner.outcomes import Plan
from kejia.planner.solving import initial_model
from kejia.workbench.bench.families import gripper, household
from kejia.workbench.macros_command import world_traces

pytest.importorskip("unified_planning")

TASK = "Put each thing where it belongs."
VARIABLE = re.compile(r"(?<![A-Za-z0-9_])[A-Z][A-Za-z0-9_]*")


def with_belongs(text: str) -> str:
    """A generated world whose things say where they belong (the family's comment, as a key)."""
    return re.sub(r"\}\s+# belongs on (\w+)", r", belongs: \1}", text)


def write_households(folder: Path, seeds: range) -> list[Path]:
    paths = []
    for seed in seeds:
        instance = household(3, 2, seed=seed, closed=0.0)
        path = folder / f"home{seed}.yaml"
        path.write_text(with_belongs(instance.world), encoding="utf-8")
        paths.append(path)
    return paths


def write_grippers(folder: Path, balls: tuple[int, ...]) -> list[Path]:
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for count in balls:
        path = folder / f"gripper{count}.yaml"
        world = gripper(count).world.replace("on: tablea}", "on: tablea, belongs: tableb}")
        path.write_text(world, encoding="utf-8")
        paths.append(path)
    return paths


@pytest.fixture(scope="module")
def homes(tmp_path_factory) -> list[Path]:
    return write_households(tmp_path_factory.mktemp("homes"), range(1, 6))


@pytest.fixture(scope="module")
def home_learning(homes):
    model, traces = world_traces(homes, TASK, 20, 30)
    return model, traces, learn(model, traces)


def shape(macro: Macro) -> list[str]:
    """The subtasks with variables numbered by first appearance (names do not matter)."""
    names: dict[str, str] = {}
    return [VARIABLE.sub(lambda m: names.setdefault(m.group(0), f"V{len(names)}"), s)
            for s in macro.subtasks]


def arguments(term: str) -> list[str]:
    return term[term.index("(") + 1:-1].split(",")


def fetch_of(result: Result) -> Macro:
    fetches = [k.macro for k in result.kept
               if shape(k.macro) == ["goto(V0)", "pick_up(V1)", "goto(V2)", "put_on(V1,V2)"]]
    assert fetches, [k.macro.subtasks for k in result.kept]
    return fetches[0]


def test_household_instances_teach_the_fetch_macro(home_learning):
    _, _, result = home_learning
    fetch = fetch_of(result)
    [origin], [thing], _, [_, target] = (arguments(s) for s in fetch.subtasks)
    assert set(fetch.parameters) == {thing, target}  # where it comes from is found, not given
    assert {f"on({thing},{target})", f"at(agent,{target})"} <= set(fetch.effects)
    assert f"on({thing},{origin})" in fetch.deletes
    assert f"holds(on({thing},{origin}))" in fetch.where  # the place it is on now binds X
    assert "handempty" in fetch.pre  # one hand: it must be free to pick the thing up
    # what it does for the task is the thing's place, not where the robot ends up
    assert fetch.lasting == (f"on({thing},{target})",)
    learned = next(k for k in result.kept if k.macro is fetch)
    assert learned.instances == len(result.learned_from) and learned.payoff > 0.5


def bindings(world: World, macro: Macro) -> list[dict[str, str]]:
    """Every binding of the macro's variables under which its where and pre hold at time 0."""
    variables = sorted({v for text in (*macro.where, *macro.pre, *macro.subtasks)
                        for v in VARIABLE.findall(text)})

    def at_zero(literal: str) -> str:
        if literal.startswith("holds("):
            return literal[:-1] + ",0)"
        if literal.startswith("not "):
            return f"not holds({literal[4:]},0)"
        return f"holds({literal},0)"

    body = [*(w if not w.startswith("holds(") else at_zero(w) for w in macro.where),
            *(at_zero(p) for p in macro.pre)]
    rule = f"kejia_bind({','.join(variables)}) :- {', '.join(body)}."
    model = initial_model(world, [rule], show=[f"kejia_bind/{len(variables)}"])
    assert model is not None
    return [dict(zip(variables, (str(a) for a in atom.arguments), strict=True))
            for atom in model]


def substitute(text: str, binding: dict[str, str]) -> str:
    return VARIABLE.sub(lambda m: binding[m.group(0)], text)


def valid_in_flat_model(world: World, macro: Macro, binding: dict[str, str]) -> bool:
    """Whether the substituted subtasks are a plan of the flat model reaching the effects.

    A goto to where the robot already is is dropped (the macro schema's rule); what the
    macro deletes no longer holds, unless it makes it again (STRIPS: add after delete).
    """
    here = next(f[len("holds(at(agent,"):-2] for f in world_state(world)
                if f.startswith("holds(at(agent,"))
    steps = []
    for subtask in (substitute(s, binding) for s in macro.subtasks):
        if subtask.startswith("goto("):
            if subtask == f"goto({here})":
                continue
            here = arguments(subtask)[0]
        steps.append(subtask)
    made = {substitute(e, binding) for e in macro.effects}
    done = [f"holds({f},t)" for f in sorted(made)]
    gone = [f"not holds({f},t)" for f in sorted({substitute(d, binding)
                                                 for d in macro.deletes} - made)]
    # Every step is the macro's, and its effects are checked after the last one.
    parts = Parts(base=["everything.", *(f"kejia_seq({s},{t})." for t, s in
                                         enumerate(steps, 1))],
                  step=[":- occurs(A,t), not kejia_seq(A,t)."],
                  check=[f"goal(t) :- {', '.join(done + gone)}.", ":- query(t), not goal(t).",
                         f":- query(t), t != {len(steps)}."])
    plan = IncrementalPlanner(world, parts, max_steps=len(steps), time_limit=20).plan()
    return isinstance(plan, Plan) and len(plan.steps) == len(steps)


def world_state(world: World) -> list[str]:
    model = initial_model(world, [], show=["holds/2"])
    assert model is not None
    return [f"holds({a.arguments[0]})" for a in model if a.arguments[1].number == 0]


def test_the_fetch_macro_is_valid_in_the_flat_model_where_its_preconditions_hold(
        home_learning, tmp_path):
    _, _, result = home_learning
    fetch = fetch_of(result)
    # A home none was learned from: the robot in room1, a cup on the table of room3.
    path = write_households(tmp_path, range(40, 41))[0]
    world = load_world(path)
    found = bindings(world, fetch)
    assert found, "the macro applies nowhere in a fresh home"
    for binding in found:  # every way it applies
        assert valid_in_flat_model(world, fetch, binding), binding


def test_a_macro_does_not_apply_where_its_preconditions_fail(home_learning, tmp_path):
    _, _, result = home_learning
    fetch = fetch_of(result)
    thing = next(p for p in fetch.parameters if f"holds(on({p},"  in " ".join(fetch.where))
    path = write_households(tmp_path, range(40, 41))[0]
    text = re.sub(r"(objects:\n)", r"\1  - {id: can9, sort: can, at: room2, belongs: table1}\n",
                  path.read_text(encoding="utf-8"))
    path.write_text(text, encoding="utf-8")
    found = bindings(load_world(path), fetch)
    assert found and all(b[thing] != "can9" for b in found)  # left on the floor, not on a place


def test_the_fetch_covers_a_held_out_plan_one_macro_step_a_thing(home_learning):
    model, traces, result = home_learning
    fetch = fetch_of(result)
    for trace in traces:
        if trace.name in result.held_out:
            things = {a for a in trace.actions if a.startswith("pick_up(")}
            shorter = saved([fetch], canonical(model, trace))
            assert len(trace.actions) - shorter == len(things)


def test_gripper_instances_teach_a_two_ball_carry(tmp_path):
    paths = write_grippers(tmp_path, (2, 4, 3))  # learned from 2 and 4 balls, checked on 3
    model, traces = world_traces(paths, TASK, 20, 30)
    result = learn(model, traces)
    carries = [k.macro for k in result.kept
               if [s.split("(")[0] for s in k.macro.subtasks if s[:4] != "goto"]
               == ["pick_up", "pick_up", "put_on", "put_on"]]
    assert carries, [k.macro.subtasks for k in result.kept]
    carry = carries[0]
    balls = [arguments(s)[0] for s in carry.subtasks if s.startswith("pick_up")]
    place = next(arguments(s)[1] for s in carry.subtasks if s.startswith("put_on"))
    assert balls[0] != balls[1]
    assert {f"on({balls[0]},{place})", f"on({balls[1]},{place})"} <= set(carry.effects)
    assert set(carry.lasting) == {f"on({balls[0]},{place})", f"on({balls[1]},{place})"}
    world = load_world(write_grippers(tmp_path / "apply", (4,))[0])
    found = bindings(world, carry)
    assert found
    for binding in found:  # every pair of balls, wherever it applies
        assert valid_in_flat_model(world, carry, binding), binding


def test_no_macro_pays_off_when_the_threshold_is_out_of_reach(home_learning):
    model, traces, _ = home_learning
    assert learn(model, traces, Settings(min_payoff=0.99)).kept == []


def test_cli_writes_the_macro_schema(cli, homes, tmp_path):
    out = tmp_path / "learned.yaml"
    done = cli("macros", "learn", *(a for p in homes for a in ("--world", str(p))), "-o",
               str(out))
    assert done.returncode == 0, done.stderr
    data = yaml.safe_load(out.read_text(encoding="utf-8"))
    assert data["macros"] == 1 and data["substrate"] == "household"
    where = data["tasks"][0]["methods"][0]["where"]
    assert any(w.startswith("wanted(on(") for w in where)  # only for what a goal wants
    for task in data["tasks"]:
        assert task["origin"] == "learned"
        for method in task["methods"]:
            assert set(method["stats"]) == {"seen", "instances", "payoff"}
            bound = {v for w in method["where"] if "!=" not in w and not w.startswith("not ")
                     for v in VARIABLE.findall(w)}  # parameters too (the schema's safety)
            used = {v for key in ("parameters", "pre", "subtasks", "effects", "deletes")
                    for item in (task if key == "parameters" else method)[key]
                    for v in VARIABLE.findall(item)}
            assert used <= bound, task["task"]


def test_the_learned_file_loads_as_a_macro_file(cli, homes, tmp_path):
    from kejia.planner import macros  # the hierarchical planner's loader
    from kejia.planner.substrate import default_substrate

    out = tmp_path / "learned.yaml"
    done = cli("macros", "learn", *(a for p in homes for a in ("--world", str(p))), "-o",
               str(out))
    assert done.returncode == 0, done.stderr
    loaded = macros.load_macros(out, default_substrate())
    assert [t.origin for t in loaded.tasks] == ["learned"] * len(loaded.tasks)


@pytest.mark.parametrize("problem, says", [
    ("missing", "no such world file"),
    ("empty", "already holds"),
    ("unreadable", "world.yaml"),
])
def test_cli_errors_exit_2(cli, homes, tmp_path, problem, says):
    bad = tmp_path / "world.yaml"
    if problem == "empty":  # every thing already where it belongs: nothing to learn from
        text = re.sub(r"belongs: (\w+)", "belongs: table1", homes[0].read_text(encoding="utf-8"))
        bad.write_text(re.sub(r"on: \w+, belongs", "on: table1, belongs", text),
                       encoding="utf-8")
    elif problem == "unreadable":
        bad.write_text("schema: 1\nrooms: [room1\n", encoding="utf-8")
    done = cli("macros", "learn", "--world", str(homes[0]), "--world", str(bad),
               "-o", str(tmp_path / "out.yaml"))
    assert done.returncode == 2 and says in done.stderr, done.stderr
    assert not (tmp_path / "out.yaml").exists()


def test_cli_without_instances_or_with_one_problem_exits_2(cli, tmp_path):
    assert cli("macros", "learn", "-o", str(tmp_path / "o.yaml")).returncode == 2
    domain = tmp_path / "d.pddl"
    domain.write_text("(define (domain d))", encoding="utf-8")
    done = cli("macros", "learn", "--pddl", str(domain), str(domain), "-o",
               str(tmp_path / "o.yaml"))
    assert done.returncode == 2 and "at least two problems" in done.stderr


def test_cli_says_when_no_macro_pays_off_and_writes_nothing(cli, homes, tmp_path):
    out = tmp_path / "learned.yaml"
    done = cli("macros", "learn", *(a for p in homes[:3] for a in ("--world", str(p))),
               "--min-payoff", "0.99", "-o", str(out))
    assert done.returncode == 1 and "no macro pays off" in done.stderr
    assert not out.exists()


GRIPPER_PDDL = """(define (domain gripper-typed)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types room ball gripper)
  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room) (free ?g - gripper)
               (carry ?o - ball ?g - gripper))
  (:action move :parameters (?from ?to - room)
    :precondition (and (at-robby ?from) (not (= ?from ?to)))
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?obj - ball ?room - room ?gripper - gripper)
    :precondition (and (at ?obj ?room) (at-robby ?room) (free ?gripper))
    :effect (and (carry ?obj ?gripper) (not (at ?obj ?room)) (not (free ?gripper))))
  (:action drop :parameters (?obj - ball ?room - room ?gripper - gripper)
    :precondition (and (carry ?obj ?gripper) (at-robby ?room) (not (free ?gripper)))
    :effect (and (at ?obj ?room) (free ?gripper) (not (carry ?obj ?gripper)))))
"""


def gripper_problem(balls: int) -> str:
    names = " ".join(f"ball{i}" for i in range(1, balls + 1))
    init = " ".join(f"(at ball{i} rooma)" for i in range(1, balls + 1))
    goal = " ".join(f"(at ball{i} roomb)" for i in range(1, balls + 1))
    return (f"(define (problem gripper-{balls}) (:domain gripper-typed)\n"
            f" (:objects rooma roomb - room {names} - ball left right - gripper)\n"
            f" (:init (at-robby rooma) (free left) (free right) {init})\n"
            f" (:goal (and {goal})))\n")


def test_cli_learns_over_pddl_problems(cli, tmp_path):
    domain = tmp_path / "domain.pddl"
    domain.write_text(GRIPPER_PDDL, encoding="utf-8")
    problems = []
    for balls in (2, 4, 3):
        problems.append(tmp_path / f"p{balls}.pddl")
        problems[-1].write_text(gripper_problem(balls), encoding="utf-8")
    out = tmp_path / "gripper.yaml"
    done = cli("macros", "learn", "--pddl", str(domain), *map(str, problems), "-o", str(out))
    assert done.returncode == 0, done.stderr
    data = yaml.safe_load(out.read_text(encoding="utf-8"))
    assert data["substrate"] == "gripper_typed"
    shapes = [[s.split("(")[0] for s in t["methods"][0]["subtasks"]] for t in data["tasks"]]
    assert any(s[:5] == ["pick", "pick", "move", "drop", "drop"] for s in shapes), shapes
    # beside the carry, the plans go back (move) and carry an odd ball alone: no pick
    assert "move" in data["primitives"] and set(data["primitives"]) <= {"move", "drop", "pick"}
