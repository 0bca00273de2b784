"""Generated planning families for ``kejia bench planning``: household worlds and gripper.

Each instance is a world file (schema 1) and its task in sentences the workbench reads
today: "Put cup1 on shelf3 and put book2 on table1." (each thing named by its id, so the
goal is one conjunction). The world gives each thing out of place the place it belongs
(``belongs:``), so "Put each thing where it belongs." (`TIDY`) is the same task said for
all of them. Generation is deterministic in its seed.

- household: N rooms joined by doors in a chain or a tree (some doors closed), a table
  and a shelf in each room, K things out of place, each to be put where it belongs (a
  piece of furniture in another room), 1 or 2 hands; optionally S of them with something
  lying on top (a magazine on the book, a napkin on the cup) that belongs on the
  furniture below: it is lifted off and put there first (a pick up and a put on more);
- cluttered: a household task of two things in a home with many more things that the
  task does not mention (relevance: they should cost next to nothing);
- gripper: balls on a table in one room, to be carried to the table of the other, two
  hands (the IPC domain: 3n - 1 steps for n balls, n even; 3n for n odd).
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from pathlib import Path

SORTS = ("cup", "book", "can", "bottle")
ON_TOP = ("magazine", "napkin", "letter", "towel")  # what lies on a thing, and stays
TIDY = "Put each thing where it belongs."  # every instance's goal, said for all its things
CLOSED = 0.3  # the chance that a door starts closed


@dataclass(frozen=True)
class Instance:
    """One planning problem: a world file's text, its task, and what it is made of."""

    name: str
    family: str
    world: str
    task: str
    goals: tuple[tuple[str, str], ...]  # (thing, the furniture it belongs on)
    size: dict[str, int] = field(default_factory=dict)
    optimal: int | None = None  # the optimal plan length, where the family knows it

    def write(self, folder: Path) -> Path:
        """Write the world file into `folder`; its path."""
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / f"{self.name}.yaml"
        path.write_text(self.world, encoding="utf-8")
        return path


def task_sentence(goals: tuple[tuple[str, str], ...]) -> str:
    """The task of the goals, in order: "Put a on b and put c on d."."""
    clauses = [f"put {thing} on {place}" for thing, place in goals]
    text = " and ".join(clauses)
    return text[:1].upper() + text[1:] + "."


