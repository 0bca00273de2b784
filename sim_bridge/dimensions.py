"""The scene's dimensions and layout rules, read from data (``rules/sim/household.yaml``).

Every number the scene uses comes from there, checked when it is read: an unknown key, a
missing one or a value of the wrong kind is a SimError naming file:line.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from kejia.grammar._yaml import Checker, LineDict, load_yaml_file, plain
from kejia.grammar.errors import KejiaError


class SimError(KejiaError):
    """A scene that cannot be built (a bad dimensions file, a world the layout cannot fit)."""


# section → key → kind: num (a number), nums (a list of numbers), pairs (a list of two-number
# lists), rgba (four numbers 0..1), int, signed (a number, below 0 too), bool, words (a
# list of identifiers), map (section-specific), controls (sort → what a press does),
# colors (word → rgba)
_SCHEMA: dict[str, dict[str, str]] = {
    "physics": {"time_step": "num", "solver_iterations": "int", "gravity": "num",
                "rest_speed": "num", "rest_steps": "int", "settle_max_steps": "int"},
    "room": {"size": "num", "wall_height": "num", "wall_thickness": "num", "slots": "nums",
             "slot_depth_gap": "num"},
    "door": {"width": "num", "thickness": "num", "height": "num"},
    "robot": {"radius": "num", "height": "num", "reach": "num", "reach_low": "num",
              "reach_high": "num", "max_grasp": "num", "stand_gap": "num",
              "carry_height": "num", "carry_offsets": "pairs", "move_step": "num",
              "lift": "num", "place_clearance": "num", "grasp_force": "num",
              "held_tolerance": "num"},
    "person": {"radius": "num", "height": "num", "beside": "num", "spacing": "num",
               "hand_spacing": "num", "hand": "nums",
               "in_room_offset": "nums"},
    "observe": {"at_tolerance": "num", "floor_near": "num", "floor_height": "num",
                "contact_margin": "num", "observed": "words", "predicted_as": "map"},
    "board": {"length": "num", "width": "num", "thickness": "num", "mass": "num",
              "overhang": "num", "end_length": "num", "inset": "num", "friction": "num",
              "color": "rgba"},
    "furniture": {"container_wall": "num", "friction": "num", "color": "rgba",
                  "beacons": "words", "*": "sized"},
    "things": {"container_wall": "num", "friction": "num", "spacing": "num", "*": "sized"},
    "colors": {"*": "rgba"},
    "appliance": {"door_thickness": "num", "door_gap": "num", "display_size": "nums",
                  "display_color": "rgba", "panel_height": "num", "controls": "controls",
                  "door_stops": "words", "display_colors": "colors"},
    "button": {"sorts": "words", "size": "nums", "travel": "num", "color": "rgba"},
    "camera": {"width": "int", "height": "int", "fov": "num", "near": "num", "far": "num",
               "look_ahead": "num", "look_height": "num", "distance": "num", "yaw": "signed",
               "pitch": "signed", "light": "nums", "shadows": "bool"},
    "monitor": {"learned": "map"},
}


@dataclass(frozen=True)
class Sized:
    """A sort's or a size's box: width (along its wall), depth, height; and mass (things)."""

    size: tuple[float, float, float]
    mass: float = 0.0


@dataclass(frozen=True)
class Press:
    """What a press of an appliance's control does (``appliance.controls``, by its sort)."""

    state: str  # the appliance's state it changes (heating: the fluent heating(M))
    starts: bool  # starts it, else stops it
    when_closed: bool = False  # only while the appliance's door is closed


@dataclass(frozen=True)
class Dimensions:
    """The checked dimensions: ``dims.num("robot", "reach")``, ``dims.sized("things", "small")``."""

    source: str
    values: dict[str, dict[str, Any]]

    def num(self, section: str, key: str) -> float:
        """A number of a section."""
        return float(self.values[section][key])

    def int(self, section: str, key: str) -> int:
        """A whole number of a section."""
        return int(self.values[section][key])

    def get(self, section: str, key: str) -> Any:
        """Any value of a section (lists, maps)."""
        return self.values[section][key]

    def sized(self, section: str, name: str, default: str = "default") -> Sized:
        """The box of a furniture sort or a thing's size (the default when not listed)."""
        table = self.values[section]
        found = table.get(name, table.get(default))
        if not isinstance(found, Sized):
            raise SimError(f"{self.source}: '{section}' has no {name!r} and no {default!r}: "
                           f"add `{name}: {{size: [w, d, h]}}`")
        return found

    def color(self, name: str | None) -> tuple[float, float, float, float]:
        """The RGBA of a colour word (the default colour for None or an unlisted word)."""
        table = self.values["colors"]
        return tuple(table.get(name or "default", table["default"]))  # type: ignore[return-value]


def default_dimensions_file() -> Path:
    """rules/sim/household.yaml, package data of kejia.rules."""
    return Path(str(resources.files("kejia.rules").joinpath("sim/household.yaml")))


_LOADED: dict[Path, Dimensions] = {}


