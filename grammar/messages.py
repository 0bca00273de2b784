"""The semantics' refusals and questions back, in the sentence's language: templates in data.

``rules/replies/semantics.en.yaml`` and ``semantics.zh.yaml`` hold, under ``messages``,
one template per key (a ``message`` and maybe a ``hint``), and under ``words`` the fixed
words a message is built from (what a role needs, the pronoun a question back names).
The keys and the ``{fields}`` of each are fixed here, in `FIELDS` and `WORDS`: each file
must have every key, its message and hint together use every field of the key (a field
marked ``?`` may be left out) and no other. A file that breaks this is refused when it
is read, with file:line. The builder (``_semantics_boxes.BoxBuilder.fail``) says a
message by its key; a Chinese sentence gets the Chinese template, its fields in the
user's words.
"""

from __future__ import annotations

import string
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from kejia.grammar._yaml import Checker, load_yaml_file

# Each message and its fields (a trailing '?': a template may leave the field out).
FIELDS: dict[str, tuple[str, ...]] = {
    # actions, conditionals, procedures (_semantics_actions)
    "action_claimed": (),
    "no_action": ("verb",),
    "stops_not_gerund": ("word",),
    "starts_not_gerund": ("word",),
    "only_if_modal": ("modal",),
    "while_alone": (),
    "purpose_alone": (),
    "purpose_prohibited": (),
    "purpose_one_action": (),
    "starter_unsaid_purpose": ("word",),
    "starter_unsaid_starts": ("word",),
    "while_without_prohibition": (),
    "not_a_fluent": ("word",),
    "procedure_not_to": ("to", "verb"),
    "procedure_of_action": ("verb",),
    "step_not_action": ("number",),
    "step_forbids": ("number",),
    "step_not_known": ("number", "verb"),
    "make_one_thing": ("verb",),
    "make_needs_state": ("verb",),
    "make_not_fluent": ("word",),
    "make_no_task": ("word", "goal"),
    "stopped_by_action": (),
    "started_by_action": (),
    "gerund_no_state_stops": ("word",),
    "gerund_no_state_starts": ("word",),
    "only_if_one_state": (),
    # boxes
    "too_many_referents": ("count",),
    # clauses (_semantics_clauses)
    "task_not_happening": ("verb",),
    "task_not_happening_rule": ("verb",),
    "may_only_negative": (),
    "norm_with_if": (),
    "not_a_sort": ("word",),
    "noun_as_adjective": ("word", "noun"),
    "not_adjective_here": ("word",),
    "there_is_no_place": (),
    "nothing_happens": (),
    # noun phrases (_semantics_nouns)
    "nothing_after_prep": (),
    "universal_not_core": ("word",),
    "universal_counted": ("word",),
    "any_needs_not": ("word",),
    "double_negation": ("word",),
    "how_many_not_sort": ("words",),
    "count_not_sort": ("words",),
    "not_a_noun": ("word",),
    "count_out_of_range": ("number", "most"),
    "noun_missing": (),
    "manner_not_who": ("phrase",),
    "phrase_ends_adjective": ("word",),
    "phrase_ends_verb": ("word",),
    "phrase_ends_not_noun": ("word",),
    "name_of": ("phrase",),
    "other_unnamed": ("phrase", "said?"),
    "attributive_noun": ("word", "lemma", "phrase"),
    "attributive_not_adjective": ("word", "lemma", "phrase"),
    # referents (_semantics_referents)
    "plural_unresolved": ("word",),
    "pronoun_not_person": ("word", "thing"),
    "no_antecedent_person": ("word",),
    "no_antecedent_thing": ("word",),
    "no_antecedent_left_out": ("word?", "verb?"),  # a Chinese sentence's: 拿给我
    # tasks (_semantics_tasks)
    "whereabouts_modal": ("modal",),
    "back_no_place": ("phrase",),
    "back_no_one": (),
    "relative_no_np": (),
    "coordinate_no_object": ("verb",),
    "no_frame": ("verb", "count", "frames"),
    "no_frame_phrases": ("verb", "count", "preps", "frames"),
    "kind_mismatch": ("phrase", "what", "verb", "need", "role"),
    "missing_role": ("verb", "needs", "question"),
    "ask_place": ("verb",),
    "ask_place_it": ("verb", "it"),
    "ask_recipient_place": ("verb",),
    "ask_recipient": ("verb",),
    "ask_theme": ("verb",),
    "ask_role": ("role",),
    "ask_elsewhere": ("verb", "it", "place", "subject"),
    # every / each (_semantics_universal)
    "belongs_one_thing": (),
    "belongs_pronoun": ("word",),
    "universal_question": ("word",),
    "universal_rule": ("word",),
    "universal_there_is": ("word", "capitalised?"),
    "universal_not": ("word",),
    "universal_prohibition": ("word",),
    "universal_any_time": ("verb", "word"),
    "universal_two": ("word",),
    "universal_companion": ("phrase", "said", "noun?"),
    # questions (semantics)
    "where_needs_at": (),
    "yesno_needs_what": (),
    "question_nothing": (),
    # the Chinese manual's own forms (grammar/zh_actions.py): said of Chinese text only
    "zh_steps_no_thing": ("verb",),
    "zh_before_action": ("word",),
    "zh_effect_one_action": (),
    "zh_effect_what_comes": (),
    "zh_ba_where_unsaid": ("verb",),
    "zh_verb_no_state": ("verb",),
    "zh_verb_no_gerund": ("verb", "english"),
    # the Chinese GPSR forms (grammar/zh_gpsr.py)
    "zh_no_day": ("word",),
    "zh_word_unlisted": ("word",),
    "zh_given_to_alone": (),
    # the Chinese converter's own (grammar/zh_semantics.py, zh_names.py)
    "zh_no_counterpart": (),
    "zh_is_what_kind": (),
    "zh_ma_question": (),
    "zh_no_ordinal": ("number",),
    "zh_ordinal_unknown": ("said", "noun?", "ident", "sort?", "head"),
    "zh_how_many_task": ("said",),
    "zh_place_needs_loc": ("marker",),
    "zh_verb_unlisted": ("word",),
    "zh_numbered_unknown": ("said", "ident", "head", "count?"),
    "zh_numbered_described": ("said", "ident", "head", "count"),
    "zh_relative_claim": ("said", "noun?", "thing", "place"),
    "zh_relative_done": ("said", "thing"),
    "zh_give_noun": ("noun", "thing", "english?"),
    "zh_none_of_kind": ("said",),
}

