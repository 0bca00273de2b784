"""The knowledge base folder: atomic files, history, format version, export, the CLI verbs."""

from __future__ import annotations

import contextlib
import io
import json
import os
import subprocess
import sys
from pathlib import Path
from unittest import mock

import clingo
import pytest

from kejia.kb.atomic import TEMP_SUFFIX, write_atomic
from kejia.kb.store import KnowledgeBaseError, open_kb
from kejia.workbench.cli import main
from kejia.workbench.dialogue.session import builtin_world

RULE = ("An object will fall if it is on the sticking-out end of a board and there is nothing "
        "on the other end of the board.")


def kejia(*args: str, kb: Path, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    """Run the CLI's main() in this process (a subprocess per call costs a second each)."""
    out, err = io.StringIO(), io.StringIO()
    with mock.patch.dict(os.environ, {"KEJIA_KB": str(kb)}), contextlib.chdir(cwd or Path.cwd()), \
            contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), \
            pytest.raises(SystemExit) as exited:
        main(list(args))
    return subprocess.CompletedProcess(list(args), int(exited.value.code or 0), out.getvalue(),
                                       err.getvalue())


def test_write_atomic_replaces_the_whole_file_and_leaves_no_temp_file(tmp_path: Path) -> None:
    path = tmp_path / "f.yaml"
    write_atomic(path, "old\n")
    write_atomic(path, "new\n")
    assert path.read_text() == "new\n"
    assert [p.name for p in tmp_path.iterdir()] == ["f.yaml"]


def test_opening_sweeps_stray_temp_files_and_keeps_the_knowledge(tmp_path: Path) -> None:
    kb = open_kb(tmp_path / "kb", None, builtin_world())
    kb.add("Nothing may fall.", "conditional/rule", [], {})
    kb.close()
    stray = tmp_path / "kb" / f".knowledge.yaml.abc{TEMP_SUFFIX}"
    stray.write_text("half a file")
    kb = open_kb(tmp_path / "kb", None, builtin_world())
    assert not stray.exists()
    assert [e.text for e in kb.active] == ["Nothing may fall."]
    kb.close()


def test_a_torn_last_history_line_is_skipped(tmp_path: Path) -> None:
    kb = open_kb(tmp_path / "kb", None, builtin_world())
    kb.add("Nothing may fall.", "conditional/rule", [], {})
    with open(tmp_path / "kb" / "history.jsonl", "a") as log:
        log.write('{"time": "2026-')
    assert [e["event"] for e in kb.history()] == ["create", "teach"]
    kb.close()


def test_the_folder_is_held_by_one_process_at_a_time(tmp_path: Path) -> None:
    kb = open_kb(tmp_path / "kb", None, builtin_world())
    with pytest.raises(KnowledgeBaseError, match="open in another kejia"):
        open_kb(tmp_path / "kb", None, builtin_world())
    kb.close()
    open_kb(tmp_path / "kb", None, builtin_world()).close()


