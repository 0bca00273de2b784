"""Every request is bounded: the time limit from its arrival, Ctrl-C, Esc, a memory ceiling.

The worlds here are small to write and expensive to plan: twenty red cans on one table
(the feasibility check's grounding blows up), a thousand things (reading and grounding
the world takes far longer than the limit). Before the worker, each ran for minutes.
"""

from __future__ import annotations

import os
import resource
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path

import pytest

from kejia.kb.store import TaughtRule, open_kb
from kejia.planner.solving import Limits
from kejia.planner.worker import OutOfMemory, bounded
from kejia.transform.engine import Transformer
from kejia.workbench.cli import build_parser, main
from kejia.workbench.dialogue.session import Session, builtin_world

HEADER = ["schema: 1", "rooms: [living_room, kitchen]", "doors:",
          "  - {between: [living_room, kitchen]}", "robot: {at: living_room, hands: 2}",
          "user: {at: living_room}", "furniture:", "  - {id: table1, sort: table, at: kitchen}",
          "objects:"]


def _cans(folder: Path, count: int = 20) -> Path:
    """A world of `count` red cans on one table."""
    path = folder / f"cans{count}.yaml"
    path.write_text("\n".join([*HEADER, *(f"  - {{id: can{i}, sort: can, color: red, size: "
                                          "small, on: table1}" for i in range(count))]) + "\n")
    return path


def _things(folder: Path, count: int = 1000) -> Path:
    """A world of a book and `count - 1` cups on one table."""
    path = folder / f"things{count}.yaml"
    cups = (f"  - {{id: cup{i}, sort: cup, color: blue, size: small, on: table1}}"
            for i in range(count - 1))
    path.write_text("\n".join([*HEADER, "  - {id: book1, sort: book, size: small, on: table1}",
                               *cups]) + "\n")
    return path


def _plan(capsys: pytest.CaptureFixture[str], *arguments: str) -> tuple[int, str, float]:
    """Run ``kejia plan``: its exit code, its output (stdout, then stderr) and its wall time."""
    start = time.monotonic()
    with pytest.raises(SystemExit) as exited:
        main(["plan", *arguments])
    out, err = capsys.readouterr()
    return int(exited.value.code or 0), out + err, time.monotonic() - start


def test_a_plan_whose_feasibility_check_blows_up_answers_within_its_limit(tmp_path, capsys):
    code, out, took = _plan(capsys, "--time-limit", "1", "--world", str(_cans(tmp_path)),
                            "Bring me 20 red cans.")
    assert code == 1 and "unknown: no answer within 1 s" in out
    assert took < 1 + 3  # before: over 120 s


def test_the_time_limit_counts_from_the_request_reading_the_world_included(tmp_path, capsys):
    # 3,000 things take seconds to read and plan here; the limit is a small part of that on
    # any machine (five times faster still takes longer), so the promise is what is tested.
    code, out, took = _plan(capsys, "--time-limit", "0.3", "--world",
                            str(_things(tmp_path, 3000)), "Bring me the book.", "--json")
    # Killed in the worker at the limit, or stopped by the planner itself when reading the
    # world had spent the limit already: both an unknown outcome within the limit.
    assert code == 1 and '"status": "unknown"' in out
    assert "no answer within 0.3 s" in out or "within the time limit of 0.3 s" in out
    assert took < 0.3 + 3  # before: 24 s for 1,000 things (86 s on the world)


def test_a_small_request_pays_a_fork_not_a_new_interpreter() -> None:
    # The worker is forked from the loaded process (a few ms), not a fresh Python that
    # imports the workbench again: compared in the same run, in CPU time (the process's and
    # its children's), as machines differ and a loaded one makes wall time wait for a core.
    def cpu_of(run: Callable[[], object], n: int) -> float:
        def spent() -> float:
            children = resource.getrusage(resource.RUSAGE_CHILDREN)
            return time.process_time() + children.ru_utime + children.ru_stime

        start = spent()
        for _ in range(n):
            run()
        return (spent() - start) / n

    worker = cpu_of(lambda: bounded(lambda: 6 * 7, Limits.within(5)), 7)
    fresh_python = [sys.executable, "-c", "import kejia.workbench.dialogue.session"]
    fresh = cpu_of(lambda: subprocess.run(fresh_python, check=True), 3)
    assert worker < fresh / 3, (worker, fresh)


def test_a_request_over_its_memory_limit_says_so() -> None:
    limit = _address_space_mb() + 256  # room to run, none for 8 GB

    with pytest.raises(OutOfMemory, match=f"ran out of memory \\(limit {limit} MB\\)"):
        bounded(lambda: len(bytearray(8 * 2**30)), Limits.within(10), limit)
    assert bounded(lambda: len(bytearray(2**20)), Limits.within(10), limit) == 2**20


def _address_space_mb() -> int:
    status = Path("/proc/self/status").read_text()
    return next(int(line.split()[1]) // 1024 for line in status.splitlines()
                if line.startswith("VmSize"))


