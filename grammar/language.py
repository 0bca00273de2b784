"""Which language a sentence is in: English, or Chinese when it holds CJK characters.

The LSNL has two grammars onto the same DRS (``lsnl.lark`` and ``lsnl_zh.lark``);
a text is Chinese as soon as one of its characters is a CJK ideograph or a CJK sign
(``。``, ``，``, ``？``), English otherwise. ``--lang`` forces one.
"""

from __future__ import annotations

LANGUAGES = ("en", "zh")

# CJK ideographs (the unified block and extension A), CJK punctuation, full-width forms.
_RANGES = ((0x3000, 0x303F), (0x3400, 0x4DBF), (0x4E00, 0x9FFF), (0xF900, 0xFAFF),
           (0xFF00, 0xFFEF))


def is_cjk(char: str) -> bool:
    """Whether one character is a CJK ideograph or sign."""
    code = ord(char)
    return any(low <= code <= high for low, high in _RANGES)


def detect_language(text: str) -> str:
    """``'zh'`` when `text` holds a CJK character, else ``'en'``."""
    return "zh" if any(is_cjk(char) for char in text if ord(char) >= 0x3000) else "en"


_forced: list[str] = []  # set by --lang: the language of every text, whatever its characters


def force_language(language: str | None) -> None:
    """Read every text as `language` ('en' or 'zh'); None: detect it from the text again."""
    if language is not None and language not in LANGUAGES:
        raise ValueError(f"unknown language {language!r}; the languages are "
                         + ", ".join(LANGUAGES))
    _forced[:] = [language] if language else []


def language_of(text: str) -> str:
    """The language `text` is read in: the forced one (--lang), else the detected one."""
    return _forced[0] if _forced else detect_language(text)
