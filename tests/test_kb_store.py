"""The knowledge base folder: atomic files, history, format version, export, the CLI verbs."""

from __future__ import annotations

import contextlib
import errno
import io
import json
import os
import subprocess
import sys
from pathlib import Path
from unittest import mock

import clingo
import pytest

from kejia.kb.atomic import TEMP_SUFFIX, append_line, write_atomic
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
    (lambda t: t.replace("  rules:\n", "  rules: 5\n  old_rules:\n"), "'rules' must be a list"),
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


@pytest.mark.slow  # real processes, one per verb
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


# --- the folder defends itself -----------------------------------------------------------
def test_deleting_the_lock_file_does_not_let_a_second_process_in(tmp_path: Path) -> None:
    kb = open_kb(tmp_path / "kb", None, builtin_world())
    (tmp_path / "kb" / ".lock").unlink(missing_ok=True)
    with pytest.raises(KnowledgeBaseError, match="open in another kejia"):
        open_kb(tmp_path / "kb", None, builtin_world())
    taught = kejia("teach", "Nothing may fall.", kb=tmp_path / "kb")
    assert taught.returncode == 2 and "open in another kejia" in taught.stderr
    kb.close()
    assert kejia("teach", "Nothing may fall.", kb=tmp_path / "kb").returncode == 0


