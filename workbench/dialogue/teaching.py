"""Changing what the KB knows: teaching, forgetting, switching off and on, undo.

Every change is checked before it is saved: the world and the knowledge in force after
the change must have an answer set at time 0. A change that would break that is refused,
naming the sentences (a minimal core) and the world facts that conflict, and the KB is
left as it was. Forgetting is checked too: without "The red can is on the table." the
red can is back on the sticking-out end, and may fall.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Sequence
from dataclasses import replace
from typing import Any

from kejia.grammar.drs import DRS, Atom
from kejia.kb import taught as kb_taught
from kejia.kb.store import Entry, KnowledgeBase, Placement
from kejia.kb.world import World
from kejia.planner.outcomes import NoPlanWithin
from kejia.planner.solving import now_of
from kejia.transform.engine import Translation
from kejia.workbench.dialogue import explain, reach, snapshot
from kejia.workbench.dialogue.answers import place_said
from kejia.workbench.dialogue.conversation import Conversation
from kejia.workbench.dialogue.dialogue_acts import same_sentence, words
from kejia.workbench.dialogue.referents import candidates, claimed_places
from kejia.workbench.dialogue.reply import Reply
from kejia.workbench.dialogue.state import LastTurn, TurnKind
from kejia.workbench.dialogue.templates import replies
from kejia.workbench.dialogue.verbalise import noun


def teach(session: Conversation, structures: Sequence[DRS]) -> Reply:
    """Check sentences of knowledge against the KB and teach them, all or none."""
    fresh: list[DRS] = []
    known: list[Entry] = []
    for drs in structures:
        match = _matching(session, drs.text)
        if match is not None and match.active:
            known.append(match)
        elif not any(same_sentence(d.text, drs.text) for d in fresh):
            fresh.append(drs)
    switched_off = [(d, e) for d in fresh if (e := _matching(session, d.text)) is not None
                    and e.status == "off"]
    if len(switched_off) == len(fresh) == 1:  # said again: switch it back on
        return switch(session, switched_off[0][1].id, True)
    say = replies(session.lang)
    if not fresh:
        return Reply("known", say("known", entries=say("entries_separator").join(
            dict.fromkeys(say("entry", id=e.id, text=e.text) for e in known))), entries=known)
    checked = _checked(session, _translate, (fresh,))
    if isinstance(checked, Reply):
        return checked
    (items, notes), conflict = checked
    if conflict is not None:
        return explain.refusal(session, [i.translation for i in items], conflict)
    before = _ids(session, session.items())
    entries = [session.kb.add(item.translation.drs.text, item.translation.drs.shape,
                              kb_taught.taught_rules(item.translation),
                              kb_taught.versions(item.translation), item.placements)
               for item in items]
    session.changed()
    _verified(session, before | {e.id for e in entries})
    world = session.world()  # with the new things: they are named by their words
    session.remember(LastTurn(TurnKind.LEARNED, say("entries_separator").join(
        say("entry", id=e.id, text=e.text) for e in entries)))
    lines = [say("learned", id=e.id, text=e.text)
             + "".join(say("learned_rule", asp=r.asp) for r in e.rules if not r.auxiliary)
             + "".join(say("placed_new" if p.sorts else "placed_now", thing=p.thing,
                           relation=p.relation, place=p.place, named=noun(world, say, p.thing),
                           where=place_said(say, p.relation, noun(world, say, p.place)))
                       for p in e.placements)
             for e in entries]
    return Reply("learned", "\n".join(lines + notes), entries=entries,
                  translations=[i.translation for i in items])


Made = tuple[list[snapshot.Knowledge], list[str]]  # sentences to add, notes on them
Checked = tuple[Made, tuple[list[int], list[tuple[str, str]]] | None, bool]


def _checked(session: Conversation, new: Callable[..., Made], arguments: tuple[Any, ...] = (),
             rest: int | None = None
             ) -> tuple[Made, snapshot.Contradiction | None] | Reply:
    """``new(session, *arguments)`` and what it contradicts, in a worker within the limits.

    `new` gives the sentences to add; `rest` leaves that taught sentence out.
    Grounding a large KB and world cannot be interrupted, so it runs where it can be
    stopped; at the deadline the turn is refused with what stopped it, and nothing is
    changed. The worker names the conflicting sentences by position: what it sends back
    are copies.
    """
    kept = _in_force(session, rest)
    ids = _ids(session, kept)
    known = ids in session.verified
    if rest is None:
        prepare(session, sighting=True)
    done = session.request(_check, new, arguments, rest, known)
    if isinstance(done, NoPlanWithin):
        reply = explain.outcome_reply(session, done)
        reply.text = replies(session.lang)("not_checked", reason=done.reason)
        return reply
    made, found, base = done
    if base:
        session.verified.add(ids)
    if found is None:
        return made, None
    return made, snapshot.Contradiction([kept[i][1] for i in found[0]], found[1])


def prepare(session: Conversation, sighting: bool = False) -> None:
    """Make here, before a worker is forked, what a check reads and would otherwise lose.

    A worker's caches die with it: the rules summed up, the world's text (which every
    referent query of the turn reads), the names taken (which new ones must not reuse)
    and, for a world taught into before, its time 0 (`sighting`: a check is about to
    teach into it; a spare made ahead of time does not count as one).
    """
    now = session.world()
    reach.prepared(_translations(session, session.items()), session.substrate)
    now.asp()
    session.kb.constants()
    _keep_now(now, session, sighting)


def _check(session: Conversation, new: Callable[..., Made], arguments: tuple[Any, ...],
           rest: int | None, known: bool) -> Checked:
    """In the worker: the new sentences, and the positions and facts they contradict."""
    kept = _in_force(session, rest)
    now = session.world() if rest is None else None
    _made_world.clear()
    made = new(session, *arguments)
    # A KB known to be consistent needs only what the change reaches grounded; one not
    # yet known (the first change in this process) is checked as it is, once.
    base = known or (now is not None and snapshot.satisfiable(
        now, list(_translations(session, kept)), session.substrate))
    after = _made_world.pop() if _made_world and made[0] else None
    if base and now is not None and _still_consistent(session, now,
                                                      _translations(session, kept),
                                                      made[0], after):
        return made, None, base
    taught = [k for _, k in kept]
    conflict = snapshot.contradiction(session.kb.base_world, taught, made[0], now,
                                      session.substrate)
    if conflict is None:
        return made, None, base
    places = [next(i for i, t in enumerate(taught) if t is s) for s in conflict.sentences]
    return made, (places, conflict.facts), base


Items = list[tuple[Entry, snapshot.Knowledge]]
_kept_for: list[tuple[Items, tuple[Translation, ...], frozenset[int]]] = []


def _in_force(session: Conversation, rest: int | None) -> Items:
    """The sentences in force, less `rest`: the session's own list when none is left out."""
    items = session.items()
    return items if rest is None else [(e, k) for e, k in items if e.id != rest]