@pytest.mark.parametrize("edit, message", [
    (lambda t: t.replace("format_version: 2", "format_version: 7"),
     "knowledge.yaml:3: format_version 7: written by a newer kejia"),
    (lambda t: t.replace("status: active", "status: maybe"), "knowledge.yaml:9: a sentence"),
    (lambda t: t.replace("asp: :- holds(falling(X),T).", "asp: '#script (python) x #end.'"),
     "sentence 1 ('Nothing may fall.'): stored rules hold no directives"),
    (lambda t: t.replace("asp: :- holds(falling(X),T).", "asp: '#include \"/etc/x.lp\".'"),
     "stored rules hold no directives"),
    (lambda t: t.replace("asp: :- holds(falling(X),T).", "asp: 'p(@f(1)).'"),
     "stored rules hold no directives, strings or '@' calls"),
    (lambda t: t.replace("asp: :- holds(falling(X),T).", "asp: 'p :- q(X). r.'"),
     "each stored rule is one plain ASP rule"),
    (lambda t: t.replace("  versions:", "  placements:\n  - {thing: 'red_can),0). #include \"x"
                         ".lp\". p(a', relation: 'on', place: table1}\n  versions:"),
     "a placement's thing, place and sorts are ids"),
    (lambda t: t.replace("  versions:", "  placements: [{thing: teapot, relation: 'on', "
                         "place: table1}]\n  versions:"), "places 'teapot', which is not"),
    (lambda t: t.replace("  rules:\n", "  rules: 5\n  old_rules:\n"), "'rules' is a list"),
    (lambda t: t.replace("before: new", "before: bogus"), "a change needs the 'id'"),
    (lambda t: t + "\n  - [", "knowledge.yaml:"),
])
def test_a_damaged_knowledge_file_is_reported_with_its_line(tmp_path: Path, edit, message) -> None:
    folder = tmp_path / "kb"
    assert kejia("teach", "Nothing may fall.", kb=folder).returncode == 0
    path = folder / "knowledge.yaml"
    path.write_text(edit(path.read_text()))
    result = kejia("ask", "Put the green can on the table.", kb=folder)
    assert result.returncode == 2, result.stderr
    assert message in result.stderr and "Traceback" not in result.stderr


