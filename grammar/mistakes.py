"""Common LSNL mistakes, each explained in the writer's words and backed by examples.

lark's ``UnexpectedInput.match_examples`` finds the row whose examples fail in the
same parser state as the user's sentence (the approach of lark's own examples).
Every row is tested in tests/test_mistakes.py.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from lark.exceptions import UnexpectedInput

if TYPE_CHECKING:
    from kejia.grammar.parser import LsnlParser

MISTAKES: dict[str, list[str]] = {
    "a preposition needs a noun phrase after it (on what? to where?)": [
        "Put the book on.",
        "Go to.",
        "The book is on.",
        "Bring the book to.",
    ],
    "a task starts with a verb; this verb is missing or unknown": [
        "Please the book.",
        "Please.",
        "Do not the door.",
    ],
    "'is' needs something after it: a place (on the table), an adjective or a noun phrase": [
        "The book is.",
        "Jim is.",
        "The door is not.",
    ],
    "'if' needs a condition, and the condition a main clause (… if it is red, or If …, …)": [
        "If the book is on the table.",
        "If.",
        "The book will fall if.",
    ],
    "'then' needs an 'if' before it": [
        "Then open the door.",
    ],
    # issue 12: a procedure says its steps after a comma (rules/transform/procedures.yaml)
    "a procedure ('To heat food, …') gives its steps after a comma: 'To heat food, open the "
    "door of the microwave, … and press the start button.'": [
        "To heat food.",
        "To heat the milk.",
    ],
    # issue 12: a manual's "When you press …, the microwave will …"
    "after 'When …' a comma comes before what happens: 'When you press the pause button, the "
    "microwave will stop heating.'": [
        "When you press the start button the microwave will heat.",
        "When the door is closed the microwave will heat.",
    ],
    "two noun phrases in a row: is a verb, 'is' or 'and' missing?": [
        "The book the table.",
        "The book a can.",
    ],
    "'and' or ',' must be followed by another task or noun phrase": [
        "Bring me the book and.",
        "Open the door,.",
    ],
    "a rule's main clause says what happens ('… the can will fall'); a task cannot stand "
    "under 'if': say the task on its own": [
        "If the door is open, open the door.",
        "If the book is on the table, bring me the book.",
        "If the door is open then close the door.",
    ],
    "after 'is …', 'and' cannot join more: say it in two sentences, 'The book is red. The book "
    "is heavy.'": [
        "The book is red and heavy.",
        "The can is small and red.",
    ],
    "a statement is about one thing: say 'The book is on the table. The cup is on the table.'": [
        "The book and the cup are on the table.",
        "Jim and Tom are in the kitchen.",
    ],
    "a determiner (the, a) needs a noun after it": [
        "Bring me the.",
        "Give Jim a.",
        "The book is on the.",
    ],
}


def known_mistake(parser: LsnlParser, error: UnexpectedInput) -> str | None:
    """The explanation of the row whose examples fail like `error`, if any."""
    try:
        return error.match_examples(parser.lark.parse, MISTAKES, use_accepts=True)
    except Exception:  # noqa: BLE001 - an example that fails otherwise must not hide the error
        return None