def _kept(session: Conversation, items: Items
          ) -> tuple[tuple[Translation, ...], frozenset[int]]:
    """The translations and ids of `items`, made once per list (the session keeps them).

    The session's own list has them made as it changes (a sentence at a time); a list
    with one left out has them made here, once.
    """
    if items is session.items():
        return session.in_force()
    if not _kept_for or _kept_for[0][0] is not items:
        _kept_for[:] = [(items, tuple(k.translation for _, k in items),
                         frozenset(e.id for e, _ in items))]
    return _kept_for[0][1], _kept_for[0][2]


def _translations(session: Conversation, items: Items) -> tuple[Translation, ...]:
    return _kept(session, items)[0]


def _ids(session: Conversation, items: Items) -> frozenset[int]:
    return _kept(session, items)[1]


def _nothing(session: Conversation) -> Made:
    """No sentence to add (forgetting, switching off: the rest is checked alone)."""
    return [], []


def _entry(session: Conversation, ident: int) -> Made:
    """A switched-off sentence, to be switched back on."""
    entry = session.kb.entry(ident)
    return [snapshot.Knowledge(kb_taught.translation(entry, session.kb), entry.placements)], []


_seen: OrderedDict[str, None] = OrderedDict()  # the worlds (their text) taught into
_SEEN_KEPT = 16


