"""Chinese turns that speak about the dialogue (为什么？ 撤销。 忘记上一句。 忘记 …。).

The words are data (``rules/lexicon/zh/acts.yaml``); `zh_act` gives the act of a Chinese
turn as ``dialogue_acts.read_act`` gives an English one's.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import kejia.rules
from kejia.grammar._yaml import Checker, LineDict, load_yaml_file

ACTS = ("undo", "forget_last", "why", "do", "forget")
_FILE = Path(kejia.rules.__file__).parent / "lexicon" / "zh" / "acts.yaml"  # the default
_SIGNS = "。？！.?! "


@lru_cache(maxsize=1)
def act_words(path: Path = _FILE) -> dict[str, tuple[str, ...]]:
    """Each act's Chinese words, from the acts file."""
    document = load_yaml_file(path)
    check = Checker(str(path))
    if not isinstance(document, LineDict) or "acts" not in document:
        raise check.fail(1, "a Chinese acts file needs 'acts:'")
    acts = check.mapping(document["acts"], document.line_of("acts"), "'acts'", ACTS,
                         example="{why: [为什么]}")
    return {act: tuple(str(w) for w in check.listing(acts[act], acts.line_of(act), f"'{act}'"))
            for act in acts}


def zh_act(text: str) -> tuple[str, str] | None:
    """The act of a Chinese turn and its sentence (for forget), or None for an LSNL sentence."""
    plain = "".join(text.split())
    key = plain.rstrip(_SIGNS)
    table = act_words()
    for act in ("undo", "forget_last", "why", "do"):
        if key in table.get(act, ()):
            return act, ""
    for word in sorted(table.get("forget", ()), key=len, reverse=True):
        if key.startswith(word) and len(key) > len(word):
            sentence = plain[len(word):].strip("“”\"「」")
            return "forget", sentence if sentence[-1:] in _SIGNS else sentence + "。"
    return None
