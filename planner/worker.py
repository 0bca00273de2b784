"""Running a request where it can be stopped: a forked worker process, killed at the deadline.

clingo cannot interrupt grounding, and a grounding that blows up holds the interpreter
(Ctrl-C waits for it). So a request that may ground runs in a child process forked from
this one: it inherits everything already loaded (rules, KB, world), and it is killed when
the deadline passes, when the caller cancels (the TUI's Esc) or when this process is
interrupted (Ctrl-C). An address-space limit (``RLIMIT_AS``) turns a blow-up into
`OutOfMemory` instead of a swapping machine. Inside a worker, `bounded` simply calls (no
worker of a worker).

A fork is not free (page tables, then a copy of each page either side writes), so a
long-lived dialogue forks a `Spare` ahead of time, while the user types: it waits with
what it inherited and takes one call, a function by name and its arguments, so only the
call's own work lies in the request's path. The worker is a bare ``os.fork`` (no
multiprocessing bootstrap) that leaves with ``os._exit``.
"""

from __future__ import annotations

import gc
import os
import pickle
import resource
import signal
import threading
import time
import warnings
from collections.abc import Callable
from multiprocessing.connection import Connection, Pipe
from typing import Any, TypeVar, cast

from kejia.planner.solving import Limits, OutOfTime, PlanningError

__all__ = ["Cancelled", "OutOfMemory", "Spare", "bounded", "default_memory_limit",
           "in_worker"]

T = TypeVar("T")

GRACE = 0.5  # seconds a worker has past the deadline to send the answer it stopped at
POLL = 0.05  # how often the waiting side looks at a cancel (the TUI's Esc)
_PR_SET_PDEATHSIG = 1
_inside = False  # set in a worker process
_libc: Any = None  # loaded once here: loading it in each worker cost it 7 ms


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
    """``call()`` in a worker forked now: its value, or its exception raised here.

    Raises:
        OutOfTime: no answer by the deadline (plus a short grace); the worker is killed.
        Cancelled: `cancel` was set first.
        OutOfMemory: the worker reached `memory_mb`.
    """
    if _inside:
        return call()
    worker = _Worker(lambda connection: _answer(connection, call, limits, memory_mb))
    return cast(T, worker.wait(limits, memory_mb, cancel))


class Spare:
    """A worker forked ahead of time; `run` gives it one call, ``function(context, …)``.

    It holds a copy of this process as it was when made, `context` (the session) too: the
    caller makes a new one after anything the call may read has changed (`key` says for
    which state it was made).
    """

    def __init__(self, key: object, context: object) -> None:
        self.key = key
        self._context = context
        # Not killed with the thread that forks it (Linux's rule for a dying parent: the
        # TUI forks from a turn's thread, which ends at once): it leaves when the pipe
        # closes, and its call's alarm ends it
        self._worker: _Worker | None = _Worker(lambda c: _wait_for_call(c, context),
                                               with_thread=False)

    @property
    def ready(self) -> bool:
        """Whether it still waits for its call (alive, not used)."""
        return self._worker is not None and self._worker.alive()

    def run(self, function: Callable[..., T], arguments: tuple[Any, ...], limits: Limits,
            memory_mb: int | None = None, cancel: threading.Event | None = None) -> T:
        """``function(context, *arguments)`` in the spare (see `bounded`).

        The function goes by name and the arguments by pickle; what does not pickle is
        run in a worker forked now.
        """
        worker, self._worker = self._worker, None
        if worker is None:
            raise PlanningError("a spare worker takes one call")
        try:
            worker.connection.send((function, arguments, limits, memory_mb))
        except (OSError, pickle.PicklingError, AttributeError, TypeError):
            worker.close()
            context = self._context
            return bounded(lambda: function(context, *arguments), limits, memory_mb,
                           cancel)
        return cast(T, worker.wait(limits, memory_mb, cancel))

    def close(self) -> None:
        """Stop it (unused)."""
        worker, self._worker = self._worker, None
        if worker is not None:
            worker.close()


