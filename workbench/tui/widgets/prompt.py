"""The prompt: one line to say things to the robot, its history, word completion and errors.

Completion offers the rest of the word under the cursor from the LSNL's vocabulary (the
lexicon), among the words the grammar allows there ("Nothing may f" → "fall", not "for"),
shown dimmed after the cursor; Tab or → takes it. ↑ and ↓ walk through what was
said before. Under the prompt, the parse error of what is typed so far, with its caret.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable

from rich.console import Group, RenderableType
from rich.text import Text
from textual.binding import Binding
from textual.reactive import reactive
from textual.suggester import Suggester
from textual.widget import Widget
from textual.widgets import Input

from kejia.grammar.errors import cells
from kejia.grammar.language import language_of
from kejia.grammar.lexicon import Lexicon
from kejia.kb.world import World
from kejia.workbench.tui.widgets._text import plain, printable

_LAST_WORD = re.compile(r"[A-Za-z][A-Za-z'-]*\Z")
_CARET = re.compile(r"\s*\^+\s*\Z")


def being_typed(text: str, column: int) -> bool:
    """Whether an error at `column` (from 1) is only the end of an unfinished sentence.

    That is: the error lies past the end of the text, or in the word still being typed
    (no space or sign after it yet).
    """
    tail = text[column - 1:]
    return column > len(text.rstrip()) or bool(tail) and not any(
        c.isspace() for c in tail) and tail[-1].isalnum()


def typing_hint(text: str, column: int, message: str) -> str:
    """What to show under a sentence still being typed: one line, or nothing.

    A word still being typed is no error yet (the completion offers the rest of it); a
    sentence that stops too soon shows only what may come next, on one line.
    """
    if column <= len(text.rstrip()):
        return ""
    lines = [line for line in message.splitlines() if line.strip()]
    return "… " + lines[-1].strip() if len(lines) > 1 else ""


def complete(value: str, words: Iterable[str]) -> str | None:
    """`value` with its last word completed to the first of `words` it begins, if any.

    The user's own letters are kept as typed ("Gr" → "Green"); `words` are lower case,
    in the order to prefer them. A word that is whole already is not lengthened.
    """
    match = _LAST_WORD.search(value)
    if match is None:
        return None
    stem = match.group().lower()
    if stem in words:
        return None  # a whole word already: no ghost letters after "on" or "table"
    for word in words:
        if len(word) > len(stem) and word.startswith(stem):
            return value + word[len(stem):]
    return None


def complete_chinese(value: str, next_words: Callable[[str], set[str] | None]) -> str | None:
    """`value` with the Chinese word being typed completed ("从餐厅拿两罐啤" → "…啤酒").

    Chinese has no spaces, so the word being typed is the longest tail of `value` that a
    word the grammar allows after the rest begins (a Chinese word is a few characters).
    """
    for start in range(max(0, len(value) - _LONGEST_CHINESE_WORD), len(value)):
        tail, allowed = value[start:], next_words(value[:start])
        if not allowed or tail in allowed:
            continue
        longer = sorted((w for w in allowed if len(w) > len(tail) and w.startswith(tail)),
                        key=lambda w: (len(w), w))
        if longer:
            return value[:start] + longer[0]
    return None


_LONGEST_CHINESE_WORD = 8


def world_words(lexicon: Lexicon, world: World) -> set[str]:
    """The words of `lexicon` that name the sorts, attributes and things of `world`.

    Prepositions too: with these, "Put the gr" completes to "green" in the balance world.
    """
    names = {predicate for predicate, _ in world.unary}
    words = {w for w, noun in lexicon.nouns.items() if noun.sort in names}
    words |= {w for w, adjective in lexicon.adjectives.items() if adjective.predicate in names}
    words |= {w for w, name in lexicon.names.items() if name.sort in names}
    return {part for w in words | set(lexicon.prepositions) for part in w.split()}


class WordSuggester(Suggester):
    """Suggests the rest of the current word from a vocabulary.

    Preferred words (those of the world at hand, and words said before) come first, then
    the shorter ones.
    """

    def __init__(self, words: Iterable[str],
                 next_words: Callable[[str], set[str] | None] | None = None) -> None:
        super().__init__(use_cache=False, case_sensitive=True)
        self.vocabulary = {w.lower() for w in words if w}
        self.next_words = next_words  # what the grammar allows after a text, if known
        self.preferred: set[str] = set()
        self.words = self._ordered()

    def prefer(self, words: Iterable[str]) -> None:
        """Offer these words (those of the vocabulary) before the others."""
        self.preferred |= {w.lower() for w in words} & self.vocabulary
        self.words = self._ordered()

    def _ordered(self) -> list[str]:
        return sorted(self.vocabulary, key=lambda w: (w not in self.preferred, len(w), w))

    async def get_suggestion(self, value: str) -> str | None:
        """The value with its last word completed, by a word the grammar allows there."""
        if self.next_words is not None and language_of(value) == "zh":
            return complete_chinese(value, self.next_words)
        match = _LAST_WORD.search(value)
        allowed = (self.next_words(value[:match.start()])
                   if match is not None and self.next_words is not None else None)
        if allowed is None:  # the text before does not parse: any word of the lexicon
            return complete(value, self.words)
        return complete(value, [w for w in self.words if w in allowed])


class PromptInput(Input):
    """The input line, with a history of what was said (↑/↓) and Tab to complete."""

    BINDINGS = [
        Binding("up", "history_previous", "Earlier input", show=False),
        Binding("down", "history_next", "Later input", show=False),
        Binding("tab", "complete", "Complete word", show=False),
    ]

    def __init__(self, words: Iterable[str],
                 next_words: Callable[[str], set[str] | None] | None = None,
                 **options: object) -> None:
        self.words = WordSuggester(words, next_words)
        super().__init__(suggester=self.words, **options)  # type: ignore[arg-type]
        self.history: list[str] = []
        self._index: int | None = None  # where in the history ↑/↓ are; None: the draft
        self._draft = ""

    def remember(self, text: str) -> None:
        """Add a said line to the history (not twice in a row)."""
        if text and (not self.history or self.history[-1] != text):
            self.history.append(text)
        self.words.prefer(re.findall(r"[a-z][a-z'-]*", text.lower()))
        self._index = None

    def _show(self, text: str) -> None:
        self.value = text
        self.cursor_position = len(text)

    def action_history_previous(self) -> None:
        """Show the line said before the one shown."""
        if not self.history:
            return
        if self._index is None:
            self._draft = self.value
            self._index = len(self.history)
        self._index = max(0, self._index - 1)
        self._show(self.history[self._index])

    def action_history_next(self) -> None:
        """Show the line said after the one shown (at the end: what was being typed)."""
        if self._index is None:
            return
        self._index += 1
        if self._index >= len(self.history):
            self._index = None
            self._show(self._draft)
        else:
            self._show(self.history[self._index])

    def action_complete(self) -> None:
        """Take the suggested word; with none, stay (typing must not land in another pane)."""
        suggestion = self._suggestion
        if suggestion and self.cursor_at_end and len(suggestion) > len(self.value):
            self._show(suggestion)


class ErrorLine(Widget):
    """Why the text typed so far does not parse: the message, the text and a caret.

    An error at the very end of the text is shown as incomplete (the sentence is not
    finished yet), others as errors. A long text is cut around the caret to fit.
    """

    message: reactive[str] = reactive("", layout=True)

    def __init__(self, **options: str) -> None:
        super().__init__(**options)  # type: ignore[arg-type]
        self.incomplete = False

    def show(self, message: str, incomplete: bool = False) -> None:
        """Show an error message (``""`` hides the line)."""
        self.incomplete = incomplete
        self.set_class(bool(message), "-shown")
        self.set_class(incomplete, "-incomplete")
        self.message = printable(message)
        self.refresh(layout=True)

    def render(self) -> RenderableType:
        """The message; the sentence and its caret cut to the width, never wrapped."""
        style = "bold yellow" if self.incomplete else "bold red"
        return with_caret(self.message, max(self.content_size.width, 10), style)


def with_caret(message: str, width: int, style: str) -> RenderableType:
    """An error message whose sentence and caret lines are cut alike to `width`, unwrapped.

    Wrapped, the caret would no longer stand under the word it points at.
    """
    lines = message.splitlines()
    caret = next((i for i, line in enumerate(lines) if i and _CARET.match(line)), None)
    if caret is None:
        return plain(message, style)
    context, marks = _window(lines[caret - 1], lines[caret], width)
    parts: list[RenderableType] = []
    if caret > 1:
        parts.append(plain("\n".join(lines[:caret - 1]), style))
    parts.append(Text(context, no_wrap=True, overflow="crop"))
    parts.append(Text(marks, style=style, no_wrap=True, overflow="crop"))
    if lines[caret + 1:]:
        parts.append(plain("\n".join(lines[caret + 1:]), "italic"))
    return Group(*parts)


def _window(context: str, marks: str, width: int) -> tuple[str, str]:
    """The context line and its caret line cut alike to `width` cells around the caret.

    The caret line counts terminal cells (a wide character such as 书 takes two, as
    ``grammar.errors.caret`` draws them); the context line is cut by the same cells, a
    wide character cut in two by an edge shown as a space, so the caret stays under it.
    """
    if cells(context) <= width and len(marks) <= width:
        return context, marks
    column = marks.index("^")
    start = max(0, min(column - width // 3, cells(context) - width + 1))
    shown, marks = _cut(context, start, width), marks[start:start + width]
    if start:
        shown = _replace_cells(shown, 0, "…")
    if cells(context) > start + width:
        shown = _replace_cells(shown, cells(shown) - 1, "…")
    return shown, marks


def _cut(text: str, start: int, width: int) -> str:
    """The characters of `text` in its cells start … start + width - 1 (half a wide one: ' ')."""
    out, at = [], 0
    for char in text:
        size = cells(char)
        if at + size > start and at < start + width:
            inside = at >= start and at + size <= start + width
            out.append(char if inside else " " * (min(at + size, start + width)
                                                 - max(at, start)))
        at += size
    return "".join(out)


def _replace_cells(text: str, cell: int, sign: str) -> str:
    """`text` with the character at `cell` replaced by `sign`, padded to the same cells."""
    at = 0
    for index, char in enumerate(text):
        size = cells(char)
        if at <= cell < at + size:
            return text[:index] + sign + " " * (size - cells(sign)) + text[index + 1:]
        at += size
    return text
