"""The kejia command line: exit codes, JSON lines, messages without tracebacks."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from kejia.workbench.cli import main


def run(capsys, *argv: str) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as exited:
        main(list(argv))
    out, err = capsys.readouterr()
    return int(exited.value.code), out, err


def test_transform_prints_asp_with_provenance(capsys):
    code, out, _ = run(capsys, "transform", "Give Jim a red bottle.")
    assert code == 0
    assert "% Give Jim a red bottle." in out
    assert "% tasks/goal  rules/transform/tasks.yaml:" in out
    assert ":- not goal." in out


def test_transform_json_carries_provenance_fields(capsys):
    code, out, _ = run(capsys, "transform", "--json", "The book is on the table.")
    [line] = out.splitlines()
    data = json.loads(line)
    assert code == 0 and data["ok"] and data["shape"] == "assertion/state"
    [rule] = data["rules"]
    assert rule["rule"] == "information/state"
    assert rule["source"].startswith("rules/transform/information.yaml:")
    assert {"word": "book", "source": rule["words"][0]["source"]} in rule["words"]


def test_bad_sentence_exits_2_with_caret_and_no_traceback(capsys):
    code, out, err = run(capsys, "transform", "Give Jim a rde bottle.")
    assert code == 2 and out == ""
    assert "1:12: unknown word 'rde'" in err and "^^^" in err and "Traceback" not in err


def test_file_mode_reports_bad_lines_and_keeps_going(tmp_path, capsys):
    corpus = tmp_path / "corpus.txt"
    corpus.write_text("The book is on the table.\nPut the cup on.\n\n# a comment\n"
                      "Do not open the door.\n", encoding="utf-8")
    code, out, err = run(capsys, "transform", "--file", str(corpus), "--json")
    lines = [json.loads(line) for line in out.splitlines()]
    assert code == 2
    assert [d["line"] for d in lines] == [1, 2, 5]
    assert [d["ok"] for d in lines] == [True, False, True]
    assert lines[1]["error"]["kind"] == "syntax" and lines[1]["error"]["column"] == 15
    assert "1 of 3 sentences failed" in err


def test_file_mode_text_errors_name_file_line_and_column(tmp_path, capsys):
    corpus = tmp_path / "c.txt"
    corpus.write_text("Open the door.\nBring me the bok.\n", encoding="utf-8")
    code, _, err = run(capsys, "transform", "--file", str(corpus))
    assert code == 2 and f"{corpus}:2:14: unknown word 'bok'" in err


def test_parse_json_has_mood_and_boxes(capsys):
    code, out, _ = run(capsys, "parse", "--json", "If the door is open, the can will fall.")
    data = json.loads(out)
    assert code == 0 and data["mood"] == "conditional"
    assert data["box"]["conditions"][0]["type"] == "if"


def test_parse_shows_a_drs_box(capsys):
    code, out, _ = run(capsys, "parse", "There is nothing on the other end of the board.")
    assert code == 2 or "DRS" in out  # 'other end' needs an earlier end: an error is fine too
    code, out, _ = run(capsys, "parse", "Do not open the door.")
    assert code == 0 and "DRS" in out and "command/task" in out and "NOT open" in out


def test_missing_rules_folder_is_bad_input(capsys, tmp_path):
    code, _, err = run(capsys, "transform", "--rules", str(tmp_path / "none"), "Open the door.")
    assert code == 2 and "no such rules folder" in err


def test_usage_errors_exit_2(capsys):
    code, _, err = run(capsys, "transform", "--frobnicate")
    assert code == 2 and "unrecognized arguments" in err


GOLDEN = """\
# my suite: comments survive --update
cases:
  - sentence: The book is on the table.
    asp: |
      holds(samelocation(A,B),0) :- table(B), book(A).
  - sentence: Open the door.
    # a deliberately wrong expectation
    asp: |
      goal :- holds(closed(X),lasttime), door(X).
      :- not goal.
  - sentence: Put the cup on.
    error: this is not the message
