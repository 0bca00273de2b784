"""A large world costs little: no class per thing, no grounding of sorts no rule reads.

Before, every sort of a world file (each thing's id is one: ``box7(box7)``) was a clorm
predicate class of its own, generated with exec at about a millisecond each: reading a
world of 1,000 things took over a second. And every Control parsed and grounded those
thousand facts that no rule reads (issue 10: "a world with hundreds of unrelated things
costs little").
"""

from __future__ import annotations

import time
from pathlib import Path

from clorm import Predicate

from kejia.kb.world import load_world
from kejia.planner.compose import compose
from kejia.planner.incremental import IncrementalPlanner
from kejia.planner.outcomes import Plan
from kejia.planner.substrate import default_substrate

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def _classes(cls: type = Predicate) -> int:
    return sum(1 + _classes(sub) for sub in cls.__subclasses__())


def boxes(folder: Path, count: int) -> Path:
    """The two-beers home with `count` boxes of their own colours on a shelf."""
    text = (EXAMPLES / "two_beers" / "world.yaml").read_text(encoding="utf-8")
    text = text.replace("furniture:\n", "furniture:\n  - {id: shelf1, sort: shelf, "
                        "at: living_room}\n")
    things = "".join(f"  - {{id: box{i}, sort: box, color: tint{i}, on: shelf1}}\n"
                     for i in range(count))
    folder.mkdir(exist_ok=True)
    path = folder / "world.yaml"
    path.write_text(text.rstrip("\n") + "\n" + things, encoding="utf-8")
    return path


def test_reading_a_world_of_1000_things_makes_no_class_per_thing(tmp_path):
    path = boxes(tmp_path / "many", 1000)
    before = _classes()
    start = time.process_time()
    world = load_world(path)
    spent = time.process_time() - start
    assert _classes() - before < 5  # 2,000 new words (ids and colours): no class for any
    lines = set(world.asp().splitlines())
    assert {"box(box7).", "box7(box7).", "tint7(box7).", "holds(on(box7,shelf1),0)."} <= lines
    assert world.has("tint7", "box7") and world.has("box", "box999")
    assert spent < 5  # generous: it was over a second on a laptop core, now a fraction


def test_a_world_text_for_a_program_keeps_the_sorts_it_names_and_every_fact(tmp_path):
    from kejia.planner.solving import world_text

    world = load_world(boxes(tmp_path / "some", 20))
    rule = "goal :- holds(on(X,Y),lasttime), box(X), box3(X)."
    lines = set(world_text(world, default_substrate(), [rule]).splitlines())
    assert "box3(box3)." in lines and "box(box4)." in lines  # named by the rule
    assert "box4(box4)." not in lines and "tint4(box4)." not in lines  # named by nobody
    assert {line for line in world.asp().splitlines() if "," in line or line.startswith(
        ("object(", "door(", "room(", "surface(", "person(", "hands("))} <= lines  # the rest
    assert {"object(box4).", "holds(on(box4,shelf1),0).", "door(kitchen_door)."} <= lines


def test_a_plan_among_many_things_grounds_none_of_their_own_sorts(transformer, tmp_path):
    translations = transformer.translate("Fetch two beers from the dining room.")
    few = IncrementalPlanner(load_world(boxes(tmp_path / "few", 0)), compose(translations), 12)
    many = IncrementalPlanner(load_world(boxes(tmp_path / "many", 300)), compose(translations),
                              12)
    planned = [planner.plan() for planner in (few, many)]
    assert all(isinstance(p, Plan) for p in planned)
    assert [s.action for s in planned[1].steps] == [s.action for s in planned[0].steps]
    assert "holds(on(box299,shelf1))" in planned[1].steps[-1].state  # shown where they are
    signatures = {(name, arity) for name, arity, _ in many.solver.control.symbolic_atoms.signatures}
    assert not {("box7", 1), ("tint7", 1)} & signatures
