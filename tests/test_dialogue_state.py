"""The dialogue's state between turns: dialogue.yaml read into types and written back the same."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest
import yaml

from kejia.kb.store import open_kb
from kejia.workbench.dialogue.session import Session, builtin_world
from kejia.workbench.dialogue.state import DialogueState, LastTurn, Pending, TurnKind

DIALOGUE = Path(__file__).resolve().parent.parent / "workbench" / "dialogue"

# As the code before the typed state wrote it (context before said, after a reopening).
SAVED = """\
last:
  kind: task
  text: Bring me the can.
  answer: null
pending:
  task: Bring me the can.
  question: 'Which one do you mean by ''the can'': can1 (red) or can2 (green)?'
context: Bring me the can.
said:
- Bring me the can.
"""


def test_a_saved_state_is_read_into_its_parts():
    state = DialogueState.load(yaml.safe_load(SAVED))
    assert state.last == LastTurn(TurnKind.TASK, "Bring me the can.")
    assert state.pending == Pending("Bring me the can.", "Which one do you mean by 'the can': "
                                    "can1 (red) or can2 (green)?")
    assert state.said == ["Bring me the can."] and state.context == "Bring me the can."


def test_a_state_is_written_with_the_same_keys_and_values():
    data = yaml.safe_load(SAVED)
    assert DialogueState.load(data).dump() == data
    refused = {"kind": "refused", "text": "The door is open.", "because": "  [1] …"}
    assert LastTurn.load(refused).dump() == refused  # a refusal keeps its because, no answer
    learned = {"kind": "learned", "text": "[1] Nothing may fall."}
    assert LastTurn.load(learned).dump() == learned


@pytest.mark.parametrize("damaged", [
    {"last": {"kind": "dreamt", "text": "x"}}, {"last": {"kind": "task"}},
    {"last": {"kind": "task", "text": "x", "answer": 5}},
    {"last": {"kind": "refused", "text": "x", "because": 5}}, {"pending": {"question": "?"}},
    {"said": "not a list", "context": 5}, "not a mapping"])
def test_a_damaged_part_is_dropped_not_fatal(damaged):
    state = DialogueState.load(damaged)
    assert state.last is None and state.pending is None and state.context is None
    assert state.said == []


def test_a_question_back_waits_in_the_folder_for_the_next_session(tmp_path, transformer):
    world = Path(__file__).resolve().parent.parent / "examples" / "general_service"

    def say(text: str) -> tuple[str, DialogueState]:
        session = Session(open_kb(tmp_path / "kb", world, builtin_world()), transformer)
        try:
            return session.say(text).kind, session.state
        finally:
            session.close()

    kind, state = say("Bring me the can.")
    assert kind == "clarify" and state.pending == Pending(
        "Bring me the can.", "Which one do you mean by 'the can': can1 (red) or can2 (green)?")
    kind, state = say("the red one")
    assert kind == "plan" and state.pending is None
    assert state.last == LastTurn(TurnKind.TASK, "Bring me the can.", "the red one")
    assert state.said == ["Bring me the can.", "the red one"]


def _imported(path: Path) -> set[str]:
    tree = ast.parse(path.read_text("utf-8"))
    return {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module} | {
        a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}


@pytest.mark.parametrize("module", sorted(p.name for p in DIALOGUE.glob("*.py")
                                          if p.name != "session.py"))
def test_the_session_is_imported_by_no_other_dialogue_module(module):
    assert "kejia.workbench.dialogue.session" not in _imported(DIALOGUE / module)