"""


def test_kejia_test_reports_diff_and_counts(tmp_path, capsys):
    suite = tmp_path / "suite.yaml"
    suite.write_text(GOLDEN, encoding="utf-8")
    code, out, _ = run(capsys, "test", str(suite))
    assert code == 1
    assert out.splitlines()[-1] == "1 passed, 2 failed"
    assert "- goal :- holds(closed(X),lasttime), door(X)." in out
    assert "+ goal :- holds(open(X),lasttime), door(X)." in out


def test_kejia_test_update_accepts_new_outputs_and_keeps_comments(tmp_path, capsys):
    suite = tmp_path / "suite.yaml"
    suite.write_text(GOLDEN, encoding="utf-8")
    run(capsys, "test", "--update", str(suite))
    text = suite.read_text(encoding="utf-8")
    assert "# my suite: comments survive --update" in text
    assert "# a deliberately wrong expectation" in text
    assert "holds(open(X),lasttime)" in text
    assert "a preposition needs a noun phrase" in text
    assert not list(tmp_path.glob(".suite.yaml.*"))  # no temp file left behind
    code, out, _ = run(capsys, "test", str(suite))
    assert code == 0 and out.splitlines()[-1] == "3 passed, 0 failed"


def test_kejia_test_update_keeps_the_blank_lines_between_cases(tmp_path, capsys):
    suite = tmp_path / "suite.yaml"
    suite.write_text("cases:\n  - sentence: The cup is red.\n    asp: |\n      wrong.\n\n"
                     "  - sentence: The book is red.\n    asp: |\n      wrong.\n",
                     encoding="utf-8")
    run(capsys, "test", "--update", str(suite))
    assert suite.read_text(encoding="utf-8") == (
        "cases:\n  - sentence: The cup is red.\n    asp: |\n      red(X) :- cup(X).\n\n"
        "  - sentence: The book is red.\n    asp: |\n      red(X) :- book(X).\n")


def test_golden_file_may_bring_its_own_rules(tmp_path, capsys):
    (tmp_path / "rules").mkdir()
    (tmp_path / "rules" / "words.yaml").write_text(textwrap.dedent("""\
        lexicon: 1
        nouns:
          mop: {}
        """), encoding="utf-8")
    suite = tmp_path / "mop.yaml"
    suite.write_text(textwrap.dedent("""\
        rules: [rules]
        cases:
          - sentence: Bring me the mop.
            asp: |
              goal :- holds(with(X,user),lasttime), mop(X).
              :- not goal.
        """), encoding="utf-8")
    code, out, _ = run(capsys, "test", str(suite))
    assert code == 0 and out.splitlines()[-1] == "1 passed, 0 failed"


def test_console_script_runs_as_a_process_without_traceback():
    result = subprocess.run([sys.executable, "-m", "kejia.workbench", "transform",
                             "Bring me the \"book\"."], capture_output=True, text=True,
                            timeout=60, check=False)
    assert result.returncode == 2
    assert "unexpected character '\"'" in result.stderr
    assert "Traceback" not in result.stderr


def test_demo_runs_the_papers_sentences(capsys):
    code, out, _ = run(capsys, "demo")
    assert code == 0
    assert "holds(samelocation(X,Y),0) :- book(X), table(Y)." in out
    assert "something_on" in out


def test_root_relative_golden_default(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, _, err = run(capsys, "test")
    assert code == 2 and "tests/golden" in err


def test_readme_commands_are_two_and_first(tmp_path):
    readme = (Path(__file__).parent.parent / "README.md").read_text(encoding="utf-8")
    block = readme.split("```")[1]
    commands = [line for line in block.splitlines()[1:] if line.strip()]
    assert len(commands) == 2 and "kejia demo" in commands[0] and "pytest" in commands[1]


def test_user_text_is_not_read_as_markup(tmp_path, capsys):
    suite = tmp_path / "m.yaml"
    suite.write_text('cases:\n  - sentence: "Open the door [/x]."\n    error: unexpected\n',
                     encoding="utf-8")
    code, out, _ = run(capsys, "test", str(suite))
    assert code == 0 and "[/x]" in out


def test_update_refuses_flow_style_cases_and_writes_nothing(tmp_path, capsys):
    suite = tmp_path / "u.yaml"
    text = 'cases:\n  - {sentence: The book is on the table., asp: "b."}\n'
    suite.write_text(text, encoding="utf-8")
    code, _, err = run(capsys, "test", "--update", str(suite))
    assert code == 2 and "block style" in err and suite.read_text(encoding="utf-8") == text


def test_a_broken_expectation_fails_its_case_only(tmp_path, capsys):
    suite = tmp_path / "b.yaml"
    suite.write_text("cases:\n  - sentence: Open the door.\n    asp: 'goal :- '\n"
                     "  - sentence: The book is on the table.\n    asp: |\n"
                     "      holds(samelocation(X,Y),0) :- book(X), table(Y).\n"
                     "  - sentence: Close the door.\n", encoding="utf-8")
    code, out, _ = run(capsys, "test", str(suite))
    assert code == 1 and out.splitlines()[-1] == "1 passed, 2 failed"
    assert "the expected ASP is not valid" in out and "no expectation yet" in out


def test_empty_error_expectation_is_refused(tmp_path, capsys):
    suite = tmp_path / "e.yaml"
    suite.write_text('cases:\n  - sentence: Open the door.\n    error: ""\n', encoding="utf-8")
    code, _, err = run(capsys, "test", str(suite))
    assert code == 2 and "e.yaml:3" in err


def test_a_closed_pipe_is_not_an_error(tmp_path):
    corpus = tmp_path / "many.txt"
    corpus.write_text("The book is on the table.\n" * 3000, encoding="utf-8")
    process = subprocess.Popen([sys.executable, "-m", "kejia.workbench", "transform", "--file",
                                str(corpus)], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert process.stdout is not None and process.stderr is not None
    process.stdout.readline()
    process.stdout.close()  # like `| head -1`
    stderr = process.stderr.read().decode()
    assert process.wait(timeout=60) == 0 and "Traceback" not in stderr


def test_kb_options_may_come_before_the_sentence_id(cli):
    # argparse used to refuse "kb off --kb DIR 1": the id after an option was left over.
    assert cli("teach", "--kb", "kb", "Nothing may fall.").returncode == 0
    switched = cli("kb", "off", "--kb", "kb", "1")
    assert switched.returncode == 0 and "switched off" in switched.stdout
    forgot = cli("kb", "forget", "--kb", "kb", "nothing", "may", "fall")
    assert forgot.returncode == 0 and "Forgot [1]" in forgot.stdout
