"""Starting a session: a KB is not made with what cannot be loaded."""

from __future__ import annotations

from pathlib import Path

import pytest

from kejia.grammar.errors import KejiaError
from kejia.workbench.dialogue.session import open_session


def test_a_bad_rules_folder_leaves_no_kb_that_keeps_it(tmp_path: Path) -> None:
    """A new KB keeps its --rules: one that does not load must not start a KB.

    Before, the KB was made (recording the folder) and then the rules failed to load, so
    every later call on that KB failed the same way until the folder was deleted.
    """
    bad = tmp_path / "not_rules"
    bad.mkdir()
    (bad / "world.yaml").write_text("schema: 1\n")  # a YAML file, but no rule file
    with pytest.raises(KejiaError, match="not a rule file"):
        open_session(tmp_path / "kb", rules=[bad])
    assert not (tmp_path / "kb").exists()
    session = open_session(tmp_path / "kb")  # and the KB can be started without them
    assert session.kb.rules == ()
    session.close()