# The fixed words messages are built from; some take fields too.
WORDS: dict[str, tuple[str, ...]] = {
    "needs_place": (),
    "needs_recipient_place": (),
    "needs_recipient": (),
    "needs_theme": (),
    "needs_role": ("role",),
    "needs_elsewhere": (),
    "need_object": (),
    "need_person": (),
    "need_place": (),
    "need_or": (),
    "role_theme": (),
    "role_recipient": (),
    "role_place": (),
    "role_source": (),
    "named_it": (),
    "named_him": (),
    "named_her": (),
    "named_them": (),
    "subject_it": (),
    "subject_him": (),
    "subject_her": (),
    "subject_them": (),
    "subject_name": ("name",),
    "frames_none": (),
    "frames_and": (),
    "preps_and": (),
    # the kind of a noun that names a term, not a thing (its lexicon entry's term: the
    # gesture of gesture(waving)), as kind_mismatch says it: "'the waving' is a gesture"
    "kind_affiliation": (),
    "kind_agent": (),
    "kind_country": (),
    "kind_date": (),
    "kind_day": (),
    "kind_gender": (),
    "kind_gesture": (),
    "kind_joke": (),
    "kind_left": (),
    "kind_month": (),
    "kind_name": (),
    "kind_pose": (),
    "kind_question": (),
    "kind_right": (),
    "kind_team": (),
    "kind_time": (),
    "kind_today": (),
    "kind_tomorrow": (),
    "kind_week": (),
}

LANGUAGES = ("en", "zh")


@dataclass(frozen=True)
class Template:
    """One message: what is wrong and what to say instead (may be empty)."""

    message: str
    hint: str = ""


@dataclass(frozen=True)
class Messages:
    """The checked templates of one language."""

    language: str
    source: str
    templates: dict[str, Template]
    words: dict[str, str]

    def say(self, key: str, **fields: object) -> tuple[str, str]:
        """The message `key` and its hint, with `fields` filled in."""
        _check_call(FIELDS, key, fields)
        template = self.templates[key]
        return template.message.format(**fields), template.hint.format(**fields)

    def word(self, key: str, **fields: object) -> str:
        """The fixed word `key` (``named_it``: it / 它), with `fields` filled in."""
        _check_call(WORDS, key, fields)
        return self.words[key].format(**fields)


