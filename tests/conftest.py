"""Shared fixtures: one rule set and transformer for the whole session."""

from __future__ import annotations

import pytest

from kejia.transform.engine import Transformer
from kejia.transform.ruleset import RuleSet, load_rules


@pytest.fixture(scope="session")
def rules() -> RuleSet:
    return load_rules()


@pytest.fixture(scope="session")
def transformer(rules: RuleSet) -> Transformer:
    return Transformer(rules)


@pytest.fixture()
def asp(transformer: Transformer):
    """The ASP of a text, rules only, one per line."""

    def translate(text: str) -> str:
        return "\n".join(r.text for t in transformer.translate(text) for r in t.rules)

    return translate


@pytest.fixture()
def cli(tmp_path):
    """Run the CLI's main() in this process, in tmp_path (a subprocess costs a second)."""
    import contextlib
    import io
    import subprocess

    from kejia.workbench.cli import main

    def run(*args: str) -> subprocess.CompletedProcess[str]:
        out, err = io.StringIO(), io.StringIO()
        with contextlib.chdir(tmp_path), contextlib.redirect_stdout(out), \
                contextlib.redirect_stderr(err), pytest.raises(SystemExit) as exited:
            main(list(args))
        return subprocess.CompletedProcess(list(args), int(exited.value.code or 0),
                                           out.getvalue(), err.getvalue())

    return run


@pytest.fixture()
def fresh_session(tmp_path, transformer: Transformer):
    """Open a session on a fresh KB folder with a world, in a language (None: each sentence's);
    every session opened is closed after the test."""
    from kejia.kb.store import open_kb
    from kejia.workbench.dialogue.session import Session, builtin_world

    opened: list[Session] = []

    def open_session(world=None, lang: str | None = None) -> Session:
        kb = open_kb(tmp_path / f"kb{len(opened)}", world, builtin_world())
        opened.append(Session(kb, transformer, lang=lang))
        return opened[-1]

    yield open_session
    for session in opened:
        session.close()
