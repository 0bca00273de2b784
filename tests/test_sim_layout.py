"""The scene's layout and dimensions: pure geometry, no pybullet needed."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from kejia.kb.world import load_world
from kejia.sim_bridge.dimensions import SimError, load_dimensions
from kejia.sim_bridge.layout import lay_out

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def _world(tmp_path: Path, text: str):
    path = tmp_path / "world.yaml"
    path.write_text(text)
    return load_world(path)


@pytest.mark.parametrize("example", ["gpsr_arena", "two_beers", "general_service", "balance"])
def test_every_door_joins_neighbouring_rooms(example: str) -> None:
    layout = lay_out(load_world(EXAMPLES / example), load_dimensions())
    size = load_dimensions().num("room", "size")
    for passage in layout.passages.values():
        a, b = (layout.rooms[r] for r in passage.rooms)
        assert abs(a.cell[0] - b.cell[0]) + abs(a.cell[1] - b.cell[1]) == 1
        assert math.dist(a.centre, b.centre) == pytest.approx(size)
        # the passage is on the wall between them
        assert layout.room_at(*passage.centre) in passage.rooms


def test_stand_points_are_inside_their_rooms_and_clear_of_furniture() -> None:
    world = load_world(EXAMPLES / "gpsr_arena")
    layout = lay_out(world, load_dimensions())
    radius = load_dimensions().num("robot", "radius")
    for name, piece in layout.pieces.items():
        assert layout.room_at(*piece.stand) == piece.room, name
        for other in layout.pieces.values():  # the robot's base there touches no furniture
            half = max(other.size[0], other.size[1]) / 2
            if not other.beacon and other.name != name:
                assert math.dist(piece.stand, other.centre) > radius + min(other.size[:2]) / 2 \
                    or half == 0


def test_the_board_sticks_out_past_its_table_at_its_sticking_out_end() -> None:
    world = load_world(EXAMPLES / "balance")
    dims = load_dimensions()
    layout = lay_out(world, dims)
    board, table = layout.boards["board1"], layout.pieces["table1"]

    def along_table(point: tuple[float, float]) -> float:  # 0 at the table's middle
        return (point[0] - table.centre[0]) * table.tangent[0] + \
            (point[1] - table.centre[1]) * table.tangent[1]

    out_lo, out_hi = board.ends["end1"]
    in_lo, in_hi = board.ends["end2"]
    edge = table.size[0] / 2
    assert along_table(board.point((out_lo + out_hi) / 2)) > edge  # over the floor
    assert abs(along_table(board.point((in_lo + in_hi) / 2))) < edge  # on the table
    assert layout.stands["end1"] == layout.stands["end2"] == layout.stands["table1"]


def test_rooms_that_cannot_all_touch_are_refused_with_the_reason(tmp_path: Path) -> None:
    world = _world(tmp_path, """schema: 1
rooms: [a, b, c]
doors: [{between: [a, b]}, {between: [b, c]}, {between: [c, a]}]
robot: {at: a}
user: {at: a}
""")
    with pytest.raises(SimError, match="triangle"):
        lay_out(world, load_dimensions())


def test_a_bad_dimensions_file_names_file_and_line(tmp_path: Path) -> None:
    text = (Path(load_dimensions().source)).read_text()
    bad = tmp_path / "dims.yaml"
    bad.write_text(text.replace("  reach: 1.2 ", "  reach: far "))
    with pytest.raises(SimError, match=r"dims\.yaml:\d+: robot\.reach must be a number"):
        load_dimensions(bad)
    bad.write_text(text.replace("  reach: 1.2 ", "  grip: 1.2 "))
    with pytest.raises(SimError, match=r"dims\.yaml:\d+: unknown key 'grip'"):
        load_dimensions(bad)


def test_the_dimensions_file_does_not_disturb_the_rule_folders() -> None:
    # rules/sim/ lies inside rules/, which load_rules reads: it must pass as a non-rule file
    from kejia.transform.ruleset import load_rules

    assert load_rules([]).lexicon.nouns
