"""A worker forked ahead of time (Session.prepare) serves the next request as it was made.

The spare holds a copy of the session as it was: after a change it must not answer (it
would answer from the KB before the change), Esc still stops a request it runs, and no
spare outlives its session. Saving writes what a whole save writes, and syncs only what
holds knowledge.
"""

from __future__ import annotations

import os
import threading
import time
from pathlib import Path

import pytest

from kejia.kb.store import open_kb
from kejia.transform.engine import Transformer
from kejia.workbench.dialogue.session import Session, builtin_world

CUP = "There is a red cup on the table."
MOVED = "The green can is on the table."
ASKED = "Is the green can on the table?"


def _session(folder: Path, transformer: Transformer, world: Path | None = None,
             time_limit: float = 10) -> Session:
    return Session(open_kb(folder, world, builtin_world()), transformer, time_limit=time_limit)


def test_a_spare_made_before_a_change_does_not_answer_for_the_kb_after_it(
        tmp_path, transformer) -> None:
    session = _session(tmp_path / "kb", transformer)
    try:
        assert session.say(ASKED).text == "Not as far as I know."
        assert session.say(MOVED).kind == "learned"
        session.prepare()  # a copy of the KB with the can on the table
        assert session.say(ASKED).text == "Yes."  # served by it
        session.prepare()
        assert session.undo().kind == "undone"  # the spare still has the can there
        assert session.say(ASKED).text == "Not as far as I know."  # from the KB without it
    finally:
        session.close()


def test_a_spare_serves_the_request_and_is_used_once(tmp_path, transformer) -> None:
    session = _session(tmp_path / "kb", transformer)
    try:
        session.prepare()
        spare = session._spare
        assert spare is not None and spare.ready
        assert session.say(CUP).kind == "learned"
        assert session._spare is None and not spare.ready  # its one call was this turn's
    finally:
        session.close()


def test_a_spare_made_in_a_turns_thread_outlives_the_thread(tmp_path, transformer) -> None:
    # the TUI prepares in the thread of the turn just ended: the spare must wait for the
    # next turn, not die with that thread
    session = _session(tmp_path / "kb", transformer)
    try:
        thread = threading.Thread(target=session.prepare)
        thread.start()
        thread.join()
        time.sleep(0.2)
        assert session._spare is not None and session._spare.ready
        assert session.say(MOVED).kind == "learned"
        assert session._spare is None  # it served the turn
    finally:
        session.close()


def test_no_spare_outlives_its_session(tmp_path, transformer) -> None:
    session = _session(tmp_path / "kb", transformer)
    session.prepare()
    assert session._spare is not None
    pid = session._spare._worker.pid  # type: ignore[union-attr]
    session.close()
    with pytest.raises(ProcessLookupError):
        os.kill(pid, 0)  # killed and reaped
    session.prepare()  # after close: nothing is forked
    assert session._spare is None




def test_escape_stops_a_request_running_in_the_spare(tmp_path, transformer) -> None:
    from tests.test_bounded import _cans, escape_stops_the_twenty_cans_while_grounding

    session = _session(tmp_path / "kb", transformer, _cans(tmp_path), time_limit=60)
    session.prepare()
    assert session._spare is not None
    escape_stops_the_twenty_cans_while_grounding(session)


def test_a_save_that_makes_only_the_new_entries_writes_what_a_whole_save_writes(
        tmp_path, transformer) -> None:
    session = _session(tmp_path / "kb", transformer)
    path = tmp_path / "kb" / "knowledge.yaml"
    try:
        for sentence in ("The green can is on the table.", CUP, "Nothing may fall.",
                         "The door is not open."):
            assert session.say(sentence).kind == "learned"
        first = session.kb.active[0].id
        assert session.forget(first).kind == "forgotten"  # an early entry changes
        assert session.undo().kind == "undone"
        assert session.undo().kind == "undone"  # the last taught one, and its change
        assert session.switch(first, False).kind == "switched"
        kept = path.read_bytes()
    finally:
        session.close()
    reopened = open_kb(tmp_path / "kb", None, builtin_world())
    try:
        reopened.save()  # made whole: nothing kept from an earlier save in this process
        assert path.read_bytes() == kept
    finally:
        reopened.close()


def test_teaching_syncs_the_knowledge_and_its_history_only(tmp_path, transformer,
                                                          monkeypatch) -> None:
    session = _session(tmp_path / "kb", transformer)
    synced: list[str] = []
    real = os.fsync

    def fsync(handle: int) -> None:
        synced.append(os.readlink(f"/proc/self/fd/{handle}"))
        real(handle)

    try:
        session.say("Nothing may fall.")  # the first check of the KB
        monkeypatch.setattr(os, "fsync", fsync)
        assert session.say("The door is not open.").kind == "learned"
    finally:
        monkeypatch.undo()
        session.close()
    # knowledge.yaml (its temp file, then the folder for the rename) and history.jsonl;
    # before: dialogue.yaml twice more, file and folder each (7 in all)
    names = [Path(s).name for s in synced]
    assert len(names) == 3 and names[0].startswith(".knowledge.yaml.")
    assert names[1:] == ["kb", "history.jsonl"]
