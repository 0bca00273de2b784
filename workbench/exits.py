"""Exit codes of the kejia CLI, and leaving quietly when a pipe closes."""

from __future__ import annotations

import os
import sys

EXIT_OK = 0  # success
EXIT_NEGATIVE = 1  # a negative answer: test failures, a benchmark below its target
EXIT_BAD_INPUT = 2  # bad input or usage: a message on stderr, never a traceback
EXIT_INTERNAL = 3  # a bug in kejia


def quiet_stdout() -> None:
    """Point stdout at /dev/null, so nothing fails again while Python shuts down."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
