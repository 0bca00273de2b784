"""``kejia read``: learning from a manual, sentence by sentence (issue 12).

The manual is examples/microwave/manual.txt: a real appliance's manual, most of whose lines
are not about the task; its world is examples/microwave/breakfast.yaml.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kejia.workbench.cli import main

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "microwave"
WORLD = str(EXAMPLE / "breakfast.yaml")
MANUAL = EXAMPLE / "manual.txt"
START = ("If you press the start button when the door of the microwave is closed, the "
         "microwave will heat.")


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as exited:
        main(list(argv))
    out, err = capsys.readouterr()
    return int(exited.value.code), out, err


def read(capsys: pytest.CaptureFixture[str], kb: Path, manual: Path, *more: str
         ) -> tuple[int, dict]:
    code, out, _ = run(capsys, "read", "--json", "--kb", str(kb), "--world", WORLD,
                       str(manual), *more)
    return code, json.loads(out)


def test_the_manual_teaches_its_lines_about_the_buttons_and_heating(capsys, tmp_path):
    code, reading = read(capsys, tmp_path / "kb", MANUAL)
    assert code == 0 and reading["schema"] == 1
    lines = MANUAL.read_text(encoding="utf-8").splitlines()
    learned = {x["line"]: x["text"] for x in reading["learned"]}
    # the lines are found by their words, not by the reader's numbers
    about = {n for n, line in enumerate(lines, 1) if any(w in line for w in (
        "press the start button when", "pause button stops", "only if the microwave",
        "becomes hot", "Do not open the microwave", "To heat food:"))}
    assert set(learned) == about and len(about) == 6
    assert learned[min(about)].startswith("Do not open the microwave")
    assert reading["counts"] == {"learned": 6, "review": len(reading["review"]), "refused": 0}


def test_no_line_with_words_is_dropped_silently(capsys, tmp_path):
    _, reading = read(capsys, tmp_path / "kb", MANUAL)
    lines = MANUAL.read_text(encoding="utf-8").splitlines()
    accounted = {x["line"] for x in reading["learned"]} | {x["line"] for x in reading["review"]}
    accounted |= {n for x in reading["review"] + reading["learned"] for n in x.get("lines", [])}
    worded = {n for n, line in enumerate(lines, 1)
              if any(c.isalnum() for c in line) and not set(line.strip()) <= set("|-: ")}
    # a wrapped line goes with the one before it (line 4 goes on on line 5)
    assert worded - accounted == {5}
    assert all(x["reason"] for x in reading["review"])
    reasons = {x["line"]: x["reason"] for x in reading["review"]}
    operate = next(n for n, line in enumerate(lines, 1) if "operate" in line)
    assert "unknown word 'operate'" in reasons[operate]
    power = next(n for n, line in enumerate(lines, 1) if "Power supply" in line)
    assert "specification" in reasons[power]


def test_the_heating_procedure_is_learned_as_one_sentence_and_its_steps_not_carried_out(
        capsys, tmp_path):
    kb = tmp_path / "kb"
    _, reading = read(capsys, kb, MANUAL)
    lines = MANUAL.read_text(encoding="utf-8").splitlines()
    heading = next(n for n, line in enumerate(lines, 1) if line == "To heat food:")
    procedure = [x for x in reading["learned"] if x["kind"] == "procedure"]
    assert [x["line"] for x in procedure] == [heading]
    assert procedure[0]["text"] == ("To heat food, open the door of the microwave, put the "
                                    "food in the microwave, close the door and press the "
                                    "start button.")
    assert procedure[0]["lines"] == [heading + 2, heading + 3, heading + 4, heading + 5]
    assert procedure[0]["rules"][0].startswith(
        "procedure(heat(X),steps(open(Y),put_in(X,Z),close(Y),push(U)),achieves(hot(X))) :-")
    _, shown, _ = run(capsys, "kb", "show", "--kb", str(kb))
    assert "To heat food, open the door" in shown and f"manual.txt:{heading}" in shown
    assert "steps(open(Y),put_in(X,Z),close(Y),push(U))" in shown
    assert "Press the start button." not in shown


def test_after_reading_the_breakfast_is_planned_and_why_cites_the_manual(capsys, tmp_path):
    kb = str(tmp_path / "kb")
    code, out, _ = run(capsys, "ask", "--json", "--kb", kb, "--world", WORLD,
                       "Heat the milk and bring it to me.")
    assert code == 1 and json.loads(out)["kind"] == "infeasible"
    code, _, _ = run(capsys, "read", "--kb", kb, str(MANUAL))
    assert code == 0
    code, out, _ = run(capsys, "ask", "--kb", kb, "Heat the milk and bring it to me.", "Why?")
    assert code == 0
    line = next(n for n, text in enumerate(MANUAL.read_text(encoding="utf-8").splitlines(), 1)
                if "press the start button when" in text)
    assert f"{START}  (manual.txt:{line})" in out
    assert "push(pause_cancel_button)" in out


def test_the_kb_records_where_each_sentence_was_read(capsys, tmp_path):
    kb = tmp_path / "kb"
    read(capsys, kb, MANUAL)
    _, shown, _ = run(capsys, "kb", "show", "--kb", str(kb))
    assert "read from manual.txt:" in shown
    _, out, _ = run(capsys, "kb", "show", "--json", "--kb", str(kb))
    sentences = json.loads(out)["sentences"]
    assert all(s["from"].startswith("manual.txt:") for s in sentences)
    # a sentence taught, not read, has no such field (and older KBs have none either)
    run(capsys, "teach", "--kb", str(kb), "Nothing may fall.")
    _, out, _ = run(capsys, "kb", "show", "--json", "--kb", str(kb))
    assert "from" not in json.loads(out)["sentences"][-1]


def test_a_dry_run_shows_what_would_be_learned_and_changes_nothing(capsys, tmp_path):
    kb = tmp_path / "kb"
    run(capsys, "teach", "--kb", str(kb), "--world", WORLD, "Nothing may fall.")
    before = (kb / "knowledge.yaml").read_bytes()
    code, reading = read(capsys, kb, MANUAL, "--dry-run")
    assert code == 0 and reading["dry_run"] and len(reading["learned"]) == 6
    assert (kb / "knowledge.yaml").read_bytes() == before
    code, out, _ = run(capsys, "read", "--dry-run", "--kb", str(tmp_path / "new"), "--world",
                       WORLD, str(MANUAL))
    assert code == 0 and "Would learn" in out and not (tmp_path / "new").exists()


def test_a_manual_is_read_not_obeyed(capsys, tmp_path):
    manual = tmp_path / "manual.md"
    manual.write_text("Nothing may fall.\n\nUndo.\n- Forget that nothing may fall.\n"
                      "Put the milk in the microwave.\n", encoding="utf-8")
    code, reading = read(capsys, tmp_path / "kb", manual)
    assert code == 0 and [x["text"] for x in reading["learned"]] == ["Nothing may fall."]
    reasons = {x["line"]: x["reason"] for x in reading["review"]}
    assert "read, not obeyed" in reasons[3] and "read, not obeyed" in reasons[4]
    assert "kejia ask" in reasons[5]  # a task: kejia teach's own refusal


def test_markdown_structure_wrapped_lines_and_sentences_sharing_a_line(capsys, tmp_path):
    manual = tmp_path / "manual.md"
    manual.write_text("Buttons\n=======\n\n* If you press the start button when the door of\n"
                      "  the microwave is closed, the microwave will heat. Pressing the pause "
                      "button stops the heating.\n", encoding="utf-8")
    code, reading = read(capsys, tmp_path / "kb", manual)
    assert code == 0
    assert [(x["line"], x["text"]) for x in reading["learned"]] == [
        (4, START), (4, "Pressing the pause button stops the heating.")]
    assert [(x["line"], x["kind"]) for x in reading["review"]] == [(1, "heading")]


def test_a_contradiction_is_refused_and_listed(capsys, tmp_path):
    manual = tmp_path / "manual.txt"
    manual.write_text("The milk is on the counter.\nThe milk is not on the counter.\n",
                      encoding="utf-8")
    code, reading = read(capsys, tmp_path / "kb", manual)
    assert code == 1 and reading["counts"]["refused"] == 1
    assert [x["line"] for x in reading["learned"]] == [1]
    assert reading["review"][0]["line"] == 2


@pytest.mark.parametrize(("content", "says"), [
    (b"Nothing may fall.\n\x00\x01\x02binary\n", "manual.bin:2: not text"),
    (b"Nothing may fall.\nthe caf\xe9\n", "manual.bin:2: not UTF-8"),
    (b"Nothing may fall.\n" + b"a" * (1 << 20) + b"\n", "manual.bin:2: the line is longer"),
])
def test_a_bad_file_is_refused_with_its_line_and_the_kb_untouched(capsys, tmp_path, content,
                                                                  says):
    manual = tmp_path / "manual.bin"
    manual.write_bytes(content)
    code, out, err = run(capsys, "read", "--kb", str(tmp_path / "kb"), "--world", WORLD,
                         str(manual))
    assert code == 2 and says in err and "Traceback" not in err and not out
    assert not (tmp_path / "kb").exists()


def test_a_missing_file_is_bad_input(capsys, tmp_path):
    code, _, err = run(capsys, "read", "--kb", str(tmp_path / "kb"), str(tmp_path / "no.txt"))
    assert code == 2 and "no such file" in err


def test_a_guide_written_otherwise_reads_to_the_same_plan(capsys, tmp_path):
    # quick_start.md: Markdown, other sections first, other wording, wrapped lines
    plans = []
    for manual in (MANUAL, EXAMPLE / "quick_start.md"):
        kb = str(tmp_path / manual.stem)
        code, reading = read(capsys, Path(kb), manual)
        assert code == 0 and len(reading["learned"]) >= 4
        code, out, _ = run(capsys, "ask", "--json", "--kb", kb,
                           "Heat the milk and bring it to me.")
        assert code == 0
        plans.append([step["action"] for step in json.loads(out)["outcome"]["steps"]])
    assert plans[0] == plans[1] and "push(pause_cancel_button)" in plans[0]


def test_numbered_tasks_under_a_heading_are_a_procedure_numbered_parts_are_not(
        capsys, tmp_path):
    manual = tmp_path / "manual.md"
    manual.write_text("Heating\n-------\n\n1. Open the door of the microwave.\n"
                      "2. Close the door.\n\nParts\n-----\n1. Door with safety interlock\n"
                      "2. Food in the microwave becomes hot while the microwave is heating.\n",
                      encoding="utf-8")
    code, reading = read(capsys, tmp_path / "kb", manual)
    assert code == 0
    # "Heating, open the door … and close the door." is no procedure of the LSNL ('To')
    assert [(x["line"], x["kind"]) for x in reading["review"]] == [
        (1, "procedure"), (7, "heading"), (9, "step")]
    assert reading["review"][0]["lines"] == [4, 5]
    assert reading["review"][0]["text"] == ("Heating, open the door of the microwave and "
                                           "close the door.")
    assert [x["line"] for x in reading["learned"]] == [10]


def _knowledge(capsys: pytest.CaptureFixture[str], kb: str) -> set[str]:
    """Every rule the KB holds, each once (frame axioms come with several sentences)."""
    _, out, _ = run(capsys, "kb", "show", "--json", "--kb", kb)
    return {rule["asp"] for s in json.loads(out)["sentences"] for rule in s["rules"]}


def test_a_manual_written_differently_reads_to_the_same_knowledge_and_plan(capsys, tmp_path):
    # manual_b.md: Markdown headings, the sections in another order, bold labels in a
    # bulleted list of buttons, a block quote, "How to heat food" with "Step 1:", other
    # wordings ("the oven", "Press the pause button to stop heating.", "Do not open the
    # door of the oven while …", "Never open …"), and more lines about other things
    from kejia.transform.canonical import same_program

    other = EXAMPLE / "manual_b.md"
    assert len(other.read_text(encoding="utf-8").splitlines()) > len(
        MANUAL.read_text(encoding="utf-8").splitlines())
    knowledge, plans, counts = [], [], []
    for manual in (MANUAL, other):
        kb = str(tmp_path / manual.stem)
        code, reading = read(capsys, Path(kb), manual)
        assert code == 0
        counts.append(reading["counts"])
        knowledge.append(_knowledge(capsys, kb))
        code, out, _ = run(capsys, "ask", "--json", "--kb", kb,
                           "Heat the milk and bring it to me.")
        assert code == 0
        plans.append([step["action"] for step in json.loads(out)["outcome"]["steps"]])
    assert same_program("\n".join(sorted(knowledge[0])), "\n".join(sorted(knowledge[1])))
    assert plans[0] == plans[1] and "push(pause_cancel_button)" in plans[0]
    assert counts[1]["learned"] == 6 and counts[1]["review"] > counts[0]["review"]


def test_markdown_bold_labels_and_block_quotes(capsys, tmp_path):
    manual = tmp_path / "manual.md"
    manual.write_text("* **Pause/Cancel.** Pressing the pause button stops the heating.\n"
                      "> Note: Nothing may fall.\n"
                      "**The oven does not start.** Check the plug.\n", encoding="utf-8")
    code, reading = read(capsys, tmp_path / "kb", manual)
    assert code == 0
    # a short label names the button, as a table's name cell; a label that is a sentence
    # is read (and listed) as one
    assert [(x["line"], x["text"]) for x in reading["learned"]] == [
        (1, "Pressing the pause button stops the heating."), (2, "Nothing may fall.")]
    assert [(x["line"], x["text"]) for x in reading["review"]] == [
        (3, "The oven does not start."), (3, "Check the plug.")]


def test_read_starts_a_new_kb_on_the_world_given(capsys, tmp_path):
    kb = str(tmp_path / "kb")
    code, reading = read(capsys, Path(kb), MANUAL)  # --world breakfast.yaml
    assert code == 0 and reading["world"].endswith("breakfast.yaml")
    # the KB is the breakfast's: asking with its world again is no conflict
    code, out, err = run(capsys, "ask", "--json", "--kb", kb, "--world", WORLD,
                         "Heat the milk and bring it to me.")
    assert code == 0 and json.loads(out)["kind"] == "plan" and not err


def test_read_without_a_world_says_the_new_kb_is_on_the_default_one(capsys, tmp_path):
    kb = str(tmp_path / "kb")
    code, out, err = run(capsys, "read", "--kb", kb, str(MANUAL))
    assert code == 0 and "learned 6 sentences" in out
    assert "started on the default world (balance.yaml)" in err and "--world WORLD" in err
    # read again (the KB exists now): no note; with another world: what to do instead
    code, _, err = run(capsys, "read", "--kb", kb, str(MANUAL))
    assert code == 0 and "default world" not in err
    code, out, err = run(capsys, "read", "--kb", kb, "--world", WORLD, str(MANUAL))
    assert code == 2 and not out and "Traceback" not in err
    assert "keeps its world" in err and f"kejia read --kb NEW_DIR --world {WORLD}" in err


KETTLE = EXAMPLE.parent / "kettle"


def test_a_second_appliance_is_learned_with_its_words_alone(capsys, tmp_path):
    # the kettle's words are a lexicon file and nothing else (no rules, no templates)
    import yaml

    words = yaml.safe_load((EXAMPLE.parent.parent / "rules" / "lexicon" / "kettle.yaml")
                           .read_text(encoding="utf-8"))
    assert set(words) == {"lexicon", "nouns", "adjectives", "verbs"}
    kb = str(tmp_path / "kb")
    task = "Boil the water and bring it to me."
    code, out, _ = run(capsys, "ask", "--json", "--kb", kb, "--world",
                       str(KETTLE / "world.yaml"), task)
    assert code == 1 and json.loads(out)["kind"] == "infeasible"
    code, out, _ = run(capsys, "read", "--json", "--kb", kb, str(KETTLE / "manual.txt"))
    reading = json.loads(out)
    assert code == 0 and reading["counts"]["learned"] == 6
    assert [x["kind"] for x in reading["learned"]].count("procedure") == 1
    code, out, _ = run(capsys, "ask", "--json", "--kb", kb, task)
    assert code == 0
    steps = [step["action"] for step in json.loads(out)["outcome"]["steps"]]
    # the switch pressed to boil, and again to stop before the lid may be opened
    assert steps == ["goto(counter1)", "open(kettle_lid)", "pick_up(water1)",
                     "put_in(water1,kettle1)", "close(kettle_lid)", "push(kettle_switch)",
                     "push(kettle_switch)", "open(kettle_lid)", "pick_up(water1)",
                     "goto(living_room)", "hand_over(water1,user)"]


@pytest.mark.parametrize("heading", ["Steps to heat food:", "## Steps to heat food",
                                     "How to heat food:"])
def test_a_heading_naming_the_steps_of_a_task_is_a_procedure(capsys, tmp_path, heading):
    # as 加热食物的步骤： in a Chinese manual; "Heating" stays for review (the test above)
    manual = tmp_path / "manual.md"
    manual.write_text(f"{heading}\n\n1. Open the door of the microwave.\n"
                      "2. Put the food in the microwave.\n3. Close the door.\n",
                      encoding="utf-8")
    code, reading = read(capsys, tmp_path / "kb", manual)
    assert code == 0
    assert [(x["line"], x["text"]) for x in reading["learned"]] == [
        (1, "To heat food, open the door of the microwave, put the food in the microwave "
            "and close the door.")]
    assert reading["review"] == []


def test_a_dry_run_for_another_world_names_the_users_kb_not_its_copy(capsys, tmp_path):
    kb = tmp_path / "kb"
    code, _ = read(capsys, kb, MANUAL)  # a KB on the breakfast world
    assert code == 0
    code, _, err = run(capsys, "read", "--dry-run", "--kb", str(kb), "--world",
                       "examples/two_beers", str(MANUAL))
    assert code == 2
    assert f"{kb} was started with the world" in err and "kejia-read-" not in err
