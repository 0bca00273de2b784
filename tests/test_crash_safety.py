"""kill -9 while the KB saves: every reopen loads, and nothing acknowledged is lost."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from kejia.kb.atomic import TEMP_SUFFIX
from kejia.kb.store import TaughtRule, open_kb
from kejia.workbench.dialogue.session import builtin_world

# Teaches sentence after sentence, saying "taught N" once each is saved. At its fsync
# number argv[2] it says "saving" and waits there, so the parent kills it mid-save at a
# point it chose: each sentence makes three fsyncs (the temp file before its rename, the
# folder after it, the history line).
CHILD = """
import os, sys, time
from pathlib import Path
real_fsync, calls, stop = os.fsync, [0], int(sys.argv[2])
def fsync(fd):
    calls[0] += 1
    if calls[0] == stop:
        print("saving", flush=True)
        time.sleep(60)
    real_fsync(fd)
os.fsync = fsync
from kejia.kb.store import TaughtRule, open_kb
kb = open_kb(Path(sys.argv[1]), None, Path(sys.argv[3]))
print("open", flush=True)
while True:
    n = kb.next_id
    entry = kb.add(f"Note {n}.", "assertion/state", [TaughtRule(f"note({n}).", "t", "s")], {})
    print(f"taught {entry.id}", flush=True)
"""
# Fixed kill points (fsync numbers): each of the three fsyncs of a save, after 0–4 sentences.
SIZE = 50
KILL_POINTS = [1, 2, 3, 4, 5, 6, 8, 9, 10, 12, 13, 14, 1, 5, 9, 11, 7, 3, 2, 15]


@pytest.mark.slow
def test_kill_9_while_saving_loses_nothing_acknowledged(tmp_path: Path, monkeypatch) -> None:
    folder = tmp_path / "kb"
    with monkeypatch.context() as setup:
        setup.setattr(os, "fsync", lambda fd: None)  # building the KB needs no durability
        kb = open_kb(folder, None, builtin_world())
        for n in range(SIZE):  # a KB of some size: each save rewrites all of it
            kb.add(f"Note {n}.", "assertion/state", [TaughtRule(f"note({n}).", "t", "s")], {})
        kb.close()
    acknowledged: set[int] = set(range(1, SIZE + 1))
    mid_save = 0
    for stop in KILL_POINTS:
        child = subprocess.Popen([sys.executable, "-c", CHILD, str(folder), str(stop),
                                  str(builtin_world())],
                                 stdout=subprocess.PIPE, text=True)
        assert child.stdout is not None
        assert child.stdout.readline().strip() == "open"
        while (line := child.stdout.readline().strip()) != "saving":
            assert line.startswith("taught "), line
            acknowledged.add(int(line.split()[1]))
        child.send_signal(signal.SIGKILL)
        child.wait()
        child.stdout.close()
        mid_save += any(folder.glob(f".*{TEMP_SUFFIX}"))  # killed between write and rename
        reopened = open_kb(folder, None, builtin_world())  # loads, and sweeps temp files
        ids = {e.id for e in reopened.entries}
        assert acknowledged <= ids, sorted(acknowledged - ids)[:5]
        assert not any(folder.glob(f".*{TEMP_SUFFIX}"))
        reopened.close()
    assert mid_save == sum(p % 3 == 1 for p in KILL_POINTS)  # each kill in a temp file's fsync