def _keep_now(world: World, session: Conversation, sighting: bool = True) -> None:
    """Ground the world's time 0 here, before the worker, when it was taught into before.

    A referent question of a turn asks the kept time 0 (solving.Now) when there is one;
    one made in the worker would die with it, so each turn would ground the world again.
    A world met the first time is left to the worker (a sentence that adds a thing makes
    a new world, and grounding every pair of things costs more than one question).
    """
    text = world.asp()
    if text in _seen:
        _seen.move_to_end(text)
        if now_of(world, session.substrate) is None:  # the first question of it here
            now_of(world, session.substrate)
        return
    if not sighting:
        return
    _seen[text] = None
    while len(_seen) > _SEEN_KEPT:
        _seen.popitem(last=False)


def _verified(session: Conversation, ids: frozenset[int] | None = None) -> None:
    """Remember that the KB as it is now was checked consistent (the next check builds on it).

    `ids`: the sentences in force now, when the caller knows them without going through
    the KB.
    """
    session.verified.add(ids if ids is not None else
                         frozenset(e.id for e in session.kb.active))


def _still_consistent(session: Conversation, now: World, taught: Sequence[Translation],
                      new: list[snapshot.Knowledge], after: World | None = None) -> bool:
    """Whether the new sentences keep a KB known to be consistent so (False: not known).

    Only what they reach is grounded (reach.py); when that analysis does not apply, False
    sends the caller to the whole check.
    """
    try:
        return reach.still_consistent(
            lambda: after or snapshot.world_of(now, new), taught, [k.translation for k in new],
            reach.changed_signatures(p for k in new for p in k.placements), session.substrate)
    except reach.Unknown:
        return False


def _matching(session: Conversation, text: str) -> Entry | None:
    """The last entry, in force or switched off, with these words."""
    found = [e for e in _with_words(session.kb, text) if e.status != "forgotten"]
    return found[-1] if found else None


class _Words:
    """The ids of a KB's entries by their words, kept as sentences are taught."""

    def __init__(self, kb: KnowledgeBase) -> None:
        self.kb = kb
        self.ids: dict[str, list[int]] = {}
        self.upto = 0  # entries gone through (entries are appended; their words never change)
        self.last = ""  # the text of the last of them, to notice a list that is not the same

    def entries(self, text: str) -> list[Entry]:
        """Every entry (any status) with these words, in the order taught."""
        entries = self.kb.entries
        if len(entries) < self.upto or (self.upto and entries[self.upto - 1].text != self.last):
            self.ids, self.upto = {}, 0
        for entry in entries[self.upto:]:
            self.ids.setdefault(words(entry.text), []).append(entry.id)
        if len(entries) > self.upto:
            self.upto, self.last = len(entries), entries[-1].text
        return [self.kb.entry(i) for i in self.ids.get(words(text), [])]


_words: list[_Words] = []  # the last KB's (one dialogue at a time)


def _with_words(kb: KnowledgeBase, text: str) -> list[Entry]:
    """The entries of `kb` with the words of `text` (any status), without going through all."""
    if not _words or _words[0].kb is not kb:
        _words[:] = [_Words(kb)]
    return _words[0].entries(text)


def _translate(session: Conversation, fresh: list[DRS]
               ) -> tuple[list[snapshot.Knowledge], list[str]]:
    """The new sentences as knowledge, with their moves; notes on words that fit nothing."""
    world = session.world()
    taken: set[str] = set()
    items, notes = [], []
    for drs in fresh:
        translation = kb_taught.fresh_constants(session.transformer.compile(drs), session.kb,
                                                taken)
        taken |= _constants(translation)
        # one question of the world answers the claims, the new thing's place and the
        # descriptions that fit nothing (each asked alone costs a solve)
        found = candidates(session.transformer.rules, drs, world, _asked(drs), False,
                           session.substrate)
        claimed = claimed_places(session.transformer.rules, drs, world, session.substrate,
                                 found)
        placed = [Placement(t, *world.placement(t, p)) for t, word, p in claimed
                  if movable(world, t, word, p)]
        introduced = _introduced(session, drs, translation, world, found)
        placed += introduced
        for placement in placed:
            world = placement.applied(world)
        items.append(snapshot.Knowledge(translation, tuple(placed)))
        if not _all_found(drs, len(claimed), bool(introduced)):
            notes += _unmatched(session, drs, world, found if not placed else None)
    _made_world[:] = [world]  # the world after them, for the check in this same worker
    return items, notes