def test_a_damaged_dialogue_file_only_loses_the_pending_question(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    kejia("teach", "Nothing may fall.", kb=folder)
    for damaged in ("last: 5\n", "last: {kind: task}\npending: 5\n", "[unclosed\n",
                    "last: {kind: refused, because: 5}\n"):
        (folder / "dialogue.yaml").write_text(damaged)
        result = kejia("ask", "Why?", kb=folder)
        assert result.returncode == 1 and "nothing to explain yet" in result.stdout, damaged


def test_next_id_never_repeats_an_id(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    kejia("teach", "Nothing may fall.", kb=folder)
    path = folder / "knowledge.yaml"
    path.write_text(path.read_text().replace("next_id: 2", "next_id: 1"))
    assert kejia("teach", "The door is not open.", kb=folder).returncode == 0
    shown = json.loads(kejia("kb", "show", "--json", kb=folder).stdout)
    assert [s["id"] for s in shown["sentences"]] == [1, 2]


def test_an_event_after_a_torn_history_line_is_kept(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    kejia("teach", "Nothing may fall.", kb=folder)
    with open(folder / "history.jsonl", "a") as log:
        log.write('{"time": "2026-')
    kejia("teach", "The door is not open.", kb=folder)
    history = json.loads(kejia("kb", "history", "--json", kb=folder).stdout)
    assert [e["event"] for e in history] == ["create", "teach", "teach"]


@pytest.mark.parametrize("args, message", [
    (["kb", "show", "--kb", "{tmp}/afile/sub"], "cannot make the KB folder"),
    (["kb", "export", "-o", "{tmp}/no/such/dir/kb.lp"], "cannot write"),
    (["kb", "export", "-o", "{tmp}"], "cannot write"),
    (["kb", "forget", "²"], "no taught sentence reads"),
    (["kb", "forget"], "needs a sentence id"),
])
def test_bad_paths_and_arguments_are_exit_2(tmp_path: Path, args: list[str], message: str) -> None:
    (tmp_path / "afile").write_text("")
    result = kejia(*(a.replace("{tmp}", str(tmp_path)) for a in args), kb=tmp_path / "kb")
    assert result.returncode == 2, result.stderr
    assert message in result.stderr and "Traceback" not in result.stderr


def test_export_writes_through_a_symlink(tmp_path: Path) -> None:
    target = tmp_path / "real.lp"
    target.write_text("")
    (tmp_path / "link.lp").symlink_to(target)
    exported = kejia("kb", "export", "-o", str(tmp_path / "link.lp"), kb=tmp_path / "kb")
    assert exported.returncode == 0
    assert (tmp_path / "link.lp").is_symlink() and "% KeJia knowledge base" in target.read_text()


def test_teach_ask_and_kb_verbs_from_the_shell(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    taught = kejia("teach", RULE, "Nothing may fall.", "--json", kb=folder)
    assert taught.returncode == 0, taught.stderr
    assert [json.loads(line)["kind"] for line in taught.stdout.splitlines()] == ["learned"] * 2
    plan = json.loads(kejia("ask", "Put the green can on the table.", "--json", kb=folder).stdout)
    assert [s["action"] for s in plan["outcome"]["steps"]][:2] == [
        "pick_up(red_can)", "put_on(red_can,table1)"]
    shown = json.loads(kejia("kb", "show", "--json", kb=folder).stdout)
    assert [s["text"] for s in shown["sentences"]] == [RULE, "Nothing may fall."]
    assert shown["sentences"][0]["rules"][0]["source"] == "rules/transform/causal.yaml:13"
    assert "rules/transform/causal.yaml" in shown["sentences"][0]["versions"]
    assert kejia("kb", "forget", "2", kb=folder).returncode == 0
    assert kejia("kb", "undo", kb=folder).returncode == 0
    history = json.loads(kejia("kb", "history", "--json", kb=folder).stdout)
    assert [e["event"] for e in history] == ["create", "teach", "teach", "forget", "undo"]
    refused = kejia("teach", "The green can is on the table.", kb=folder)
    assert refused.returncode == 1 and "contradicts" in refused.stdout
    wrong_verb = kejia("teach", "Where is the red can?", kb=folder)
    assert wrong_verb.returncode == 2 and "use kejia ask" in wrong_verb.stderr
    other_world = kejia("ask", "Why?", "--world", "examples/two_beers", kb=folder,
                        cwd=Path(__file__).resolve().parent.parent)
    assert other_world.returncode == 2 and "keeps its world" in other_world.stderr


def test_export_is_a_program_plain_clingo_runs(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    kejia("teach", RULE, kb=folder)
    kejia("teach", "The green can is on the table.", kb=folder)  # the red can now falls
    out = tmp_path / "kb.lp"
    assert kejia("kb", "export", "-o", str(out), kb=folder).returncode == 0
    result = subprocess.run([sys.executable, "-m", "clingo", str(out)], capture_output=True,
                            text=True, check=False, timeout=60)
    assert "SATISFIABLE" in result.stdout and "UNSAT" not in result.stdout
    assert "info:" not in result.stderr, result.stderr  # no undefined atoms
    model = set(result.stdout.split("Answer: 1")[1].split()[:-1])
    assert "holds(falling(red_can),0)" in model
    assert "holds(on(green_can,table1),0)" in model and "holds(on(green_can,end2),0)" not in model
    control = clingo.Control()
    control.load(str(out))
    control.ground([("base", [])])  # loads as a plain program too


def test_export_of_a_world_without_a_board_runs_without_warnings(tmp_path: Path) -> None:
    examples = Path(__file__).resolve().parent.parent / "examples"
    kejia("teach", "--world", str(examples / "two_beers"), RULE, kb=tmp_path / "kb")
    out = tmp_path / "kb.lp"
    kejia("kb", "export", "-o", str(out), kb=tmp_path / "kb")
    result = subprocess.run([sys.executable, "-m", "clingo", str(out)], capture_output=True,
                            text=True, check=False, timeout=60)
    assert "SATISFIABLE" in result.stdout and "info:" not in result.stderr, result.stderr


def test_teach_from_a_file_names_the_line_of_a_bad_sentence(tmp_path: Path) -> None:
    lessons = tmp_path / "lessons.txt"
    lessons.write_text("# the balance board\nNothing may fall.\n\nThe can is on teh table.\n")
    result = kejia("teach", "--file", str(lessons), kb=tmp_path / "kb")
    assert result.returncode == 2
    assert "Learned [1] Nothing may fall." in result.stdout
    assert f"{lessons}:4: 1:15: unknown word 'teh'" in result.stderr


def test_a_kb_that_cannot_start_leaves_no_folder(tmp_path: Path) -> None:
    result = kejia("teach", "--world", "nosuch", "Nothing may fall.", kb=tmp_path / "kb")
    assert result.returncode == 2 and "built in: balance" in result.stderr
    assert not (tmp_path / "kb").exists()
