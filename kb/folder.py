"""Guarding a KB folder: one process at a time, regular files only, no file cut short.

The folder is locked with the operating system (flock on the folder itself), so the
lock lasts exactly as long as the process holds the KB open, and no file in the folder
can be deleted to get around it. A symbolic link inside the folder is refused: a
planted link must not make kejia append to or overwrite a file elsewhere.
knowledge.yaml ends with `END`; a file without that line was cut short.
"""

from __future__ import annotations

import fcntl
import os
import stat
from pathlib import Path
from typing import Any

from kejia.grammar._yaml import load_yaml_text
from kejia.grammar.errors import KejiaError
from kejia.kb import atomic
from kejia.kb._errors import KnowledgeBaseError, reason

KNOWLEDGE = "knowledge.yaml"
WORLD = "world.yaml"
HISTORY = "history.jsonl"
DIALOGUE = "dialogue.yaml"
END = "# end of the knowledge base\n"  # the last line: a file without it was cut short
_RECOVER = ("kejia kb recover rebuilds it from history.jsonl (the damaged file is kept "
            "beside it)")


def check_files(folder: Path) -> None:
    """Each KB file that exists is a regular file: a link could lead kejia outside."""
    for name in (KNOWLEDGE, WORLD, HISTORY, DIALOGUE):
        try:
            mode = os.lstat(folder / name).st_mode
        except FileNotFoundError:
            continue
        if stat.S_ISLNK(mode):
            raise KnowledgeBaseError(
                f"{folder / name}: a symbolic link; kejia follows no links inside a KB "
                "folder (so that nothing outside it is read or overwritten): put the file "
                "itself there")
        if not stat.S_ISREG(mode):
            raise KnowledgeBaseError(f"{folder / name}: not a file; move it away")


def lock_folder(folder: Path) -> int:
    """An flock on the folder itself, for as long as the returned descriptor is open.

    The lock belongs to the open folder, not to a file in it: deleting or replacing a
    file cannot let a second process in.
    """
    try:
        handle = os.open(folder, os.O_RDONLY | os.O_DIRECTORY | os.O_CLOEXEC)
    except OSError as error:
        raise KnowledgeBaseError(f"{folder}: cannot use this folder for a KB: "
                                 f"{reason(error)}") from None
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(handle)
        raise KnowledgeBaseError(f"{folder}: this knowledge base is open in another kejia "
                                 "(close it there first)") from None
    except OSError as error:
        os.close(handle)
        raise KnowledgeBaseError(f"{folder}: cannot lock the KB folder: {reason(error)}"
                                 ) from None
    return handle


def knowledge_text(path: Path) -> str:
    """knowledge.yaml's text, read without following a link."""
    try:
        return atomic.read_bytes(path).decode("utf-8")
    except OSError as error:
        raise KnowledgeBaseError(f"{path}: cannot read it: {reason(error)}") from None
    except UnicodeDecodeError as error:
        raise KnowledgeBaseError(f"{path}: not UTF-8 text (byte {error.start}); "
                                 f"{_RECOVER}") from None


def parse_knowledge(path: Path, text: str) -> Any:
    """The YAML document of knowledge.yaml's text; an error if it was cut short."""
    ended = text.endswith((END, END.rstrip("\n")))
    try:
        document = load_yaml_text(text, str(path))
    except KejiaError as error:
        hint = "" if ended else f" (the file ends early, as if cut short: {_RECOVER})"
        raise KnowledgeBaseError(f"{error}{hint}") from None
    legacy = isinstance(document, dict) and document.get("format_version") == 1
    if not ended and not legacy:
        raise KnowledgeBaseError(
            f"{path}: ends before its last line {END.strip()!r}, so it was cut short (or "
            f"edited after that line); {_RECOVER}")
    return document
