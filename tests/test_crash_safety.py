"""kill -9 while the KB saves: every reopen loads, and nothing acknowledged is lost."""

from __future__ import annotations

import random
import signal
import subprocess
import sys
import time
from pathlib import Path

from kejia.kb.atomic import TEMP_SUFFIX
from kejia.kb.store import TaughtRule, open_kb
from kejia.workbench.dialogue.session import builtin_world

# Teaches sentence after sentence as fast as it can, saying "taught N" once each is saved,
# and "saving" at each fsync (then pausing a little), so the parent can kill it mid-save.
CHILD = """
import os, sys, time
from pathlib import Path
real_fsync = os.fsync
def fsync(fd):
    print("saving", flush=True)
    time.sleep(0.002)
    real_fsync(fd)
os.fsync = fsync
from kejia.kb.store import TaughtRule, open_kb
from kejia.workbench.dialogue.session import builtin_world
kb = open_kb(Path(sys.argv[1]), None, builtin_world())
print("open", flush=True)
while True:
    n = kb.next_id
    entry = kb.add(f"Note {n}.", "assertion/state", [TaughtRule(f"note({n}).", "t", "s")], {})
    print(f"taught {entry.id}", flush=True)
"""
KILLS = 20


def test_kill_9_while_saving_loses_nothing_acknowledged(tmp_path: Path) -> None:
    folder = tmp_path / "kb"
    kb = open_kb(folder, None, builtin_world())
    for n in range(300):  # a KB of some size, so that each save takes a while
        kb.add(f"Note {n}.", "assertion/state", [TaughtRule(f"note({n}).", "t", "s")], {})
    kb.close()
    chance = random.Random(4)
    acknowledged: set[int] = set(range(1, 301))
    mid_save = 0
    for _ in range(KILLS):
        child = subprocess.Popen([sys.executable, "-c", CHILD, str(folder)],
                                 stdout=subprocess.PIPE, text=True)
        assert child.stdout is not None
        assert child.stdout.readline().strip() == "open"
        for _ in range(chance.randint(1, 5)):  # let a few sentences be taught
            while not (line := child.stdout.readline()).startswith("taught "):
                pass
            acknowledged.add(int(line.split()[1]))
        while child.stdout.readline().strip() != "saving":  # the next save has begun
            pass
        time.sleep(chance.random() * 0.004)
        child.send_signal(signal.SIGKILL)
        child.wait()
        acknowledged |= {int(line.split()[1]) for line in child.stdout.read().splitlines()
                         if line.startswith("taught ")}
        child.stdout.close()
        mid_save += any(folder.glob(f".*{TEMP_SUFFIX}"))  # killed between write and rename
        reopened = open_kb(folder, None, builtin_world())  # loads, and sweeps temp files
        ids = {e.id for e in reopened.entries}
        assert acknowledged <= ids, sorted(acknowledged - ids)[:5]
        assert not any(folder.glob(f".*{TEMP_SUFFIX}"))
        reopened.close()
    assert mid_save > 0  # some kills did land inside a save
    print(f"{KILLS} kills, {mid_save} of them left a temp file (killed mid-save)")