def test_bad_input_found_inside_the_worker_is_still_bad_input(tmp_path, capsys) -> None:
    code, out, _ = _plan(capsys, "--world", str(tmp_path / "none.yaml"), "Bring me the book.")
    assert code == 2 and out.startswith("kejia plan: ") and "none.yaml" in out
    code, out, _ = _plan(capsys, "--world", str(_cans(tmp_path, 2)), "The can is red.")
    assert code == 2 and "is not a task" in out


def escape_stops_the_twenty_cans_while_grounding(session: Session) -> None:
    """Esc (Session.cancel) during "Bring me 20 red cans."'s grounding ends the turn within
    a second with "Cancelled." (also used for the spare worker's request)."""
    replies = []
    turn = threading.Thread(target=lambda: replies.append(session.say("Bring me 20 red cans.")))
    try:
        turn.start()
        assert session.busy.wait(10)
        time.sleep(1)  # well inside the grounding, which clingo cannot interrupt
        cancelled = time.monotonic()
        session.cancel()
        turn.join(timeout=5)
        assert not turn.is_alive() and time.monotonic() - cancelled < 1
        assert replies[0].kind == "unknown" and replies[0].text == "Cancelled."
    finally:
        session.cancel()
        turn.join()
        session.close()


def test_escape_stops_a_request_that_is_grounding(tmp_path, transformer: Transformer) -> None:
    escape_stops_the_twenty_cans_while_grounding(
        Session(open_kb(tmp_path / "kb", _cans(tmp_path), builtin_world()), transformer,
                time_limit=60))


def test_tui_takes_the_limits_to_its_session(tmp_path) -> None:
    from kejia.workbench.kb_commands import _session

    arguments = build_parser().parse_args(["tui", "--kb", str(tmp_path / "kb"), "--time-limit",
                                           "2.5", "--memory-limit", "1000"])
    session = _session(arguments)
    try:
        assert (session.time_limit, session.memory_limit) == (2.5, 1000)
    finally:
        session.close()


@pytest.mark.slow
def test_why_over_a_large_kb_stops_at_the_time_limit(tmp_path, transformer) -> None:
    kb = open_kb(tmp_path / "kb", None, builtin_world())
    for n in range(611):
        kb.add(f"Fact {n}.", "assertion/state", [TaughtRule(f"bench_fact({n}).", "bench", "")],
               {})
    kb.close()
    session = Session(open_kb(tmp_path / "kb", None, builtin_world()), transformer,
                      time_limit=2)
    try:
        assert session.say("Put the green can on the table.").kind == "plan"
        start = time.monotonic()
        why = session.say("Why?")
        assert time.monotonic() - start < 2 + 3  # before: one plan per sentence, over 40 s
        # one guarded program checks them all, within the limit
        assert why.kind == "explanation" and "needs none of the sentences" in why.text
        assert "I checked" not in why.text
        # after a question, too: one program and one search (before: one question per
        # sentence, 65-88 of the 611 within the 2 s)
        assert session.say("What is on the board?").kind == "answer"
        start = time.monotonic()
        why = session.say("Why?")
        assert time.monotonic() - start < 2 + 3
        assert why.kind == "explanation" and "I know it from the world" in why.text
        assert "I checked" not in why.text
    finally:
        session.close()


def _kejia(*arguments: str) -> subprocess.Popen[str]:
    return subprocess.Popen([str(Path(sys.executable).parent / "kejia"), *arguments],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env={**os.environ, "PYTHONUNBUFFERED": "1"})


@pytest.mark.slow
def test_ctrl_c_stops_a_grounding_request_within_a_second(tmp_path) -> None:
    process = _kejia("plan", "--time-limit", "60", "--world", str(_cans(tmp_path)),
                     "Bring me 20 red cans.")
    time.sleep(4)  # started, and grounding in its worker
    interrupted = time.monotonic()
    process.send_signal(signal.SIGINT)
    try:
        out, err = process.communicate(timeout=5)
    finally:
        process.kill()
    assert time.monotonic() - interrupted < 1  # before: ignored until killed
    assert process.returncode == 130 and err.strip() == "kejia: interrupted"


@pytest.mark.slow
def test_a_blow_up_ends_at_the_memory_limit_with_a_clear_answer(tmp_path) -> None:
    # Every one of 999 cups (the book alone no longer blows up: the other cups are not
    # relevant to it, so they cost a few atoms a step). The worker grows slowly (about
    # 4 MB a CPU second from the 130 MB it is forked with: some 45 s of CPU to 300 MB),
    # so on a shared machine the time limit and the wait must not end it first (they
    # did, at 100 s and 60 s, under a full slow run): only the memory limit may.
    process = _kejia("plan", "--time-limit", "900", "--memory-limit", "300", "--world",
                     str(_things(tmp_path)), "Bring me every cup.")
    try:
        out, err = process.communicate(timeout=900)
    finally:
        process.kill()
    assert process.returncode == 1 and out.strip() == \
        "unknown: ran out of memory (limit 300 MB)"  # before: 640 MB taken, and no word