def _doors(rooms: list[str], shape: str) -> list[tuple[str, str]]:
    if shape == "chain":
        return [(rooms[i - 1], rooms[i]) for i in range(1, len(rooms))]
    if shape == "tree":  # room i hangs off room (i - 1) // 2, a binary tree from room1
        return [(rooms[(i - 1) // 2], rooms[i]) for i in range(1, len(rooms))]
    raise ValueError(f"unknown shape {shape!r}: chain or tree")


def _furniture(rooms: list[str]) -> list[tuple[str, str, str]]:
    """(id, sort, room) of each piece of furniture: a table and a shelf in every room."""
    return [(f"{sort}{room[4:]}", sort, room) for room in rooms for sort in ("table", "shelf")]


def household(rooms: int, things: int, hands: int = 1, shape: str = "chain",
              closed: float = CLOSED, seed: int = 1, stacked: int = 0,
              optimal: int | None = None) -> Instance:
    """A home of `rooms` rooms with `things` things out of place.

    `stacked` of them (chosen by the seed) have something lying on top that belongs on
    the furniture they stand on: pick_up needs nothing on the thing (household.lp), so
    it is lifted off and put there first, two steps at the same spot. Each is a goal of
    its own, so the delete relaxation counts both steps (of a thing only moved aside it
    counts the pick up alone, and Fast Downward's A*+LM-cut needed 80 s for two such).
    `optimal`: the optimum where a planner proved it (the suite's 47-step home, by Fast
    Downward A*+LM-cut), for the table when none is run.
    """
    if not 0 <= stacked <= things:
        raise ValueError(f"stacked is between 0 and the {things} things, not {stacked}")
    rng = random.Random(seed)
    names = [f"room{i}" for i in range(1, rooms + 1)]
    doors = _doors(names, shape)
    pieces = _furniture(names)
    furniture = [piece for piece, _, _ in pieces]
    room_of = {piece: room for piece, _, room in pieces}
    lines = ["schema: 1", f"rooms: [{', '.join(names)}]", "doors:"]
    lines += [f"  - {{between: [{a}, {b}]" + (", closed: true}" if rng.random() < closed
                                               else "}") for a, b in doors]
    lines += [f"robot: {{at: room1, hands: {hands}}}", "user: {at: room1}", "furniture:"]
    lines += [f"  - {{id: {piece}, sort: {sort}, at: {room}}}" for piece, sort, room in pieces]
    lines.append("objects:")
    goals, starts = [], []
    for k in range(1, things + 1):
        sort = SORTS[(k - 1) % len(SORTS)]
        thing = f"{sort}{k}"
        start = rng.choice(furniture)
        target = rng.choice([f for f in furniture if room_of[f] != room_of[start]])
        lines.append(f"  - {{id: {thing}, sort: {sort}, on: {start}, belongs: {target}}}")
        goals.append((thing, target))
        starts.append(start)
    # drawn after everything else, so that a home without stacks is as it always was
    under = sorted(rng.sample(range(things), stacked)) if stacked else []
    for number, k in enumerate(under, 1):
        sort, below = ON_TOP[(number - 1) % len(ON_TOP)], starts[k]
        lines.append(f"  - {{id: {sort}{number}, sort: {sort}, on: {goals[k][0]}, "
                     f"belongs: {below}}}")
        goals.append((f"{sort}{number}", below))
    name = f"household-{shape}-r{rooms}-k{things}-h{hands}" \
        + (f"-t{stacked}" if stacked else "") \
        + (f"-c{round(100 * closed)}" if closed != CLOSED else "") + f"-s{seed}"
    size = {"rooms": rooms, "things": things, "hands": hands} \
        | ({"stacked": stacked} if stacked else {})
    return Instance(name, "household", "\n".join(lines) + "\n", task_sentence(tuple(goals)),
                    tuple(goals), size, optimal)


def cluttered(unrelated: int, rooms: int = 4, seed: int = 1) -> Instance:
    """``household(rooms, 2)`` with `unrelated` more things, which the task does not mention.

    They stand on the furniture in turn, none on a thing of the task (nothing is in its
    way) and none with a place it belongs: the task and its plans are those of the home
    without them, so only the cost of ignoring them differs.
    """
    home = household(rooms, 2, seed=seed)
    furniture = [piece for piece, _, _ in _furniture([f"room{i}" for i in range(1, rooms + 1)])]
    extra = [f"  - {{id: thing{i}, sort: {SORTS[i % len(SORTS)]}, "
             f"on: {furniture[i % len(furniture)]}}}" for i in range(1, unrelated + 1)]
    return Instance(f"household-cluttered-r{rooms}-k2-u{unrelated}-s{seed}", "cluttered",
                    home.world + "".join(f"{line}\n" for line in extra), home.task, home.goals,
                    {**home.size, "unrelated": unrelated})


def gripper(balls: int) -> Instance:
    """Gripper: `balls` balls from the table of room a to the table of room b."""
    lines = ["schema: 1", "rooms: [rooma, roomb]", "doors:", "  - {between: [rooma, roomb]}",
             "robot: {at: tablea, hands: 2}", "user: {at: rooma}", "furniture:",
             "  - {id: tablea, sort: table, at: rooma}", "  - {id: tableb, sort: table, at: roomb}",
             "objects:"]
    lines += [f"  - {{id: ball{i}, sort: ball, on: tablea, belongs: tableb}}"
              for i in range(1, balls + 1)]
    goals = tuple((f"ball{i}", "tableb") for i in range(1, balls + 1))
    # Two at a time: pick, pick, goto, put, put, and back for the next two; an odd ball
    # out goes alone (pick, goto, put). Each ball needs its pick and put, and each trip
    # across carries at most two, with a way back between trips: nothing shorter exists.
    optimal = 3 * balls - 1 if balls % 2 == 0 else 3 * balls
    return Instance(f"gripper-b{balls}", "gripper", "\n".join(lines) + "\n",
                    task_sentence(goals), goals, {"balls": balls}, optimal)


def suite(quick: bool = False) -> list[Instance]:
    """The benchmark's instances, smallest first; `quick`: a few small ones for CI."""
    if quick:
        return [household(3, 2), household(4, 3, shape="tree"), gripper(2), gripper(4)]
    return [household(4, 2), household(4, 4, shape="tree"), household(6, 4),
            household(8, 6), household(8, 8), household(8, 8, hands=2),
            # The paper's "clean the house" size: 8 rooms, 8 things out of place, 1 hand,
            # 47 steps optimal (flat, the paper's planner took 25 hours). With 7 doors and
            # 4 steps a thing, 8 things stay under 40; 6 of them under something that
            # belongs on their furniture make it 47 (Fast Downward A*+LM-cut proved it on
            # this home's `kejia export pddl`: 48 s CPU on a loaded machine).
            household(8, 8, closed=0.7, seed=1, stacked=6, optimal=47),
            household(12, 12, shape="tree"), household(16, 16, shape="tree", hands=2),
            gripper(4), gripper(8), gripper(12), gripper(16), gripper(20),
            # relevance: the same two-thing task among 10, then 1,000 unrelated things
            cluttered(10), cluttered(1000)]