class _Worker:
    """A forked child running `job(connection)`, then leaving with ``os._exit``."""

    def __init__(self, job: Callable[[Connection], None], with_thread: bool = True) -> None:
        _load_libc()
        self.connection, theirs = Pipe(duplex=True)
        with warnings.catch_warnings():  # Python 3.12+ warns of fork in a threaded process
            # (the TUI): the worker takes no lock of another thread (no I/O, no logging)
            warnings.filterwarnings("ignore", ".* multi-threaded", DeprecationWarning)
            self.pid = os.fork()
        if self.pid == 0:  # the worker
            code = 0
            try:
                self.connection.close()
                _become_worker(with_thread)
                job(theirs)
            except BaseException:  # noqa: BLE001 - nothing may escape into the caller's code
                code = 1
            os._exit(code)
        theirs.close()
        self.exitcode: int | None = None

    def alive(self) -> bool:
        if self.exitcode is not None:
            return False
        pid, status = os.waitpid(self.pid, os.WNOHANG)
        if pid == 0:
            return True
        self.exitcode = os.waitstatus_to_exitcode(status)
        return False

    def close(self) -> None:
        """Kill the worker if it still runs, and reap it."""
        if self.exitcode is None:
            try:
                os.kill(self.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            self.exitcode = os.waitstatus_to_exitcode(os.waitpid(self.pid, 0)[1])
        self.connection.close()

    def wait(self, limits: Limits, memory_mb: int | None,
             cancel: threading.Event | None) -> Any:
        """The answer; the worker is gone when this returns (also on Ctrl-C here)."""
        try:
            return self._answer(limits, memory_mb, cancel)
        finally:
            self.close()

    def _answer(self, limits: Limits, memory_mb: int | None,
                cancel: threading.Event | None) -> Any:
        stop = limits.deadline + GRACE
        while not self.connection.poll(min(POLL, max(0.0, stop - time.monotonic()))):
            if cancel is not None and cancel.is_set():
                raise Cancelled("cancelled")
            if time.monotonic() >= stop:
                raise OutOfTime(f"no answer within {limits.seconds:g} s")
        try:
            kind, value = self.connection.recv()
        except (EOFError, OSError):  # the worker died without a word (a signal, the kernel)
            self.close()
            if memory_mb is not None:
                raise OutOfMemory(memory_mb) from None
            raise PlanningError("the request's worker stopped (exit code "
                                f"{self.exitcode})") from None
        if kind == "memory":
            raise OutOfMemory(memory_mb or 0)
        if kind == "error":
            raise value
        # it leaves right after sending: reaped here, its CPU time is the caller's to count
        self.exitcode = os.waitstatus_to_exitcode(os.waitpid(self.pid, 0)[1])
        return value


def _become_worker(with_thread: bool) -> None:
    global _inside
    _inside = True
    gc.freeze()  # the collector must not walk (and so copy) every page inherited
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the waiting side stops us, not Ctrl-C
    if _libc and with_thread:  # Linux kills the worker when the thread that waits for it
        _libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)  # (and forked it) dies


def _wait_for_call(connection: Connection, context: object) -> None:
    """A spare: wait for its call (the caller gone: leave), then answer it."""
    try:
        function, arguments, limits, memory_mb = connection.recv()
    except (EOFError, OSError):
        return
    _answer(connection, lambda: function(context, *arguments), limits, memory_mb)


def _answer(connection: Connection, call: Callable[[], Any], limits: Limits,
            memory_mb: int | None) -> None:
    """Compute within the limits, send the value or the exception back."""
    if limits.deadline != float("inf"):  # in case the waiting side is gone (killed)
        signal.signal(signal.SIGALRM, signal.SIG_DFL)
        signal.setitimer(signal.ITIMER_REAL, max(0.01, limits.remaining() + 4 * GRACE))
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
    connection.send(_picklable(message))
    connection.close()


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


def _load_libc() -> None:
    """The C library, for prctl (not Linux: none, and the worker's alarm still ends it)."""
    global _libc
    if _libc is None:
        try:
            import ctypes  # here, not at start-up: most commands never fork

            _libc = ctypes.CDLL(None)
            _libc.prctl  # noqa: B018 - not Linux: no prctl
        except (OSError, AttributeError):
            _libc = False
