"""The Chinese LSNL's refusals in Chinese: templates in ``rules/replies/errors.zh.yaml``.

The segmenter and the parser of the Chinese grammar say what is wrong with these words
(an unknown word and the words it is close to, a sentence that ends too soon, a word
that cannot stand where it stands and what could); the file is read and checked once,
its keys and the ``{fields}`` each template may use fixed here.
"""

from __future__ import annotations

import string
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from kejia.grammar._yaml import Checker, load_yaml_file

# Each message and the fields its template may use.
MESSAGES: dict[str, tuple[str, ...]] = {
    "unknown_word": ("word",),
    "did_you_mean": ("words",),
    "did_you_mean_or": (),
    "add_the_word": (),
    "too_many_words": ("count",),
    "ends_too_soon": (),
    "unexpected": ("word",),
    "expected": ("words",),
    "expected_and": (),
    "keyword": ("word",),
    "keyword_or": (),
}


@dataclass(frozen=True)
class ZhErrors:
    """The templates of one errors file, checked."""

    source: str
    messages: dict[str, str]
    terminals: dict[str, str]

    def say(self, key: str, **fields: object) -> str:
        """The message `key` with its fields filled in."""
        return self.messages[key].format(**fields)

    def terminal(self, name: str) -> str | None:
        """What the list of what may come calls the grammar's terminal `name` (None: nothing)."""
        return self.terminals.get(name)

    def did_you_mean(self, words: list[str]) -> str:
        """The hint of an unknown word, e.g. 你是不是想说“桌子”、“瓶子”或“罐子”？ with 、 and 或."""
        quoted = [self.say("keyword", word=word) for word in words]
        last = self.say("did_you_mean_or").join(quoted[-2:])
        return self.say("did_you_mean", words=self.say("expected_and").join([*quoted[:-2], last]))

    def keywords(self, words: list[str]) -> str:
        """“在”或“把”: the grammar's own words a terminal stands for."""
        return self.say("keyword_or").join(self.say("keyword", word=word) for word in words)


def errors_path() -> Path:
    """``rules/replies/errors.zh.yaml`` of the workbench."""
    import kejia.rules

    return Path(kejia.rules.__file__).resolve().parent / "replies" / "errors.zh.yaml"


@lru_cache(maxsize=1)
def zh_errors() -> ZhErrors:
    """The shipped Chinese error templates (read and checked once per process)."""
    return load(errors_path())


def load(path: Path) -> ZhErrors:
    """The templates of `path`; RuleModuleError naming file:line if it is malformed."""
    check = Checker(str(path))
    top = check.mapping(load_yaml_file(path), 1, "an errors file",
                        ("schema", "language", "messages", "terminals"),
                        ("schema", "language", "messages", "terminals"))
    if top["language"] != "zh":
        raise check.fail(top.line_of("language"), f"language must be 'zh'; got {top['language']!r}")
    section = check.mapping(top["messages"], top.line_of("messages"), "'messages'",
                            tuple(MESSAGES), tuple(MESSAGES))
    messages: dict[str, str] = {}
    for key, allowed in MESSAGES.items():
        line = section.line_of(key)
        text = check.text(section[key], line, f"message '{key}'", example="不认识的词“{word}”")
        try:
            fields = {name for _, name, _, _ in string.Formatter().parse(text) if name is not None}
        except ValueError as error:
            raise check.fail(line, f"message '{key}' is no template: {error}") from None
        unknown = sorted(fields - set(allowed))
        if unknown:
            raise check.fail(line, f"message '{key}' has no field {{{unknown[0]}}}; its fields "
                             "are: " + (", ".join(allowed) or "none"))
        messages[key] = text
    terminals = check.mapping(top["terminals"], top.line_of("terminals"), "'terminals'")
    named = {str(name): check.text(words, terminals.line_of(name), f"terminal '{name}'",
                                   example="名词（书、桌子……）")
             for name, words in terminals.items()}
    return ZhErrors(str(path), messages, named)
