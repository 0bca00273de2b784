"""pybullet, imported only when a scene is built: the rest of the workbench runs without it."""

from __future__ import annotations

import ctypes
import os
import sys
from typing import Any

from kejia.sim_bridge.dimensions import SimError


def bullet_client() -> Any:
    """A new pybullet client in DIRECT mode (no window), or a SimError saying how to install it.

    pybullet prints its build time and ``argv[0]=`` when it loads and connects; standard
    output and error point at /dev/null meanwhile, so ``--json`` stays JSON and the
    user sees only the workbench's own messages.
    """
    sys.stdout.flush()
    sys.stderr.flush()
    saved = {fd: os.dup(fd) for fd in (1, 2)}
    try:
        with open(os.devnull, "w") as devnull:
            for fd in saved:
                os.dup2(devnull.fileno(), fd)
            try:
                import pybullet
                from pybullet_utils.bullet_client import BulletClient
            except ImportError:
                raise SimError("the simulation needs pybullet: pip install -e '.[sim]' "
                               "(Linux x86-64 wheels exist up to Python 3.11; newer Pythons "
                               "build it from source)") from None
            client = BulletClient(connection_mode=pybullet.DIRECT)
            ctypes.CDLL(None).fflush(None)  # C's buffered text goes to /dev/null, not later
            return client
    finally:
        for fd, copy in saved.items():
            os.dup2(copy, fd)
            os.close(copy)
