"""The GPSR benchmark's judge: hand-made plans judged by what the command asks.

These do not depend on what the planner makes of a command today: the plans are written
here. One small end-to-end sample runs generated commands through the whole benchmark.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from kejia.kb.world import load_world
from kejia.workbench.bench import gpsr_judge as judging
from kejia.workbench.bench import gpsr_plan
from kejia.workbench.bench.suites import find_gpsr
from kejia.workbench.dialogue.outcomes import Clarification

ROOT = Path(__file__).resolve().parent.parent
GPSR = find_gpsr(None) or ROOT.parent / "shared" / "gpsr"
ARENA = ROOT / "examples" / "gpsr_arena"


@pytest.fixture(scope="module")
def layout() -> judging.Layout:
    return gpsr_plan.layout_of(load_world(ARENA))


def wildcard(kind: str, value: str, number: int | None = None, **more: Any) -> dict[str, Any]:
    return {"wildcard": kind, "id": number, "kind": kind, "type": kind, "value": value,
            "obfuscated": False, "in_command": True, **more}


def item(command: str, *wildcards: dict[str, Any], meta: tuple[str, ...] = (),
         grammar: str = "category1") -> dict[str, Any]:
    values: dict[str, list[str]] = {}
    for entry in wildcards:
        values.setdefault(entry["type"], []).append(entry["value"])
    return {"grammar": grammar, "seed": 1, "index": 0, "command": command, "values": values,
            "meta": list(meta), "wildcards": list(wildcards)}


def plan(actions: list[str], final: list[str], states: list[list[str]] | None = None
         ) -> judging.PlanView:
    """A plan whose every step ends in `final` unless `states` says otherwise."""
    return judging.PlanView.of(actions, states or [final] * len(actions), final)


def one(command_item: dict[str, Any], layout: judging.Layout) -> judging.Task:
    found = judging.tasks(command_item, layout)
    assert len(found) == 1, found
    return found[0]


CHIPS = item("Bring me the potato chips", wildcard("object", "potato chips"))


def test_a_delivery_to_me_is_right_only_in_my_hands(layout):
    task = one(CHIPS, layout)
    assert task == judging.Task(judging.TO_USER, things=("potato_chips",), person="user")
    handed = plan(["goto(bookcase)", "pick_up(potato_chips)", "goto(living_room)",
                   "hand_over(potato_chips,user)"], ["holds(with(potato_chips,user))"])
    assert judging.judge(task, handed, layout) is None
    on_a_shelf = plan([], ["holds(on(potato_chips,bookcase))"])  # same room, no steps
    assert judging.judge(task, on_a_shelf, layout) == (
        "potato_chips ends on bookcase, not in user's hands (with(potato_chips,user))")


def test_a_delivery_to_a_named_person_wants_that_person(layout):
    command = item("Grasp the cereal from the dining table and deliver it to Mary at the bed",
                   wildcard("object", "cereal"), wildcard("placement", "dining table", 1),
                   wildcard("name", "Mary"), wildcard("beacon", "bed"))
    task = one(command, layout)
    assert (task.intent, task.person, task.place) == (judging.TO_PERSON, "mary", "bed")
    put_on_the_bed = plan(["put_on(cereal,bed)"], ["holds(on(cereal,bed))"])
    assert "not in mary's hands" in judging.judge(task, put_on_the_bed, layout)
    assert judging.judge(task, plan(["hand_over(cereal,mary)"], ["holds(with(cereal,mary))"]),
                         layout) is None


def test_a_delivery_to_a_described_person_wants_anyone_but_the_user(layout):
    command = item("Take the apple from the desk and deliver it to the person waving in the "
                   "kitchen", wildcard("object", "apple"), wildcard("placement", "desk", 1),
                   wildcard("room", "kitchen"), grammar="category2")
    task = one(command, layout)
    assert (task.intent, task.person) == (judging.TO_PERSON, None)
    assert judging.judge(task, plan([], ["holds(with(apple,user))"]), layout) is not None
    assert judging.judge(task, plan([], ["holds(with(apple,someone_1))"]), layout) is None


def test_a_placement_must_end_on_the_named_furniture(layout):
    command = item("Take the coke and place it on the end table", wildcard("object", "coke"),
                   wildcard("placement", "end table", 2))
    task = one(command, layout)  # "take the coke" only sets up the placement
    assert (task.intent, task.place) == (judging.PLACE, "end_table")
    other_surface = plan(["put_on(coke,bookcase)"], ["holds(on(coke,bookcase))"])
    assert judging.judge(task, other_surface, layout) == "coke ends on bookcase, not on end_table"
    assert judging.judge(task, plan(["put_on(coke,end_table)"], ["holds(on(coke,end_table))"]),
                         layout) is None


def test_telling_a_count_needs_a_look_at_the_placement_first(layout):
    command = item("Tell me how many sausages there are on the cupboard",
                   wildcard("object", "sausages"), wildcard("placement", "cupboard"))
    task = one(command, layout)
    assert task.intent == judging.COUNT
    tell = "tell(user,how_many(sausages,on,cupboard))"
    unseen = plan(["goto(living_room)", tell], [])
    assert judging.judge(task, unseen, layout) == "tells the user without a look at cupboard first"
    looked = plan(["goto(cupboard)", "look(cupboard)", "goto(living_room)", tell], [])
    assert judging.judge(task, looked, layout) is None
    too_late = plan(["goto(living_room)", tell, "goto(cupboard)", "look(cupboard)"], [])
    assert judging.judge(task, too_late, layout) is not None
    assert judging.judge(task, plan(["look(cupboard)"], []), layout) == "no tell(user, …) step"


def test_the_name_of_the_person_in_a_room_needs_a_look_in_that_room(layout):
    command = item("Tell me the name of the person in the bedroom", wildcard("room", "bedroom"))
    task = one(command, layout)
    tell = "tell(user,name(someone_1))"
    assert judging.judge(task, plan(["goto(living_room)", tell], []), layout) is not None
    at_a_place_in_it = plan(["goto(bed)", "look(bed)", "goto(living_room)", tell], [])
    assert judging.judge(task, at_a_place_in_it, layout) is None


def test_answering_someone_at_a_beacon_means_going_there_first(layout):
    command = item("Answer a question to Patricia at the end table",
                   wildcard("name", "Patricia"), wildcard("beacon", "end table", 1))
    task = one(command, layout)
    assert (task.intent, task.person, task.place) == (judging.ANSWER, "patricia", "end_table")
    assert judging.judge(task, plan(["answer(patricia)"], []), layout) == (
        "speaks without going to end_table first")
    assert judging.judge(task, plan(["goto(end_table)", "answer(patricia)"], []), layout) is None
    silent = plan(["goto(end_table)"], [])
    assert judging.judge(task, silent, layout) == "no answer(patricia, …) step"


def test_going_where_the_robot_already_is_needs_no_step(layout):
    task = one(item("Go to the corridor", wildcard("room", "corridor", 1),
                    grammar="category3"), layout)
    there = judging.PlanView.of([], [], ["holds(at(agent,corridor))"])
    assert judging.judge(task, there, layout) is None
    elsewhere = judging.PlanView.of([], [], ["holds(at(agent,kitchen))"])
    assert judging.judge(task, elsewhere, layout) == "no goto(corridor)"


def test_finding_a_category_is_any_member_seen_in_the_room(layout):
    hidden = wildcard("object", "sprite", category="drinks", obfuscated=True)
    command = item("Look for the drinks in the kitchen", hidden, wildcard("room", "kitchen"))
    task = one(command, layout)
    assert task.intent == judging.FIND_OBJECT and "coke" in task.things
    seen = plan(["goto(counter)", "look(counter)"],
                ["holds(seen(coke))", "holds(on(coke,counter))"])
    assert judging.judge(task, seen, layout) is None
    assert judging.judge(task, plan(["goto(kitchen)"], []), layout).startswith("no seen(X)")


def test_a_command_of_several_parts_judges_every_part(layout):
    command = item("Go to the bedroom, find a person, and tell the time",
                   wildcard("room", "bedroom", 1))
    intents = [t.intent for t in judging.tasks(command, layout)]
    assert intents == [judging.GO, judging.FIND_PERSON, judging.SAY]
    spoke_unseen = plan(["goto(bedroom)", "tell(someone_1,time)"], [])
    whys = [judging.judge(t, spoke_unseen, layout) for t in judging.tasks(command, layout)]
    assert whys == [None, "no look at bedroom", None]


def test_category_three_says_which_commands_want_a_question_or_an_error(layout):
    follow = item("Follow Mary", wildcard("name", "Mary", 1), meta=("Mary is at the bed",),
                  grammar="category3")
    assert judging.wanted_outcome(follow) == "question"
    assert one(follow, layout).intent == judging.ASK_BACK
    wrong_kind = item("Guide the knife from the exit to the bed",
                      meta=("Replace knife with Mary",), grammar="category3")
    assert judging.wanted_outcome(wrong_kind) == "error"
    assert judging.wanted_outcome(CHIPS) == "plan"


def test_a_question_back_to_a_complete_command_is_wrong(layout, transformer, monkeypatch):
    asked = Clarification("Which one do you mean by 'the potato chips'?")
    monkeypatch.setattr(gpsr_plan, "plan_request", lambda *args, **kwargs: asked)
    result = gpsr_plan.evaluate(CHIPS, transformer, load_world(ARENA), layout)
    assert not result["right"] and not result["understood"]
    assert result["parts"][0]["why"].startswith("asked back, but the command is complete")


def test_the_second_layout_moves_the_arena_around():
    first, second = (yaml.load((ROOT / "examples" / name / "world.yaml").read_text(),
                               Loader=yaml.BaseLoader)  # strings only: "on" is no boolean
                     for name in ("gpsr_arena", "gpsr_arena_2"))
    assert first["rooms"] == second["rooms"] and first["furniture"] == second["furniture"]
    assert [o["id"] for o in first["objects"]] == [o["id"] for o in second["objects"]]
    assert first["user"] != second["user"]
    assert all("at" in p for p in second["people"])
    assert all(a["on"] != b["on"] for a, b in zip(first["objects"], second["objects"], strict=True))


@pytest.mark.skipif(not (GPSR / "gpsr_gen.py").is_file(), reason="../shared/gpsr not present")
@pytest.mark.slow  # the generator and the planner end to end
def test_a_small_generated_sample_is_judged_and_reported(transformer, monkeypatch):
    monkeypatch.chdir(ROOT)
    result = gpsr_plan.run(GPSR, transformer, seeds=(11,), n=4, layouts=("gpsr_arena",),
                           grammars=("category1",))
    figures = result["layouts"]["gpsr_arena"]["category1"]
    assert figures["commands"] == 4 and sum(r["total"] for r in figures["intents"].values()) >= 4
    for failure in figures["failures"]:
        assert any(part["why"] for part in failure["parts"])
    text = gpsr_plan.report(result, failures=2)
    assert "gpsr_arena · category1: 4 commands" in text and "planning time" in text
    assert gpsr_plan.target_met(result) == (figures["right"] >= 0.99 * figures["judged"])


def test_following_is_judged_by_where_the_command_says_not_by_the_referees_note(layout):
    said = item("Meet Robin at the sink and follow her to the kitchen",
                wildcard("name", "Robin", 1), wildcard("room", "kitchen", 2),
                grammar="category2")
    unsaid = item("Meet Robin at the sink and follow her", wildcard("name", "Robin", 1),
                  {**wildcard("room", "kitchen", 2), "in_command": False},
                  meta=("Follow Robin to the kitchen",), grammar="category2")
    follow = [t for t in judging.tasks(said, layout) if t.intent == judging.FOLLOW]
    assert follow and follow[0].room == "kitchen"
    follow = [t for t in judging.tasks(unsaid, layout) if t.intent == judging.FOLLOW]
    assert follow and follow[0].room is None
    away = plan(["goto(sink)", "follow(robin)"], ["holds(at(robin,away))",
                                                  "holds(at(agent,away))"])
    assert judging.judge(follow[0], away, layout) is None


def test_a_person_the_world_places_needs_no_question_on_the_second_layout(layout):
    follow = item("Follow Jennifer", wildcard("name", "Jennifer", 1),
                  meta=("Jennifer is at the desk",), grammar="category3")
    assert judging.wanted_outcome(follow, layout) == "question"  # the arena places no one
    second = gpsr_plan.layout_of(load_world(ROOT / "examples" / "gpsr_arena_2"))
    assert "jennifer" in second.placed
    assert judging.wanted_outcome(follow, second) == "plan"
    assert one(follow, second).intent == judging.FOLLOW


def test_the_object_beside_a_landmark_is_one_beside_it_not_the_landmark(layout):
    command = item("Bring me the object at the right of the coke from the counter",
                   wildcard("object", "coke"), wildcard("placement", "counter"))
    task = one(command, layout)
    assert "coke" not in task.things and task.things  # right of the coke on the counter
    where, at = layout.positions["coke"]
    assert all(layout.positions[t][0] == where and layout.positions[t][1] > at
               for t in task.things)
    handed_coke = plan(["goto(counter)", "pick_up(coke)", "goto(living_room)",
                        "hand_over(coke,user)"], ["holds(with(coke,user))"])
    assert judging.judge(task, handed_coke, layout) is not None


def test_gpsr_plan_runs_only_the_grammar_asked_for(monkeypatch, tmp_path, capsys):
    from kejia.workbench import cli

    (tmp_path / "gpsr_gen.py").write_text("")
    asked = []

    def run(folder, transformer, seeds, n, layouts=gpsr_plan.LAYOUTS,
            grammars=gpsr_plan.GRAMMARS, examples=Path("examples")):
        asked.append(grammars)
        return {"seeds": list(seeds), "per_seed": n, "layouts": {}, "targets": {},
                "time_targets": {}}

    monkeypatch.setattr(gpsr_plan, "run", run)
    with pytest.raises(SystemExit):
        cli.main(["bench", "gpsr-plan", "--gpsr", str(tmp_path), "--grammar", "category1"])
    with pytest.raises(SystemExit):
        cli.main(["bench", "gpsr-plan", "--gpsr", str(tmp_path)])
    assert asked == [("category1",), gpsr_plan.GRAMMARS]
