"""``kejia sim --snapshots DIR``: a PNG of the scene at the start and after each step."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kejia.sim_bridge.dimensions import load_dimensions
from kejia.sim_bridge.snapshots import snapshot_name
from kejia.workbench.cli import main

pytest.importorskip("pybullet", reason="the simulation tests need the [sim] extra: "
                    "pip install -e '.[sim]'")
Image = pytest.importorskip("PIL.Image", reason="--snapshots needs Pillow (the [sim] extra)")

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def _sim(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as exited:
        main(["sim", *args])
    out, err = capsys.readouterr()
    return int(exited.value.code or 0), out, err


def _share(path: Path, rgb: tuple[int, int, int], within: int = 40) -> float:
    """The share of the picture's pixels near the colour `rgb`."""
    with Image.open(path) as picture:
        data = picture.convert("RGB").tobytes()
    pixels = [data[i:i + 3] for i in range(0, len(data), 3)]
    near = sum(1 for p in pixels if all(abs(a - b) <= within for a, b in zip(p, rgb,
                                                                             strict=True)))
    return near / len(pixels)


def test_names_say_the_step_and_the_action() -> None:
    assert snapshot_name(0, "") == "00-start.png"
    assert snapshot_name(3, "pick_up(red_can)") == "03-pick_up-red_can.png"
    assert snapshot_name(12, "put_on(red_can,table1)") == "12-put_on-red_can-table1.png"


def test_each_step_is_pictured_and_the_cans_can_be_seen(capsys: pytest.CaptureFixture[str],
                                                       tmp_path: Path) -> None:
    folder = tmp_path / "shots"
    code, out, err = _sim(capsys, "--json", "--snapshots", str(folder), "--world",
                          str(EXAMPLES / "balance"), "Put the green can on the table.")
    assert code == 0, err
    names = sorted(p.name for p in folder.iterdir())
    assert names == ["00-start.png", "01-pick_up-green_can.png",
                     "02-put_on-green_can-table1.png"]
    assert json.loads(out)["snapshots"] == [str(folder / n) for n in names]
    camera = load_dimensions().values["camera"]
    with Image.open(folder / names[0]) as picture:
        assert picture.size == (camera["width"], camera["height"])
    dims = load_dimensions()
    red = tuple(round(255 * c) for c in dims.color("red")[:3])
    green = tuple(round(255 * c) for c in dims.color("green")[:3])
    robot = tuple(round(255 * c) for c in dims.color("robot")[:3])
    start, end = folder / names[0], folder / names[-1]
    # both cans on the board at the start, the robot beside them
    assert _share(start, red) > 0.0005 and _share(start, green) > 0.0005
    assert _share(start, robot) > 0.05
    # at the end the green can is on the table; the red can fell (under the board)
    assert _share(end, green) > 0.0005
    assert _share(end, red) < _share(start, red) / 2


def test_a_file_in_the_way_is_bad_input(capsys: pytest.CaptureFixture[str],
                                        tmp_path: Path) -> None:
    taken = tmp_path / "taken"
    taken.write_text("")
    code, _, err = _sim(capsys, "--snapshots", str(taken), "--world",
                        str(EXAMPLES / "balance"), "Put the green can on the table.")
    assert code == 2 and "not a folder" in err and "Traceback" not in err