def load_dimensions(path: Path | None = None) -> Dimensions:
    """Read and check a dimensions file (default: the household one); read once per path."""
    file = (path or default_dimensions_file()).resolve()
    if file not in _LOADED:
        if not file.is_file():
            raise SimError(f"{file}: no such dimensions file")
        _LOADED[file] = _read(str(file), load_yaml_file(file))
    return _LOADED[file]


def _read(source: str, document: Any) -> Dimensions:
    check = Checker(source, SimError)
    keys = ("sim", "substrate", *_SCHEMA)
    top = check.mapping(document, 1, "a dimensions file", keys, keys)
    if top.get("sim") != 1:
        raise check.fail(top.line_of("sim"), "this version reads 'sim: 1'")
    values: dict[str, dict[str, Any]] = {}
    for section, kinds in _SCHEMA.items():
        spec = check.mapping(top[section], top.line_of(section), f"section {section!r}")
        known = [k for k in kinds if k != "*"]
        if "*" not in kinds:
            check.keys(spec, f"section {section!r}", known, known)
        values[section] = {key: _value(check, spec, section, key, kinds.get(key, kinds.get("*")))
                           for key in spec}
    if "default" not in values["colors"]:
        raise check.fail(top.line_of("colors"), "'colors' needs a 'default' colour")
    return Dimensions(source, values)


def _value(check: Checker, spec: LineDict, section: str, key: str, kind: str | None) -> Any:
    value, line, what = spec[key], spec.line_of(key), f"{section}.{key}"

    def number(item: Any) -> float:
        if isinstance(item, bool) or not isinstance(item, int | float):
            raise check.wrong(item, line, what, "a number")
        return float(item)

    def numbers(item: Any, count: int | None = None) -> list[float]:
        if not isinstance(item, list) or count is not None and len(item) != count:
            raise check.wrong(item, line, what, f"a list of {count or 'some'} numbers")
        return [number(x) for x in item]

    match kind:
        case "num":
            if number(value) < 0 and key != "gravity":
                raise check.wrong(value, line, what, "a number not below 0")
            return number(value)
        case "int":
            return check.integer(value, line, what, 1)
        case "signed":
            return number(value)
        case "bool":
            if not isinstance(value, bool):
                raise check.wrong(value, line, what, "true or false")
            return value
        case "nums":
            return numbers(value)
        case "pairs":
            if not isinstance(value, list) or not value:
                raise check.wrong(value, line, what, "a list of [forward, left] pairs")
            return [numbers(pair, 2) for pair in value]
        case "rgba":
            rgba = numbers(value, 4)
            if not all(0 <= x <= 1 for x in rgba):
                raise check.wrong(value, line, what, "four numbers from 0 to 1")
            return rgba
        case "words":
            if not isinstance(value, list) or not all(isinstance(w, str) for w in value):
                raise check.wrong(value, line, what, "a list of words")
            return list(value)
        case "map":
            if not isinstance(value, dict):
                raise check.wrong(value, line, what, "a mapping")
            return dict(plain(value))
        case "colors":
            entries = check.mapping(value, line, what, example="{heating: [0.15, 0.9, 0.3, 1]}")
            colors = {}
            for word, rgba in entries.items():
                found = numbers(rgba, 4)
                if not all(0 <= x <= 1 for x in found):
                    raise check.wrong(rgba, entries.line_of(word), f"{what}.{word}",
                                      "four numbers from 0 to 1")
                colors[str(word)] = tuple(found)
            return colors
        case "controls":
            entries = check.mapping(value, line, what,
                                    example="{start_button: {starts: heating}}")
            presses = {}
            for sort, press in entries.items():
                where = f"{what}.{sort}"
                spec = check.mapping(press, entries.line_of(sort), where,
                                     ("starts", "stops", "when_closed"),
                                     example="{starts: heating, when_closed: true}")
                if ("starts" in spec) == ("stops" in spec):
                    raise check.fail(spec.line, f"{where} needs one of 'starts' and 'stops' "
                                     "(the state a press of that control starts or stops)")
                state = spec.get("starts", spec.get("stops"))
                if not isinstance(state, str) or not state.isidentifier():
                    raise check.wrong(state, spec.line, where, "the name of a state")
                closed = spec.get("when_closed", False)
                if not isinstance(closed, bool):
                    raise check.wrong(closed, spec.line_of("when_closed"), where,
                                      "true or false")
                presses[str(sort)] = Press(state, "starts" in spec, closed)
            return presses
        case "sized":
            entry = check.mapping(value, line, what, ("size", "mass"), ("size",),
                                  example="{size: [0.8, 0.6, 0.75]}")
            size = numbers(entry["size"], 3)
            if min(size) <= 0:
                raise check.wrong(entry["size"], line, what, "three lengths above 0")
            mass = number(entry.get("mass", 0.0))
            return Sized((size[0], size[1], size[2]), mass)
    raise check.fail(line, f"unknown key {key!r} in section {section!r}")
