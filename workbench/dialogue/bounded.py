"""A request's outcome within its limits: the worker's answer, or why there is none.

The request runs in a worker (`kejia.planner.worker.bounded`); the deadline, a cancel and
the memory limit become a `NoPlanWithin` whose reason says which ("no answer within
2 s", "cancelled", "ran out of memory (limit 4096 MB)"), so the CLI exits 1 and the
dialogue says it, as for any plan not found within the limits.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from typing import TypeVar

from kejia.planner.outcomes import NoPlanWithin
from kejia.planner.solving import Limits, OutOfTime, PlanningError
from kejia.planner.worker import Cancelled, OutOfMemory, Spare, bounded

__all__ = ["stopped", "within", "within_spare"]

T = TypeVar("T")


def within(call: Callable[[], T], limits: Limits, memory_mb: int | None = None,
           cancel: threading.Event | None = None) -> T | NoPlanWithin:
    """``call()`` run where it can be stopped; a NoPlanWithin when it was stopped."""
    try:
        return bounded(call, limits, memory_mb, cancel)
    except (OutOfTime, OutOfMemory) as error:
        return stopped(error, limits)


def within_spare(spare: Spare, function: Callable[..., T], arguments: tuple[object, ...],
                 limits: Limits, memory_mb: int | None = None,
                 cancel: threading.Event | None = None) -> T | NoPlanWithin:
    """``function(context, *arguments)`` in a worker forked ahead of time; as `within`."""
    try:
        return spare.run(function, arguments, limits, memory_mb, cancel)
    except (OutOfTime, OutOfMemory) as error:
        return stopped(error, limits)


def stopped(error: PlanningError, limits: Limits) -> NoPlanWithin:
    """The outcome of a request stopped by its deadline, a cancel or the memory limit."""
    spent = limits.seconds - limits.remaining() if limits.seconds != float("inf") else 0.0
    if isinstance(error, Cancelled):
        return NoPlanWithin("cancelled", 0, limits.seconds, spent, cancelled=True)
    return NoPlanWithin(str(error), 0, limits.seconds, spent)
