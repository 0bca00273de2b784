"""The microwave's knowledge as its manual says it (examples/microwave/manual.txt), written
once for the tests that teach it sentence by sentence instead of reading the manual."""

from __future__ import annotations

from pathlib import Path

WORLD = Path(__file__).resolve().parent.parent / "examples" / "microwave" / "breakfast.yaml"
EFFECT = ("If you press the start button when the door of the microwave is closed, the "
          "microwave will heat.")
PAUSE = "Pressing the pause button stops the heating."
ONLY_IF = "You can open the door of the microwave only if the microwave is not heating."
HOT = "Food in the microwave becomes hot while the microwave is heating."
PROCEDURE = ("To heat food, open the door of the microwave, put the food in the microwave, "
             "close the door and press the start button.")