def said_in(text: str, key: str, **fields: object) -> tuple[str, str]:
    """The message `key` and its hint in the language of the sentence `text`.

    For code that builds its own error (the Chinese converter's ``fail(node, message,
    hint)``): ``raise self.fail(node, *said_in(self.text, "not_a_noun", word="红色"))``;
    its fields are filled in as given (in the user's words already). A new key goes in
    `FIELDS` and in both files.
    """
    from kejia.grammar.language import language_of

    return messages(language_of(text)).say(key, **fields)


def _check_call(table: dict[str, tuple[str, ...]], key: str, fields: dict[str, object]
                ) -> None:
    """The code passes a known key exactly its fields (a slip here is the code's bug)."""
    if key not in table:
        raise KeyError(f"no message {key!r} in grammar/messages.py")
    wanted = {name.rstrip("?") for name in table[key]}
    if set(fields) != wanted:
        raise TypeError(f"message {key!r} takes the fields {sorted(wanted)}; "
                        f"given {sorted(fields)}")


def messages_path(language: str) -> Path:
    """``rules/replies/semantics.<language>.yaml`` of the workbench."""
    import kejia.rules

    return Path(kejia.rules.__file__).resolve().parent / "replies" / f"semantics.{language}.yaml"


@lru_cache(maxsize=2)
def messages(language: str) -> Messages:
    """The shipped templates of `language` (read and checked once per process)."""
    return load(messages_path(language), language)


def load(path: Path, language: str) -> Messages:
    """The templates of `path`; RuleModuleError naming file:line if it is malformed."""
    check = Checker(str(path))
    top = check.mapping(load_yaml_file(path), 1, "a messages file",
                        ("schema", "language", "messages", "words"),
                        ("schema", "language", "messages", "words"))
    if top["schema"] != 1:
        raise check.fail(top.line_of("schema"), f"schema must be 1; got {top['schema']!r}")
    if top["language"] != language:
        raise check.fail(top.line_of("language"),
                         f"language must be {language!r}; got {top['language']!r}")
    section = check.mapping(top["messages"], top.line_of("messages"), "'messages'",
                            tuple(FIELDS), tuple(FIELDS), noun="message")
    templates: dict[str, Template] = {}
    for key, fields in FIELDS.items():
        line = section.line_of(key)
        value = section[key]
        if isinstance(value, str):
            texts = {"message": (value, line)}
        else:
            entry = check.mapping(value, line, f"message '{key}'", ("message", "hint"),
                                  ("message",), example="message: \"'{word}' is not a noun\"")
            texts = {part: (check.text(entry[part], entry.line_of(part),
                                       f"the {part} of '{key}'"), entry.line_of(part))
                     for part in ("message", "hint") if part in entry}
        _check_fields(check, key, fields, texts)
        templates[key] = Template(texts["message"][0], texts.get("hint", ("", 0))[0])
    words = check.mapping(top["words"], top.line_of("words"), "'words'", tuple(WORDS),
                          tuple(WORDS), noun="word")
    said = {}
    for key, fields in WORDS.items():
        line = words.line_of(key)
        text = check.text(words[key], line, f"word '{key}'", example="它")
        _check_fields(check, key, fields, {"word": (text, line)})
        said[key] = text
    return Messages(language, str(path), templates, said)


def _check_fields(check: Checker, key: str, fields: tuple[str, ...],
                  texts: dict[str, tuple[str, int]]) -> None:
    """Each text uses only the fields of `key`; together they use all but the optional."""
    allowed = {name.rstrip("?") for name in fields}
    used: set[str] = set()
    for part, (text, line) in texts.items():
        try:
            names = [name for _, name, spec, _ in string.Formatter().parse(text)
                     if name is not None]
        except ValueError as error:
            raise check.fail(line, f"the {part} of '{key}' is no template: {error}") from None
        for name in names:
            if name not in allowed:
                raise check.fail(line, f"'{key}' has no field {{{name}}}; its fields are: "
                                 + (", ".join(sorted(allowed)) or "none"))
        used.update(names)
    missing = sorted(name for name in fields if not name.endswith("?") and name not in used)
    if missing:
        raise check.fail(texts["message"][1], f"'{key}' leaves out the field {{{missing[0]}}};"
                         " its message or hint must say " + ", ".join(
                             f"{{{name}}}" for name in missing))

