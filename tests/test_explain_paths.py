"""Explanations name files relative to the current folder, not by absolute paths (issue 14, 5)."""

from __future__ import annotations

import pytest

from kejia.workbench.dialogue.session import open_session

FALL = ("An object will fall if it is on the sticking-out end of a board and there is "
        "nothing on the other end of the board.")


def test_a_refusal_names_the_kb_file_relative_to_the_current_folder(tmp_path,
                                                                    monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    session = open_session(tmp_path / "kb", time_limit=120)
    try:
        for sentence in (FALL, "Nothing may fall."):
            assert session.say(sentence).kind == "learned"
        reply = session.say("The green can is on the table.")
        assert reply.kind == "refused"
        sources = [c["source"] for c in reply.conflicts]
        assert "kb/knowledge.yaml" in sources, sources
        assert str(tmp_path) not in reply.text + " ".join(sources)
    finally:
        session.close()


@pytest.mark.parametrize("inside", [True, False])
def test_why_names_the_world_file_relative_when_inside(tmp_path, monkeypatch, inside) -> None:
    (tmp_path / "elsewhere").mkdir()
    monkeypatch.chdir(tmp_path if inside else tmp_path / "elsewhere")
    session = open_session(tmp_path / "kb", time_limit=120)
    try:
        assert session.say("Put the green can on the table.").kind == "plan"
        why = session.say("Why?").text
        assert (str(tmp_path) not in why) == inside, why
    finally:
        session.close()
