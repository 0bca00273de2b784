"""Crash-safe files: whole-file replacement and append-only logs.

A file is replaced by writing a temp file in the same folder, flushing and fsyncing it,
renaming it over the old one and fsyncing the folder: a crash at any moment leaves
either the old or the new content, never a mix. A crash can leave the temp file
behind, so readers sweep them (`sweep`).
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path

TEMP_SUFFIX = ".kejia-tmp"


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_MODE = 0o666 & ~_umask()


def write_atomic(path: Path, text: str) -> None:
    """Replace `path` with `text` so that a crash leaves the old or the new file."""
    handle, temp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=TEMP_SUFFIX, dir=path.parent)
    try:
        os.fchmod(handle, _MODE)  # mkstemp's 0600 would make the KB private by accident
        with os.fdopen(handle, "w", encoding="utf-8") as file:
            file.write(text)
            file.flush()
            os.fsync(file.fileno())
        os.replace(temp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temp)
        raise
    fsync_folder(path.parent)


def append_line(path: Path, line: str) -> None:
    """Append one line to a log and make it durable before returning.

    A last line torn by a crash (no newline at its end) is ended first, so that the new
    line stays a line of its own.
    """
    with open(path, "a+b") as file:
        torn = False
        if file.seek(0, os.SEEK_END) > 0:
            file.seek(-1, os.SEEK_END)
            torn = file.read(1) != b"\n"
        file.write((b"\n" if torn else b"") + line.rstrip("\n").encode("utf-8") + b"\n")
        file.flush()
        os.fsync(file.fileno())


def fsync_folder(folder: Path) -> None:
    """Make a rename or a new file in `folder` durable."""
    handle = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(handle)
    finally:
        os.close(handle)


def sweep(folder: Path) -> list[Path]:
    """Remove temp files that a crash left in `folder`; the removed paths."""
    stray = sorted(folder.glob(f".*{TEMP_SUFFIX}"))
    for path in stray:
        with contextlib.suppress(FileNotFoundError):
            path.unlink()
    return stray