_made_world: list[World] = []  # the world `_translate` made last (never sent back)


def _asked(drs: DRS) -> list[str]:
    """The referents whose candidates teaching needs: each claim's sides and the definites."""
    claims = [c for c in drs.box.conditions if isinstance(c, Atom) and c.kind == "relation"
              and c.claim and len(c.args) == 2]
    sides = [n for c in claims for n in c.args
             if drs.referents[n].definite or drs.referents[n].universal]
    if drs.kind == "existence":
        sides += [c.args[1] for c in claims if c.args[0] in drs.new]
    unmatched = [n for n, r in drs.referents.items() if r.definite and drs.mood == "assertion"]
    return list(dict.fromkeys([*sides, *unmatched]))


def _introduced(session: Conversation, drs: DRS, translation: Translation,
                world: World, found: dict[str, set[str]] | None = None) -> list[Placement]:
    """The new thing of "There is a red cup on the table.", on a place of the world.

    The sentence invents one constant (cup_1) with its sorts as facts (``cup(cup_1).``);
    when the place it names is one thing of the world where a small object can stand,
    the KB's world gets that object there, so tasks and questions can use it.
    """
    if drs.kind != "existence":
        return []
    sorts: dict[str, list[str]] = {}
    for rule in translation.rules:
        head = rule.rule.head
        if not rule.rule.body and head is not None and len(head.atom.args) == 1:
            name = str(head.atom.args[0])
            if name in kb_taught.invented(rule.text) and name not in world.things:
                sorts.setdefault(name, []).append(head.atom.name)
    claims = [c for c in drs.box.conditions if isinstance(c, Atom) and c.kind == "relation"
              and c.claim and len(c.args) == 2 and c.args[0] in drs.new]
    if len(sorts) != 1 or len(claims) != 1:
        return []
    name, kinds = next(iter(sorts.items()))
    where = claims[0].args[1]
    if found is None or where not in found:
        found = candidates(session.transformer.rules, drs, world, [where], False,
                           session.substrate)
    spots: set[str] = found.get(where, set())
    if len(spots) != 1:
        return []
    spot = next(iter(spots))
    # as the world would be with the new thing: only its kind matters here (a whole world
    # with it is made once, from the placement, when the sentence is taught)
    view = replace(world, things={**world.things, name: "object"})
    if not movable(view, name, claims[0].word, spot):
        return []
    return [Placement(name, *view.placement(name, spot), tuple(kinds))]


def _constants(translation: Translation) -> set[str]:
    return {name for r in translation.rules for name in kb_taught.invented(r.text)}


def movable(world: World, thing: str, word: str, place: str) -> bool:
    """Whether "THING is WORD PLACE" says where a movable thing now is.

    Objects stand on surfaces, in containers or in rooms; people are in rooms or at places.
    Furniture stays where the world file puts it.
    """
    kind = world.things.get(thing)
    if thing == place or kind not in ("object", "person"):
        return False
    if kind == "person" or place in world.rooms:
        return word in ("in", "at") or kind == "person"
    if word == "on":
        return world.has("surface", place)
    if word == "in":
        return world.has("container", place)
    return False


def _all_found(drs: DRS, claimed: int, introduced: bool) -> bool:
    """Whether every definite description was found to be one thing already.

    Each claim placed a thing (both its sides are one thing each), or the place a new
    thing was put on was one: then no description fits nothing, and asking the world
    again would only cost a solve.
    """
    claims = [c for c in drs.box.conditions if isinstance(c, Atom) and c.kind == "relation"
              and c.claim and len(c.args) == 2]
    if any(drs.referents[n].universal for c in claims for n in c.args):
        return False
    found = {n for c in claims for n in c.args} if claims and claimed == len(claims) else set()
    if introduced and len(claims) == 1:
        found.add(claims[0].args[1])
    definite = {n for n, r in drs.referents.items() if r.definite}
    return bool(definite) and definite <= found


