"""Crash-safe files: whole-file replacement and append-only logs.

A file is replaced by writing a temp file in the same folder, flushing and fsyncing it,
renaming it over the old one and fsyncing the folder: a crash at any moment leaves
either the old or the new content, never a mix. A crash can leave the temp file
behind, so readers sweep them (`sweep`).

Files are opened without following symbolic links (``O_NOFOLLOW``) and must be regular
files: a link planted in a folder cannot make kejia read or append outside it. Bytes
go out through ``os.write``, so a full disk is an `OSError` the caller can report.
"""

from __future__ import annotations

import contextlib
import errno
import os
import stat
import tempfile
from collections.abc import Sequence
from pathlib import Path

TEMP_SUFFIX = ".kejia-tmp"
_NOFOLLOW = os.O_NOFOLLOW | os.O_CLOEXEC | os.O_NONBLOCK  # NONBLOCK: a FIFO must not hang us


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_MODE = 0o666 & ~_umask()


def write_atomic(path: Path, text: str, durable: bool = True) -> None:
    """Replace `path` with `text` so that a crash leaves the old or the new file.

    The rename replaces a symbolic link at `path` itself; it never writes through it.
    Without `durable`, nothing is synced: a killed process still leaves the old or the
    new file (the kernel has both), but a power cut may leave the old one.
    """
    write_atomic_parts(path, [text.encode("utf-8")], durable)


def write_atomic_parts(path: Path, parts: Sequence[bytes | bytearray],
                       durable: bool = True) -> None:
    """`write_atomic` of the bytes of `parts`, one after the other (none joined in memory)."""
    handle, temp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=TEMP_SUFFIX, dir=path.parent)
    try:
        os.fchmod(handle, _MODE)  # mkstemp's 0600 would make the file private by accident
        for part in parts:
            _write_all(handle, part)
        if durable:
            os.fsync(handle)
        os.close(handle)
        handle = -1
        os.replace(temp, path)
    except BaseException:
        if handle >= 0:
            os.close(handle)
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temp)
        raise
    if durable:
        fsync_folder(path.parent)


def append_line(path: Path, line: str) -> None:
    """Append one line to a log and make it durable before returning.

    A last line torn by a crash (no newline at its end) is ended first, so that the new
    line stays a line of its own.
    """
    handle = _open_regular(path, os.O_RDWR | os.O_APPEND | os.O_CREAT)
    try:
        size = os.fstat(handle).st_size
        torn = size > 0 and os.pread(handle, 1, size - 1) != b"\n"
        _write_all(handle, (b"\n" if torn else b"") + line.rstrip("\n").encode("utf-8") + b"\n")
        os.fsync(handle)
    finally:
        os.close(handle)


def read_bytes(path: Path) -> bytes:
    """The content of a regular file, read without following a symbolic link."""
    handle = _open_regular(path, os.O_RDONLY)
    try:
        chunks = []
        while chunk := os.read(handle, 1 << 16):
            chunks.append(chunk)
        return b"".join(chunks)
    finally:
        os.close(handle)


def _open_regular(path: Path, flags: int) -> int:
    """A descriptor on `path`; OSError if it is a link (ELOOP) or not a regular file."""
    handle = os.open(path, flags | _NOFOLLOW, _MODE)
    if not stat.S_ISREG(os.fstat(handle).st_mode):
        os.close(handle)
        raise OSError(errno.EINVAL, "not a regular file", str(path))
    os.set_blocking(handle, True)
    return handle


def _write_all(handle: int, data: bytes | bytearray) -> None:
    with memoryview(data) as view:  # released at once, also on an error: a bytearray
        done = 0  # kept by the caller may be resized later
        while done < len(view):
            done += os.write(handle, view[done:])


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