def test_a_symlinked_history_is_refused_and_nothing_is_appended_outside(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    open_kb(folder, None, builtin_world()).close()
    outside = tmp_path / "outside.txt"
    outside.write_text("precious\n")
    (folder / "history.jsonl").unlink()
    (folder / "history.jsonl").symlink_to(outside)
    result = kejia("teach", "Nothing may fall.", kb=folder)
    assert result.returncode == 2 and "symbolic link" in result.stderr, result.stderr
    assert outside.read_text() == "precious\n"
    with pytest.raises(OSError):  # and the writer itself follows no link
        append_line(folder / "history.jsonl", "{}")
    assert outside.read_text() == "precious\n"


def test_a_symlinked_world_file_is_not_overwritten_by_creating_the_kb(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    folder.mkdir()
    outside = tmp_path / "mine.yaml"
    outside.write_text("precious\n")
    (folder / "world.yaml").symlink_to(outside)
    result = kejia("teach", "Nothing may fall.", kb=folder)
    assert result.returncode == 2 and "symbolic link" in result.stderr, result.stderr
    assert outside.read_text() == "precious\n"


def test_export_never_writes_into_the_kb_folder(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    kejia("teach", "Nothing may fall.", kb=folder)
    before = (folder / "knowledge.yaml").read_text()
    (tmp_path / "link.lp").symlink_to(folder / "knowledge.yaml")
    for target in (folder / "knowledge.yaml", tmp_path / "link.lp", folder / "kb.lp"):
        result = kejia("kb", "export", "-o", str(target), kb=folder)
        assert result.returncode == 2 and "inside the knowledge base folder" in result.stderr
    assert (folder / "knowledge.yaml").read_text() == before
    assert not (folder / "kb.lp").exists()


def small_kb(folder: Path) -> None:
    kejia("teach", "Nothing may fall.", "The door is not open.", kb=folder)
    kejia("kb", "forget", "2", kb=folder)


def test_every_cut_of_knowledge_yaml_is_noticed(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    small_kb(folder)
    path = folder / "knowledge.yaml"
    whole = path.read_text()
    kb = open_kb(folder, None, builtin_world())
    expected = ([e.to_json() for e in kb.entries], kb.changes, kb.next_id)
    kb.close()
    ends = [i for i, c in enumerate(whole) if c == "\n"]
    cuts = sorted({*ends, *(i + 1 for i in ends[:-1]), *(i - 3 for i in ends if i > 3)})
    for cut in cuts:
        path.write_text(whole[:cut])
        try:
            kb = open_kb(folder, None, builtin_world())
        except KnowledgeBaseError as error:
            assert "kejia kb recover" in str(error), (cut, str(error))
            continue
        assert ([e.to_json() for e in kb.entries], kb.changes, kb.next_id) == expected, cut
        kb.close()


def test_a_kb_written_before_the_end_line_still_opens(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    small_kb(folder)
    path = folder / "knowledge.yaml"
    path.write_text(path.read_text().replace("format_version: 2", "format_version: 1")
                    .replace("# end of the knowledge base\n", ""))
    assert [e.status for e in open_kb(folder, None, builtin_world()).entries] == [
        "active", "forgotten"]


@pytest.mark.parametrize("damage", ["delete", "cut"])
def test_a_lost_knowledge_file_is_reported_and_recovered(tmp_path: Path, damage: str) -> None:
    folder = tmp_path / "kb"
    small_kb(folder)
    shown = kejia("kb", "show", "--all", "--json", kb=folder).stdout
    path = folder / "knowledge.yaml"
    if damage == "delete":
        path.unlink()
    else:
        path.write_text(path.read_text()[:400])
    refused = kejia("kb", "show", kb=folder)
    assert refused.returncode == 2 and "kejia kb recover" in refused.stderr, refused.stderr
    recovered = kejia("kb", "recover", kb=folder)
    assert recovered.returncode == 0 and "2 sentences" in recovered.stdout, recovered.stderr
    assert kejia("kb", "show", "--all", "--json", kb=folder).stdout == shown
    assert any(p.name.startswith("knowledge.yaml.damaged") for p in folder.iterdir()) \
        == (damage == "cut")
    assert "is in force again" in kejia("kb", "undo", kb=folder).stdout  # the undo stack


def test_recover_new_starts_empty_when_the_history_cannot_rebuild(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    small_kb(folder)
    history = folder / "history.jsonl"
    events = [json.loads(line) for line in history.read_text().splitlines()]
    history.write_text("".join(json.dumps({k: v for k, v in e.items() if k != "entry"}) + "\n"
                               for e in events))  # as an older kejia wrote it
    (folder / "knowledge.yaml").unlink()
    refused = kejia("kb", "recover", kb=folder)
    assert refused.returncode == 2 and "kejia kb recover --new" in refused.stderr
    assert kejia("kb", "recover", "--new", kb=folder).returncode == 0
    taught = kejia("teach", "--json", "Nothing may fall.", kb=folder)
    assert json.loads(taught.stdout)["entries"][0]["id"] == 3  # an id is never given twice


def test_a_history_that_is_not_utf8_is_exit_2_and_the_kb_still_opens(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    kejia("teach", "Nothing may fall.", kb=folder)
    with open(folder / "history.jsonl", "ab") as log:
        log.write(b'{"event": "\xff\xfe"}\n')
    listed = kejia("kb", "history", kb=folder)
    assert listed.returncode == 2 and "history.jsonl:3: not UTF-8" in listed.stderr
    assert "Traceback" not in listed.stderr
    assert kejia("teach", "The door is not open.", kb=folder).returncode == 0
    assert "[2]" in kejia("kb", "show", kb=folder).stdout


def test_a_dialogue_file_that_is_not_utf8_only_loses_the_pending_question(tmp_path) -> None:
    folder = tmp_path / "kb"
    kejia("teach", "Nothing may fall.", kb=folder)
    (folder / "dialogue.yaml").write_bytes(b"last: {kind: \xff}\n")
    result = kejia("ask", "Why?", kb=folder)
    assert result.returncode == 1 and "nothing to explain yet" in result.stdout, result.stderr
    # said, not silent: which file, what was wrong, and that the knowledge is untouched
    assert "dialogue.yaml: the dialogue's state could not be read (not UTF-8 text)" in \
        result.stderr and "the knowledge is untouched" in result.stderr, result.stderr
    again = kejia("ask", "Why?", kb=folder)  # written anew after the turn: said once
    assert "could not be read" not in again.stderr, again.stderr


def test_a_full_disk_is_exit_2_and_loses_nothing(tmp_path: Path, monkeypatch) -> None:
    folder = tmp_path / "kb"
    kejia("teach", "Nothing may fall.", kb=folder)
    real_write = os.write

    def full(fd: int, data: bytes) -> int:
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "write", full)
    result = kejia("teach", "The door is not open.", kb=folder)
    assert result.returncode == 2 and "the disk is full" in result.stderr, result.stderr
    kb = open_kb(folder, None, builtin_world())
    with pytest.raises(KnowledgeBaseError, match="was not made"):
        kb.add("The door is not open.", "assertion/state", [], {})
    assert [e.id for e in kb.entries] == [1] and kb.next_id == 2  # memory is as before
    monkeypatch.setattr(os, "write", real_write)
    assert kb.add("The door is not open.", "assertion/state", [], {}).id == 2
    kb.close()
    assert [e.text for e in open_kb(folder, None, builtin_world()).entries] == [
        "Nothing may fall.", "The door is not open."]


def test_show_and_history_print_control_characters_visibly(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    kejia("teach", "Nothing may fall.", kb=folder)
    path = folder / "knowledge.yaml"
    path.write_text(path.read_text().replace("text: Nothing may fall.",
                                             'text: "Nothing \\e]0;owned\\a may \\u202efall."'))
    with open(folder / "history.jsonl", "a") as log:
        log.write(json.dumps({"time": "\x1b[2J", "event": "note"}) + "\n")
    shown, history = kejia("kb", "show", kb=folder), kejia("kb", "history", kb=folder)
    for out in (shown.stdout, history.stdout):
        assert "\x1b" not in out and "\x07" not in out and "\u202e" not in out
    assert "Nothing \\x1b]0;owned\\x07 may \\u202efall." in shown.stdout
    assert "\\x1b[2J" in history.stdout


def test_a_kb_keeps_its_rule_folders(cli, tmp_path):
    rules = tmp_path / "my_rules"
    rules.mkdir()
    (rules / "words.yaml").write_text("lexicon: 1\nnouns:\n  mop: {}\n", encoding="utf-8")
    assert cli("teach", "--kb", "kb", "--rules", "my_rules", "The mop is red.").returncode == 0
    # later turns need no --rules: the KB's own folder makes 'mop' a word
    asked = cli("ask", "--kb", "kb", "Is the mop red?")
    assert "unknown word" not in asked.stdout + asked.stderr
    other = tmp_path / "other_rules"
    other.mkdir()
    refused = cli("teach", "--kb", "kb", "--rules", "other_rules", "The mop is blue.")
    assert refused.returncode == 2
    assert f"was started with --rules {rules}" in refused.stderr
    assert "a KB keeps its rule folders" in refused.stderr
