"""The dialogue and knowledge-base verbs: ``kejia teach|ask|kb|tui``.

All of them drive one `Session` over the KB folder (``--kb``, default ./.kejia/kb).
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from kejia.grammar.errors import KejiaError
from kejia.workbench.exits import EXIT_OK
from kejia.workbench.input_lines import read_lines


def _session(arguments: argparse.Namespace) -> Any:
    from kejia.workbench.dialogue.session import open_session

    if hasattr(arguments, "time_limit"):  # ask and tui: their limits are checked first
        from kejia.workbench.commands import check_limits

        check_limits(arguments)
    session = open_session(arguments.kb, getattr(arguments, "world", None), arguments.rules,
                           getattr(arguments, "max_steps", 30),
                           getattr(arguments, "time_limit", 10),
                           getattr(arguments, "memory_limit", None),
                           getattr(arguments, "substrate", None))
    if session.kb.dialogue_problem:
        print(f"kejia: {session.kb.dialogue_problem}", file=sys.stderr)
    return session


def _turns(arguments: argparse.Namespace, knowledge_only: bool) -> int:
    texts = [(t, "") for t in arguments.text] + _file_turns(getattr(arguments, "file", None))
    if not texts:
        raise KejiaError("say what to teach: kejia teach \"Nothing may fall.\" (or --file F)")
    session = _session(arguments)
    code = EXIT_OK
    if not arguments.json:  # "Do it.": each step printed as it is carried out
        session.progress = lambda line: print(line, flush=True)
    try:
        for text, origin in texts:
            reply = session.say(text, knowledge_only)
            if origin and reply.kind == "error":
                reply.text = f"{origin}: {reply.text}"
            if arguments.json:
                print(json.dumps(reply.to_json(), ensure_ascii=False))
            else:
                stream = sys.stderr if reply.kind == "error" else sys.stdout
                print(reply.text, file=stream)
                if getattr(arguments, "say", False) and reply.words:  # --say: the plan in words
                    print(reply.words)
            code = max(code, reply.exit_code)
    finally:
        session.close()
    return code


def _file_turns(path: Any) -> list[tuple[str, str]]:
    """(turn, file:line) for each line of a file, without blank and # lines."""
    if path is None:
        return []
    return [(line.strip(), f"{path}:{number}") for number, line in read_lines(path)
            if line.strip() and not line.lstrip().startswith("#")]


def run_teach(arguments: argparse.Namespace) -> int:
    """Teach sentences; exit 0 when taught, 1 when refused (a contradiction), 2 bad input."""
    return _turns(arguments, knowledge_only=True)


def run_ask(arguments: argparse.Namespace) -> int:
    """Questions, tasks, "Why?" and answers to questions back; exit 0, 1 (negative) or 2."""
    return _turns(arguments, knowledge_only=False)


def run_kb(arguments: argparse.Namespace) -> int:
    """Show, change, export or recover the KB."""
    if arguments.action == "recover":  # the KB may not open: it is rebuilt, not opened
        from kejia.kb.recover import recover
        from kejia.kb.store import default_folder

        print(recover(arguments.kb or default_folder(), new=arguments.new))
        return EXIT_OK
    session = _session(arguments)
    try:
        return _KB_ACTIONS[arguments.action](session, arguments)
    finally:
        session.close()


def _show(session: Any, arguments: argparse.Namespace) -> int:
    kb = session.kb
    entries = kb.entries if arguments.all else kb.shown
    if arguments.json:
        print(json.dumps({"format_version": 1, "folder": str(kb.folder), "world": kb.origin,
                          "sentences": [e.to_json() for e in entries]}, ensure_ascii=False))
        return EXIT_OK
    _print(f"knowledge base {kb.folder}  (world: {kb.origin})")
    if not entries:
        print("nothing taught yet: kejia teach \"Nothing may fall.\"")
    for entry in entries:
        mark = {"active": " ", "off": "off ", "forgotten": "forgotten "}[entry.status]
        _print(f"[{entry.id}] {mark}{entry.text}")
        for rule in entry.rules:
            _print(f"      {rule.asp}")
        sources = sorted({r.source for r in entry.rules})
        read = f" · read from {entry.origin}" if entry.origin else ""
        _print(f"      % {entry.taught} · {', '.join(sources)}{read}")
        for placement in entry.placements:
            new = f"new object ({', '.join(placement.sorts)}) " if placement.sorts else ""
            _print(f"      % {placement.thing}: {new}{placement.relation} {placement.place} "
                   "at time 0")
    return EXIT_OK


