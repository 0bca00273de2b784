"""The KB layer's error, and OS errors said in the user's words."""

from __future__ import annotations

import errno

from kejia.grammar.errors import KejiaError


class KnowledgeBaseError(KejiaError):
    """A knowledge base folder that cannot be used; the message says where and why."""


_REASONS = {
    errno.ELOOP: "it is a symbolic link, and kejia follows no links inside a KB folder",
    errno.EINVAL: "it is not a regular file",
    errno.ENOSPC: "the disk is full (no space left on the device)",
    errno.EDQUOT: "the disk quota is used up",
}


def reason(error: OSError) -> str:
    """Why an OS call failed, in words (a link, a full disk, …)."""
    return _REASONS.get(error.errno or 0) or error.strerror or str(error)
