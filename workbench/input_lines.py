"""Reading sentences from a file or standard input with bounded memory.

``--file /dev/zero`` or a file of one endless line must end with a clear error, not fill
the memory: the input is read in chunks, each line is cut off at ``MAX_LINE`` characters
(the LSNL's sentences are far shorter; the parser's own limit is 10,000) and the whole at
``MAX_BYTES``.
"""

from __future__ import annotations

import codecs
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import BinaryIO

from kejia.grammar.errors import KejiaError

MAX_LINE = 10_000  # characters in one line
MAX_BYTES = 64 * 1024 * 1024  # a whole input; a corpus of a million sentences fits
_CHUNK = 1 << 16


def read_lines(path: Path | str) -> Iterator[tuple[int, str]]:
    """(line number, line) of a file, or of standard input for ``-``.

    Raises:
        KejiaError: the file cannot be read, is not UTF-8, has a line longer than MAX_LINE
            or is larger than MAX_BYTES (naming the file, the line and the limit).
    """
    origin = "<stdin>" if str(path) == "-" else str(path)
    try:
        if origin == "<stdin>":
            yield from _lines(sys.stdin.buffer, origin)
        else:
            with open(path, "rb") as stream:
                yield from _lines(stream, origin)
    except OSError as error:
        raise KejiaError(f"{origin}: cannot read: {error.strerror or error}") from None


def _lines(stream: BinaryIO, origin: str) -> Iterator[tuple[int, str]]:
    decoder = codecs.getincrementaldecoder("utf-8")()
    pending, number, total = "", 1, 0
    while chunk := stream.read(_CHUNK):
        total += len(chunk)
        if total > MAX_BYTES:
            raise KejiaError(f"{origin}: larger than {MAX_BYTES // (1024 * 1024)} MB; split it "
                             "into smaller files")
        try:
            pending += decoder.decode(chunk)
        except UnicodeDecodeError as error:
            where = number + pending.count("\n") + chunk[:error.start].count(b"\n")
            offset = total - len(chunk) + error.start
            raise KejiaError(f"{origin}:{where}: not UTF-8 text (byte {offset} of the file)"
                             ) from None
        *complete, pending = pending.split("\n")
        for line in complete:
            yield number, _checked(line.rstrip("\r"), origin, number)
            number += 1
        _checked(pending, origin, number)
    if pending:
        yield number, pending.rstrip("\r")


def _checked(line: str, origin: str, number: int) -> str:
    if len(line) > MAX_LINE:
        raise KejiaError(f"{origin}:{number}: the line is longer than {MAX_LINE:,} characters "
                         "(a sentence of the LSNL is far shorter); one sentence per line")
    return line