def visible(text: str) -> str:
    """`text` with each control character shown as its escape (ESC as backslash-x1b).

    A hand-edited KB must not send escape sequences (or bidi overrides) to the terminal.
    """
    return "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii")
                   for c in text)


def _print(text: str) -> None:
    print(visible(text))


def _history(session: Any, arguments: argparse.Namespace) -> int:
    # A teach event also carries its entry, for kejia kb recover: not part of the listing.
    events = [{k: v for k, v in e.items() if k != "entry"} for e in session.kb.history()]
    if arguments.json:
        print(json.dumps(events, ensure_ascii=False))
        return EXIT_OK
    for event in events:
        what = event.get("text") or event.get("world", "")
        ident = f"[{event['id']}] " if "id" in event else ""
        _print(f"{event.get('time', '?')}  {event.get('event', '?'):<7} {ident}{what}")
    return EXIT_OK


def _which(session: Any, arguments: argparse.Namespace) -> int:
    what = (arguments.what or "").strip()
    if not what:
        raise KejiaError(f"kb {arguments.action} needs a sentence id or its words "
                         "(kejia kb show lists them)")
    if what.isascii() and what.isdigit():
        return int(what)
    from kejia.workbench.dialogue.dialogue_acts import same_sentence

    for entry in session.kb.shown:
        if same_sentence(entry.text, what):
            return int(entry.id)
    raise KejiaError(f"no taught sentence reads {what!r} (kejia kb show lists them)")


def _reply(reply: Any, arguments: argparse.Namespace) -> int:
    if arguments.json:
        print(json.dumps(reply.to_json(), ensure_ascii=False))
    else:
        print(reply.text)
    return int(reply.exit_code)


def _forget(session: Any, arguments: argparse.Namespace) -> int:
    return _reply(session.forget(_which(session, arguments)), arguments)


def _undo(session: Any, arguments: argparse.Namespace) -> int:
    return _reply(session.undo(), arguments)


def _on(session: Any, arguments: argparse.Namespace) -> int:
    return _reply(session.switch(_which(session, arguments), True), arguments)


def _off(session: Any, arguments: argparse.Namespace) -> int:
    return _reply(session.switch(_which(session, arguments), False), arguments)


def _export(session: Any, arguments: argparse.Namespace) -> int:
    from kejia.kb.atomic import write_atomic

    knowledge = session.knowledge()
    text = session.program()
    output = arguments.output
    if output is None:
        sys.stdout.write(text)
        return EXIT_OK
    if output.resolve().is_relative_to(session.kb.folder.resolve()):
        raise KejiaError(f"{output}: inside the knowledge base folder {session.kb.folder}, "
                         "whose files only kejia writes; export the program elsewhere")
    try:
        if output.is_symlink() or (output.exists() and not output.is_file()):
            output.write_text(text, encoding="utf-8")  # through a link or to a device
        else:
            write_atomic(output, text)
    except OSError as error:
        raise KejiaError(f"{output}: cannot write the export there: "
                         f"{error.strerror or error}") from None
    else:
        print(f"wrote {output} ({len(knowledge)} taught sentences); "
              f"run it with: clingo {output}", file=sys.stderr)
    return EXIT_OK


_KB_ACTIONS = {"show": _show, "history": _history, "forget": _forget, "undo": _undo,
               "on": _on, "off": _off, "export": _export}  # recover: in run_kb


def run_tui(arguments: argparse.Namespace) -> int:
    """Open the Textual workbench on the KB."""
    from kejia.workbench.tui.app import run

    session = _session(arguments)
    try:
        run(session)
    finally:
        session.close()
    return EXIT_OK
