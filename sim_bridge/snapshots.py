"""``kejia sim --snapshots DIR``: a PNG of the scene after each step, for a person to look at.

pybullet's TinyRenderer (software, so it works in DIRECT mode without a display) draws the
scene from a camera placed by the dimensions data (rules/sim ``camera:``): behind and above
the robot, looking at the point ahead of it where its hand works; Pillow writes the PNG.
Each file is named by the executed step and its action: ``00-start.png``,
``03-pick_up-red_can.png``, ``04-put_on-red_can-table1.png``.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

from kejia.sim_bridge.dimensions import SimError
from kejia.sim_bridge.scene import Scene


def snapshot_name(step: int, action: str) -> str:
    """``03-pick_up-red_can.png`` for step 3's ``pick_up(red_can)``; ``00-start.png`` for 0."""
    words = re.sub(r"[^A-Za-z0-9_]+", "-", action).strip("-") if action else "start"
    return f"{step:02d}-{words}.png"


class Snapshots:
    """Writes the scene's pictures into one folder (made if missing)."""

    def __init__(self, folder: Path) -> None:
        try:
            import PIL.Image  # noqa: F401  (checked before anything runs)
        except ImportError:
            raise SimError("--snapshots needs Pillow: pip install -e '.[sim]'") from None
        if folder.exists() and not folder.is_dir():
            raise SimError(f"--snapshots {folder}: not a folder; give a folder to write the "
                           "pictures into")
        self.folder = folder
        self.written: list[Path] = []

    def take(self, scene: Scene, step: int, action: str = "") -> Path:
        """The scene now, as ``DIR/NN-action-args.png``; its path."""
        from PIL import Image

        self.folder.mkdir(parents=True, exist_ok=True)
        width, height, pixels = render(scene)
        path = self.folder / snapshot_name(step, action)
        Image.frombytes("RGBA", (width, height), pixels).convert("RGB").save(path,
                                                                            optimize=True)
        self.written.append(path)
        return path


def render(scene: Scene) -> tuple[int, int, bytes]:
    """The scene drawn by the TinyRenderer from the data's camera: width, height, RGBA bytes."""
    import numpy

    p, d = scene.client, scene.dims
    x, y, _ = scene.position("agent")
    yaw = scene.robot_yaw
    ahead = d.num("camera", "look_ahead")
    target = (x + math.cos(yaw) * ahead, y + math.sin(yaw) * ahead,
              d.num("camera", "look_height"))
    view = p.computeViewMatrixFromYawPitchRoll(
        target, d.num("camera", "distance"), math.degrees(yaw) + d.num("camera", "yaw"),
        d.num("camera", "pitch"), 0, 2)
    width, height = d.int("camera", "width"), d.int("camera", "height")
    projection = p.computeProjectionMatrixFOV(d.num("camera", "fov"), width / height,
                                              d.num("camera", "near"), d.num("camera", "far"))
    w, h, rgba, _, _ = p.getCameraImage(width, height, view, projection,
                                        renderer=p.ER_TINY_RENDERER,
                                        shadow=int(d.get("camera", "shadows")),
                                        lightDirection=d.get("camera", "light"))
    pixels = numpy.asarray(rgba, dtype=numpy.uint8).reshape(h, w, 4)
    return int(w), int(h), pixels.tobytes()