def _unmatched(session: Conversation, drs: DRS, world: World,
               found: dict[str, set[str]] | None = None) -> list[str]:
    """"(there is no door here)": a definite description of information that fits nothing.

    `found`: the candidates already asked of this world, when the sentence moved nothing.
    """
    if drs.mood != "assertion":
        return []
    names = [n for n, r in drs.referents.items() if r.definite]
    if found is None:
        found = candidates(session.transformer.rules, drs, world, names, False,
                           session.substrate)
    found = {n: things for n, things in found.items() if n in names}
    say = replies(session.lang)
    return [say("note_fits_nothing", phrase=drs.referents[n].phrase.lower())
            for n, things in found.items() if not things]


def forget(session: Conversation, ident: int) -> Reply:
    """Forget a taught sentence (undo gives it back), if the rest still stands without it."""
    entry = session.kb.entry(ident)
    say = replies(session.lang)
    if entry.status == "forgotten":
        return Reply("nothing", say("already_forgotten", id=ident, text=entry.text),
                     entries=[entry])
    refused = _without(session, entry, "cannot_forget")
    if refused is not None:
        return refused
    entry = session.kb.set_status(ident, "forgotten", "forget")
    _verified(session)
    return _changed(session, Reply("forgotten", say("forgot", id=entry.id, text=entry.text),
                                   entries=[entry]))


def switch(session: Conversation, ident: int, on: bool) -> Reply:
    """Switch a taught sentence off (kept, not used) or back on (checked again)."""
    entry = session.kb.entry(ident)
    if on and not entry.active:
        checked = _checked(session, _entry, (ident,))
        if isinstance(checked, Reply):
            return checked
        if checked[1] is not None:
            return explain.refusal(session, [k.translation for k in checked[0][0]],
                                   checked[1])
    elif not on and entry.active:
        refused = _without(session, entry, "cannot_switch_off")
        if refused is not None:
            return refused
    entry = session.kb.set_status(ident, "active" if on else "off", "on" if on else "off")
    _verified(session)
    said = replies(session.lang)("switched_on" if on else "switched_off", id=entry.id,
                                 text=entry.text)
    return _changed(session, Reply("switched", said, entries=[entry]))


def _without(session: Conversation, entry: Entry, cannot: str) -> Reply | None:
    """A refusal when the knowledge left without `entry` would contradict itself.

    `cannot` is the reply that says what cannot be done ("cannot_forget").
    """
    checked = _checked(session, _nothing, rest=entry.id)
    if isinstance(checked, Reply):
        return checked
    conflict = checked[1]
    if conflict is None:
        return None
    reply = explain.refusal(session, [], conflict)
    reply.text = (replies(session.lang)(cannot, id=entry.id, text=entry.text) + "\n"
                  + reply.text.split("\n", 1)[1])
    return reply


def forget_sentence(session: Conversation, sentence: str) -> Reply:
    """Forget the taught sentence with these words ("Forget that the book is …")."""
    match = _matching(session, sentence)
    if match is None:
        gone = _with_words(session.kb, sentence)
        if gone:
            return forget(session, gone[-1].id)
        say = replies(session.lang)
        taught = say("entries_separator").join(say("entry", id=e.id, text=e.text)
                                               for e in session.kb.shown)
        return Reply("nothing", say("not_told",
                                    sentence=sentence[:1].lower() + sentence[1:].rstrip(".。"),
                                    taught=taught or say("nothing_taught")))
    return forget(session, match.id)


def forget_last(session: Conversation) -> Reply:
    """Forget the sentence taught last that is still in force."""
    active = session.kb.active
    if not active:
        return Reply("nothing", replies(session.lang)("nothing_to_forget"))
    return forget(session, max(active, key=lambda e: e.id).id)


def undo(session: Conversation) -> Reply:
    """Take back the last change to the KB (it gives back a state the KB had before)."""
    undone = session.kb.undo()
    say = replies(session.lang)
    if undone is None:
        return Reply("nothing", say("nothing_to_undo"))
    change, entry = undone
    key = ("took_back" if change.before == "new" else
           "in_force_again" if entry.status == "active" else f"{entry.status}_again")
    return _changed(session, Reply("undone", say(key, id=entry.id, text=entry.text),
                                   entries=[entry]))


def _changed(session: Conversation, reply: Reply) -> Reply:
    session.changed()
    session.remember(LastTurn(TurnKind.CHANGED, reply.text))
    return reply
