"""From LSNL parse trees to DRSs: KeJia's semantic analysis.

The builder walks a sentence left to right, introducing a discourse referent for
each noun phrase and resolving, within the sentence, pronouns (``it`` → the last
thing named as an object) and definite descriptions (``the board`` → the board
already mentioned). ``not``, ``nothing`` and ``if`` open sub-boxes. Verbs fill
their roles by the frames in the lexicon.

The meaning of a grammar rule of ``lsnl.lark`` is the builder method of the same
name (as in lark's own examples), found in the module of its construct:

- ``_semantics_boxes``: the boxes and referents being built, errors at a node;
- ``_semantics_referents``: ``pronoun``, fixed terms, definite antecedents;
- ``_semantics_nouns``: ``np``, ``counted``, ``other``, ``bare``, ``nothing``,
  ``something``, ``how_many``, ``what_is``, ``what_it``, ``about``, ``pp``;
- ``_semantics_clauses``: ``statement``, ``rule_after``, ``rule_before``, ``norm``,
  ``copular`` (``pred_pp``, ``pred_adj``, ``pred_np``), ``existential``, ``happening``,
  ``happening_not``;
- ``_semantics_tasks``: ``commands``, ``command``, ``relative``;
- ``_semantics_actions``: action descriptions: ``doing``, ``stopping``, ``stops``,
  ``precondition``, ``becomes`` and a prohibition with ``while``;
- here: the questions ``where_q``, ``what_q``, ``yesno_q``, and `build_drs`.

The methods take what the tree alone does not say (whether a clause is claimed or
only restricts, whether a noun phrase is an argument or a landmark), so they are
called directly rather than through lark's ``Interpreter.visit``.
"""

from __future__ import annotations

from lark import Token, Tree

from kejia.grammar._semantics_actions import Actions
from kejia.grammar._semantics_boxes import (
    MAX_REFERENTS,
    Mention,
    Sentence,
    as_token,
    has_child,
    position,
)
from kejia.grammar._semantics_nouns import MAX_COUNT
from kejia.grammar.drs import DRS, Atom
from kejia.grammar.lexicon import Lexicon

__all__ = ["MAX_COUNT", "MAX_REFERENTS", "SentenceBuilder", "build_drs"]


class SentenceBuilder(Actions):
    """Builds the DRS of one sentence."""

    def build(self) -> DRS:
        """The DRS of the sentence: its mood, kind, box and questioned referent."""
        node = self.tree
        mood, kind, questioned = getattr(self, node.data)(node)
        self.check_universals(mood)
        line, column, _ = position(node)
        return DRS(_sentence_text(self.text, node), mood, kind, self.scopes[0].box(),
                   line, column, questioned, tuple(self.new), dict(self.referent_index))

    # --- questions ----------------------------------------------------------------------
    def where_q(self, node: Tree) -> Sentence:
        """``Where is X?``: asks for the place X is at."""
        subject = self.question_subject(node)
        if "at" not in self.lexicon.prepositions:
            raise self.fail(node, "where_needs_at")
        place = self.new_referent("where", None)
        self.relate("at", subject.names, [place], True)
        return "question", "where", place

    def what_q(self, node: Tree) -> Sentence:
        """``What is on the table?`` / ``Who is (not) in the kitchen?``."""
        self.clause_start = 0  # a question is one clause: "What is on it?" has no antecedent
        children = list(node.children)
        wh = as_token(children[0])
        person = wh.type == "WHO"
        asked = self.new_referent(str(wh.value).lower(), None, person=person, core=True)
        if person and "person" in self.lexicon.nouns:
            self.add(Atom("noun", "person", (asked,), self.lexicon.nouns["person"].source))
        prep, landmark = self.pp(children[-1])
        with self.negation(has_child(children, "negation")):
            self.relate(prep, [asked], landmark, True)
        return "question", "what", asked

    def yesno_q(self, node: Tree) -> Sentence:
        """``Is the door open?`` ``Is the book on the table?`` ``Is anything on it?``."""
        children = list(node.children)
        pps = [c for c in children if isinstance(c, Tree) and c.data == "pp"]
        subject = self.question_subject(node, trailing_adjectives=not pps)
        after_not = [c for c in children if isinstance(c, Token)]
        if after_not:  # "Is the door not open?"
            subject.trailing = after_not
        with self.negation(has_child(children, "negation")):
            if pps:
                prep, landmark = self.pp(pps[0])
                self.relate(prep, subject.names, landmark, True)
            elif subject.trailing:
                for token in subject.trailing:
                    self.adjective_claim(token, subject.names, True)
            else:
                raise self.fail(children[0], "yesno_needs_what")
        return "question", "yesno", None

    def question_subject(self, node: Tree, trailing_adjectives: bool = False) -> Mention:
        """The noun phrase a where or yes/no question asks about; never 'nothing'."""
        self.clause_start = 0  # a question is one clause: "What is on it?" has no antecedent
        subject = node.children[0]
        if self.negative_np(subject, False, question=True):
            raise self.fail(subject, "question_nothing")
        return self.noun_phrase(subject, core=True, trailing_adjectives=trailing_adjectives)


def _sentence_text(text: str, node: Tree) -> str:
    meta = node.meta
    if getattr(meta, "empty", True):
        return text.strip()
    end = meta.end_pos
    rest = text[end:].lstrip()
    tail = rest[0] if rest[:1] in (".", "?", "!", "。", "？", "！") else ""  # [zh] 。？！ too
    return " ".join(text[meta.start_pos:end].split()) + tail


def build_drs(lexicon: Lexicon, text: str, tree: Tree) -> list[DRS]:
    """The DRS of every sentence in a parsed text."""
    return [SentenceBuilder(lexicon, text, sentence).build() for sentence in tree.children]
