"""The pybullet scene of a world file, read back as the planner's atoms; routines judged by
what they observe."""

from __future__ import annotations

from pathlib import Path
from typing import cast

import clingo
import pytest

pytest.importorskip("pybullet", reason="the simulation tests need the [sim] extra: "
                    "pip install -e '.[sim]'")

from kejia.kb.predicates import Holds  # noqa: E402
from kejia.kb.world import World, load_world  # noqa: E402
from kejia.sim_bridge import routines  # noqa: E402
from kejia.sim_bridge.observe import observe  # noqa: E402
from kejia.sim_bridge.scene import build_scene  # noqa: E402

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def _time_zero(world: World) -> set[str]:
    """What the world file says holds at time 0, for the fluents a scene shows."""
    return {f"holds({fact.fluent})" for fact in world.facts
            if isinstance(fact, Holds) and fact.time == 0
            and cast(clingo.Symbol, fact.fluent).name in ("at", "on", "in", "open")}


@pytest.mark.parametrize("example", ["gpsr_arena", "two_beers", "general_service", "balance",
                                     "microwave"])
def test_the_built_scene_shows_what_the_world_file_says(example: str) -> None:
    world = load_world(EXAMPLES / example)
    scene = build_scene(world)
    try:
        assert set(observe(scene)) == _time_zero(world)
    finally:
        scene.close()


def _small_home(tmp_path: Path) -> World:
    path = tmp_path / "world.yaml"
    path.write_text("""schema: 1
rooms: [hall, kitchen]
doors: [{id: kitchen_door, between: [hall, kitchen], closed: true}]
robot: {at: hall, hands: 1}
user: {at: hall}
furniture:
  - {id: table1, sort: table, at: hall}
  - {id: box1, sort: crate, container: true, at: hall}
  - {id: counter1, sort: counter, at: kitchen}
objects:
  - {id: cup1, sort: cup, color: blue, on: table1}
  - {id: fridge1, sort: fridge, size: large, at: hall}
""")
    return load_world(path)


def test_a_closed_door_blocks_the_way_and_an_open_one_lets_through(tmp_path: Path) -> None:
    scene = build_scene(_small_home(tmp_path))
    try:
        refused = routines.run_action(scene, "goto(counter1)")
        assert not refused.ok and "open doors" in refused.detail
        assert "holds(at(agent,hall))" in observe(scene)
        # driven straight at the closed door, the base stops at it
        passage = scene.layout.passages["kitchen_door"]
        blocked = routines._drive(scene, (passage.centre[0] + passage.normal[0],
                                          passage.centre[1] + passage.normal[1]))
        assert blocked == "kitchen_door"
        assert routines.run_action(scene, "open(kitchen_door)").ok
        assert "holds(open(kitchen_door))" in observe(scene)
        assert routines.run_action(scene, "goto(counter1)").ok
        assert "holds(at(agent,counter1))" in observe(scene)
        closing = routines.run_action(scene, "close(kitchen_door)")
        assert closing.ok and "holds(open(kitchen_door))" not in observe(scene)
    finally:
        scene.close()


def test_pick_up_is_refused_out_of_reach_and_for_a_large_thing(tmp_path: Path) -> None:
    scene = build_scene(_small_home(tmp_path))
    try:
        far = routines.run_action(scene, "pick_up(cup1)")  # from the hall's middle
        assert not far.ok and "out of reach" in far.detail
        assert "holds(on(cup1,table1))" in observe(scene)
        assert routines.run_action(scene, "goto(fridge1)").ok is False  # a thing is no place
        scene_fridge = scene.position("fridge1")
        routines._drive(scene, (scene_fridge[0] + 0.8, scene_fridge[1]))
        big = routines.run_action(scene, "pick_up(fridge1)")
        assert not big.ok and "too big" in big.detail
    finally:
        scene.close()


def test_put_in_put_down_and_hand_over_are_observed(tmp_path: Path) -> None:
    scene = build_scene(_small_home(tmp_path))
    try:
        for action in ("goto(table1)", "pick_up(cup1)", "goto(box1)", "put_in(cup1,box1)"):
            assert routines.run_action(scene, action).ok, action
        seen = observe(scene)
        assert "holds(in(cup1,box1))" in seen and "holds(holding(cup1))" not in seen
        for action in ("pick_up(cup1)", "goto(hall)", "put_down(cup1)"):
            assert routines.run_action(scene, action).ok, action
        seen = observe(scene)
        assert "holds(at(cup1,hall))" in seen
        assert "holds(fallen(cup1))" not in seen  # put there, not fallen
        for action in ("pick_up(cup1)", "hand_over(cup1,user)"):
            assert routines.run_action(scene, action).ok, action
        assert "holds(with(cup1,user))" in observe(scene)
    finally:
        scene.close()


def test_a_button_is_a_cap_that_a_press_pushes_down_and_that_stays_down() -> None:
    scene = build_scene(load_world(EXAMPLES / "microwave"))
    try:
        assert scene.kinds["start_button"] == "button"
        cap = scene.position("start_button")
        assert "holds(pushed(start_button))" not in observe(scene)
        assert not routines.push(scene, "start_button").ok  # from the living room: too far
        assert routines.goto(scene, "counter1").ok
        assert routines.push(scene, "start_button").ok
        seen = observe(scene)
        assert {"holds(pushed(start_button))", "holds(on(start_button,microwave1))"} <= seen
        assert scene.position("start_button")[2] < cap[2]  # the cap went down, and stays
        assert not routines.push(scene, "cup1").ok  # a cup is no button
    finally:
        scene.close()
