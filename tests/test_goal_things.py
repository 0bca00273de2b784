"""How many things a goal wants moved, as `auto` counts them to choose the planner.

A goal over "the person in the kitchen" wants that one person told, not every person:
the time-0 condition (samelocation, a derived fluent) binds the want (compose.goal_topics
with derived_now, read by hier_compile.wanted_rules).
"""

from __future__ import annotations

from pathlib import Path

from kejia.kb.world import load_world
from kejia.planner.hier_compile import wanted_rules
from kejia.planner.hierarchical import goal_things
from kejia.planner.substrate import default_substrate
from kejia.transform.engine import Transformer
from kejia.transform.ruleset import load_rules
from kejia.workbench.dialogue.request import Understood, understand

ARENA = Path(__file__).resolve().parents[1] / "examples" / "gpsr_arena_2"


def _understood(task: str) -> Understood:
    found = understand(Transformer(load_rules()), load_world(ARENA), task)
    assert isinstance(found, Understood)
    return found


def test_the_person_in_a_room_is_one_thing_wanted_not_every_person():
    found = _understood("Tell me the name of the person in the kitchen")
    substrate = default_substrate()
    people = sum(kind == "person" for kind in found.world.things.values())
    assert people > 5
    assert goal_things(found.world, found.parts(), found.translations, substrate) == 1
    wants = [r for r in wanted_rules(found.translations, substrate)
             if r.startswith("kejia_wanted_told")]
    assert wants and all("samelocation" in r for r in wants)


def test_a_short_task_about_the_person_in_a_room_is_not_tried_hierarchically(monkeypatch):
    from kejia.planner import hierarchical
    from kejia.planner.outcomes import Plan
    from kejia.workbench.dialogue.request import plan_request

    tried = []
    monkeypatch.setattr(hierarchical.HierarchicalPlanner, "plan",
                        lambda self: tried.append(1))
    found = plan_request(Transformer(load_rules()), load_world(ARENA),
                         "Tell me the name of the person in the kitchen", max_steps=12)
    assert isinstance(found, Plan) and found.method == "flat" and tried == []
    assert found.steps[-1].action.startswith("tell(user,name(")
