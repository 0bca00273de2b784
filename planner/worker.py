"""Running a request where it can be stopped: a forked worker process, killed at the deadline.

clingo cannot interrupt grounding, and a grounding that blows up holds the interpreter
(Ctrl-C waits for it). So a request that may ground runs in a child process forked from
this one: it inherits everything already loaded (rules, KB, world) for a few
milliseconds (8–16 ms here, against a 30–100 ms plan; a long-lived worker would need
the state sent over for each request), and it is killed when the deadline passes, when
the caller cancels (the TUI's Esc) or when this process is interrupted (Ctrl-C). An
address-space limit (``RLIMIT_AS``) turns a blow-up into `OutOfMemory` instead of a
swapping machine. Inside a worker, `bounded` simply calls (no worker of a worker).
"""

from __future__ import annotations

import gc
import multiprocessing
import os
import pickle
import resource
import signal
import threading
import time
import warnings
from collections.abc import Callable
from multiprocessing.connection import Connection
from typing import Any, TypeVar, cast

from kejia.planner.solving import Limits, OutOfTime, PlanningError

__all__ = ["Cancelled", "OutOfMemory", "bounded", "default_memory_limit", "in_worker"]

T = TypeVar("T")

GRACE = 0.5  # seconds a worker has past the deadline to send the answer it stopped at
POLL = 0.05  # how often the waiting side looks at a cancel (the TUI's Esc)
_inside = False  # set in a worker process


class Cancelled(OutOfTime):
    """The caller cancelled the request (the TUI's Esc) before its answer."""


class OutOfMemory(PlanningError):
    """The request's worker reached the memory limit."""

    def __init__(self, megabytes: int) -> None:
        super().__init__(f"ran out of memory (limit {megabytes} MB)")
        self.megabytes = megabytes

    def __reduce__(self) -> tuple[Any, ...]:
        return (OutOfMemory, (self.megabytes,))


def default_memory_limit() -> int:
    """The memory a request may take by default (MB): half the machine, at most 4 GB."""
    try:
        total = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") // 2**20
    except (ValueError, OSError):
        return 4096
    return max(256, min(4096, total // 2))


def in_worker() -> bool:
    """Whether this process is a request's worker."""
    return _inside


def bounded(call: Callable[[], T], limits: Limits, memory_mb: int | None = None,
            cancel: threading.Event | None = None) -> T:
    """``call()`` in a forked worker: its value, or its exception raised here.

    Raises:
        OutOfTime: no answer by the deadline (plus a short grace); the worker is killed.
        Cancelled: `cancel` was set first.
        OutOfMemory: the worker reached `memory_mb`.
    """
    if _inside:
        return call()
    context = multiprocessing.get_context("fork")
    receiver, sender = context.Pipe(duplex=False)
    worker = context.Process(target=_work, args=(call, sender, limits, memory_mb), daemon=True)
    with warnings.catch_warnings():  # Python 3.12+ warns of fork in a threaded process (the
        # TUI): the worker takes no lock of another thread (no I/O, no logging), so it is safe
        warnings.filterwarnings("ignore", "This process .* is multi-threaded",
                                DeprecationWarning)
        worker.start()
    sender.close()
    try:
        return cast(T, _wait(worker, receiver, limits, memory_mb, cancel))
    finally:  # also on Ctrl-C in this process: the worker must not outlive the request
        if worker.is_alive():
            worker.kill()
        worker.join()
        receiver.close()


def _wait(worker: Any, receiver: Connection, limits: Limits, memory_mb: int | None,
          cancel: threading.Event | None) -> Any:
    stop = limits.deadline + GRACE
    while not receiver.poll(min(POLL, max(0.0, stop - time.monotonic()))):
        if cancel is not None and cancel.is_set():
            raise Cancelled("cancelled")
        if time.monotonic() >= stop:
            raise OutOfTime(f"no answer within {limits.seconds:g} s")
    try:
        kind, value = receiver.recv()
    except (EOFError, OSError):  # the worker died without a word (a signal, the kernel)
        worker.join()
        if memory_mb is not None:
            raise OutOfMemory(memory_mb) from None
        raise PlanningError(f"the request's worker stopped (exit code {worker.exitcode})"
                            ) from None
    if kind == "memory":
        raise OutOfMemory(memory_mb or 0)
    if kind == "error":
        raise value
    return value


def _work(call: Callable[[], Any], sender: Connection, limits: Limits,
          memory_mb: int | None) -> None:
    """The worker: compute, send the value or the exception back, exit."""
    global _inside
    _inside = True
    gc.freeze()  # the collector must not walk (and so copy) every page inherited
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the waiting side stops us, not Ctrl-C
    _die_with_parent()
    if limits.deadline != float("inf"):  # in case the waiting side is gone (killed)
        signal.signal(signal.SIGALRM, signal.SIG_DFL)
        signal.setitimer(signal.ITIMER_REAL, limits.remaining() + 4 * GRACE)
    if memory_mb is not None:
        _limit_memory(memory_mb)
    try:
        message: tuple[str, Any] = ("value", call())
    except MemoryError:
        message = ("memory", None)
    except RuntimeError as error:
        message = ("memory", None) if "bad_alloc" in str(error) else ("error", error)
    except BaseException as error:  # noqa: BLE001 - every failure goes back to the caller
        message = ("error", error)
    sender.send(_picklable(message))
    sender.close()


def _picklable(message: tuple[str, Any]) -> tuple[str, Any]:
    """The message, or its exception as a PlanningError when it does not survive pickling."""
    try:
        pickle.loads(pickle.dumps(message))
    except MemoryError:
        return ("memory", None)
    except Exception as error:  # noqa: BLE001 - the caller still gets words, not a hang
        value = message[1]
        return ("error", PlanningError(str(value) if message[0] == "error" else
                                       f"the answer could not be sent back: {error}"))
    return message


def _limit_memory(megabytes: int) -> None:
    _, hard = resource.getrlimit(resource.RLIMIT_AS)
    wanted = megabytes * 2**20
    if hard != resource.RLIM_INFINITY:
        wanted = min(wanted, hard)
    resource.setrlimit(resource.RLIMIT_AS, (wanted, hard))


def _die_with_parent() -> None:
    """Ask Linux to kill the worker when the process that waits for it dies."""
    try:
        import ctypes

        libc = ctypes.CDLL(None)
        libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):  # not Linux: the alarm above still ends it
        pass
