"""Sentences from a file are read with bounded memory, and bad input names the limit.

Before, ``--file`` read the whole input at once: ``/dev/zero`` filled the memory and a
1 MB line went to the parser whole.
"""

from __future__ import annotations

import pytest

from kejia.grammar.errors import KejiaError
from kejia.workbench import input_lines
from kejia.workbench.input_lines import read_lines


@pytest.mark.parametrize("verb", [("transform",), ("teach", "--kb", "kb")])
def test_dev_zero_is_an_error_naming_the_limit(tmp_path, cli, verb):
    done = cli(*verb, "--file", "/dev/zero")
    assert done.returncode == 2
    assert "/dev/zero:1: the line is longer than 10,000 characters" in done.stderr
    assert not (tmp_path / "kb").exists()  # a KB that could not start leaves no folder


def test_a_long_line_names_its_line(tmp_path):
    (tmp_path / "in.txt").write_text("The book is on the table.\n" + "a" * 1_000_000 + "\n")
    with pytest.raises(KejiaError, match=r"in.txt:2: the line is longer"):
        list(read_lines(tmp_path / "in.txt"))


def test_lines_across_chunks_come_whole(tmp_path, monkeypatch):
    monkeypatch.setattr(input_lines, "_CHUNK", 7)
    text = "The book is on the table.\r\nThe cup is red.\n\nWhere is the book?"
    (tmp_path / "in.txt").write_text(text, newline="")
    assert list(read_lines(tmp_path / "in.txt")) == [
        (1, "The book is on the table."), (2, "The cup is red."), (3, ""),
        (4, "Where is the book?")]


def test_bytes_that_are_not_utf8_name_their_line(tmp_path):
    (tmp_path / "in.txt").write_bytes(b"The book is on the table.\n\xff\n")
    with pytest.raises(KejiaError, match=r"in.txt:2: not UTF-8"):
        list(read_lines(tmp_path / "in.txt"))


def test_a_whole_input_beyond_the_limit_is_refused(tmp_path, monkeypatch):
    monkeypatch.setattr(input_lines, "MAX_BYTES", 100)
    (tmp_path / "in.txt").write_text("The cup is red.\n" * 20)
    with pytest.raises(KejiaError, match="larger than"):
        list(read_lines(tmp_path / "in.txt"))
