"""Rules from disk whose grounding never ends are refused, with where and how to mend them.

Before this check, ``n(X+1) :- n(X).`` in a ``--rules`` module or in a hand-edited
``knowledge.yaml`` made ``transform``, ``plan`` and every later ``ask`` run forever
(grounding cannot be interrupted), so the tests run the CLI in a child with a timeout.
"""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import yaml

from kejia.transform._ast import parse_statements
from kejia.transform.finite import unbounded
from kejia.transform.terms import rule_from_ast

MODULE = """\
module: counting
rules:
  - id: forever
    match: {shape: assertion/state}
    asp: |
      _fact(0) :- _restrictions.
      n(X+1) :- n(X).
"""


def kejia(*args: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    # A hang is a failure, not a stuck suite: 20 s is far beyond any real request here.
    return subprocess.run([sys.executable, "-m", "kejia.workbench", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=20, check=False)


def rules(text: str) -> list:
    return [rule_from_ast(s) for s in parse_statements(text, "test")]


@pytest.mark.parametrize(("asp", "refused"), [
    ("n(X+1) :- n(X).", True),
    ("n(Y) :- n(X), Y = X+1.", True),
    ("a(X+1) :- b(X). b(X) :- a(X).", True),  # recursion through two predicates
    ("n(Y) :- n(X), dom(Y), Y = X+1.", False),  # a finite domain binds the new term
    ("holds(F,T) :- holds(F,T-1), time(T).", False),  # the planner's time steps
    ("p(X+1) :- q(X).", False),  # arithmetic, but no recursion
    ("holds(falling(X),T) :- holds(on(X,Y),T), board(Z), not something_on(Y,T).", False),
])
def test_recursion_through_arithmetic_is_found(asp, refused):
    assert (unbounded(rules(asp)) is not None) == refused


def test_a_rules_module_that_never_grounds_is_refused_with_its_line(tmp_path):
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "counting.yaml").write_text(MODULE, encoding="utf-8")
    done = kejia("transform", "--rules", "mine", "The book is on the table.", cwd=tmp_path)
    assert done.returncode == 2, done.stderr
    assert "counting.yaml:3:" in done.stderr and "n(X+1) :- n(X)." in done.stderr
    assert "never end" in done.stderr and "Traceback" not in done.stderr


def test_a_hand_edited_knowledge_file_that_never_grounds_is_refused(tmp_path, cli):
    taught = cli("teach", "--kb", "kb", "The red can is on the table.")
    assert taught.returncode == 0, taught.stderr
    path = tmp_path / "kb" / "knowledge.yaml"
    text = path.read_text(encoding="utf-8")
    document = yaml.safe_load(text)
    rule = document["sentences"][0]["rules"][0]
    edited = text.replace(rule["asp"], "n(X+1) :- n(X).")
    assert edited != text
    path.write_text(edited, encoding="utf-8")
    asked = kejia("ask", "--kb", "kb", "Where is the red can?", cwd=tmp_path)
    assert asked.returncode == 2, asked.stdout + asked.stderr
    assert "sentence 1" in asked.stderr and "n(X+1) :- n(X)." in asked.stderr
    assert "Traceback" not in asked.stderr


def test_the_default_rules_and_a_finite_recursion_still_load(tmp_path, cli):
    module = textwrap.dedent("""\
        module: steps
        rules:
          - id: next
            match: {shape: assertion/state}
            asp: |
              _fact(0) :- _restrictions.
              n(Y) :- n(X), dom(Y), Y = X+1.
        """)
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "steps.yaml").write_text(module, encoding="utf-8")
    done = cli("transform", "--rules", "mine", "The book is on the table.")
    assert done.returncode == 0, done.stderr


@pytest.mark.parametrize(("asp", "message"), [
    ("p(1234567890123456789012345678901234567890).", "beyond clingo's range"),
    ("p(" + "f(" * 3000 + "1" + ")" * 3000 + ").", "nested more than 20 deep"),
])
def test_stored_numbers_and_depth_are_checked_before_clingo_reads_them(tmp_path, cli, asp,
                                                                      message):
    # Before, clingo's parser wrapped the number to p(-834729262) and the deep term crashed.
    taught = cli("teach", "--kb", "kb", "The red can is on the table.")
    assert taught.returncode == 0, taught.stderr
    path = tmp_path / "kb" / "knowledge.yaml"
    text = path.read_text(encoding="utf-8")
    rule = yaml.safe_load(text)["sentences"][0]["rules"][0]["asp"]
    path.write_text(text.replace(rule, asp), encoding="utf-8")
    asked = cli("ask", "--kb", "kb", "Where is the red can?")
    assert asked.returncode == 2 and message in asked.stderr, asked.stderr
