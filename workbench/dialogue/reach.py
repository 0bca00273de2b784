"""What a change of the KB can contradict: the part of the time-0 program it reaches.

Teaching a sentence used to ground the whole KB at time 0 to see that it still has an
answer set, so every sentence cost more than the one before. But a KB that was
consistent can only become inconsistent through a constraint that reads what the
change touches. Each rule of the time-0 program (the substrate's ``base`` and
``state(0)``, the taught rules, the world's facts) is summed up by the signatures it
defines and reads, a signature being a predicate, or for ``holds/2`` the fluent
(``holds:on/2``). From what the change defines or moves, everything it reaches
downstream is followed; the constraints among them are the only ones that can fail.
None: the KB stays consistent, nothing is grounded. Some: only they and what they read
(upstream, transitively) are grounded, a few rules where the KB has thousands.

This is exact when the time-0 program is deterministic (stratified: no choice or
disjunction, no cycle through negation or a non-monotone aggregate), which the
household substrate and the LSNL's rules are: then the program has at most one answer
set, what the change does not reach keeps its value, and only the constraints reached
can fail. When it is not, or a rule has a construct this does not know, `Unknown` is
the answer and the caller grounds everything, as before.
"""

from __future__ import annotations

import functools
import operator
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

import clingo
from clingo import ast
from clingo.ast import ASTType

from kejia.kb.store import Placement
from kejia.kb.world import World
from kejia.planner.compose import compose
from kejia.planner.solving import Limits, Solver
from kejia.planner.substrate import Substrate, default_substrate
from kejia.transform.engine import Translation

Sig = tuple[str, str]  # ("holds/2", "on/2") for a fluent, ("cup/1", "") for a predicate
ANY_FLUENT = "*"  # holds(F,T) of a variable fluent: every fluent
_TIME_PARTS = ("base", "state")  # the parts grounded at time 0
_IGNORED = (ASTType.Program, ASTType.Comment, ASTType.ShowSignature, ASTType.ShowTerm,
            ASTType.Minimize, ASTType.Defined)


class Unknown(Exception):
    """The program is not one this analysis is exact for: ground it all."""


@dataclass(frozen=True)
class Piece:
    """One rule of the time-0 program, summed up by the signatures it defines and reads."""

    text: str
    part: str  # base | state
    heads: frozenset[Sig]
    positive: frozenset[Sig]  # read positively (or in a monotone aggregate)
    negative: frozenset[Sig]  # read under negation, in a condition, or a non-monotone aggregate
    constraint: bool  # no head, or a head that bounds a choice

    @property
    def reads(self) -> frozenset[Sig]:
        """Every signature the rule reads."""
        return self.positive | self.negative


@dataclass(frozen=True)
class Reached:
    """What a change reaches: the constraints that may fail, and the rules they need."""

    constraints: tuple[Piece, ...]
    needed: tuple[Piece, ...]  # the constraints and every rule upstream of them
    facts: frozenset[Sig]  # the world facts those rules read


# --- summing rules up -----------------------------------------------------------------
def _signature(atom: ast.AST) -> Sig | None:
    """The signature of a symbolic atom's term; None for a comparison or a constant."""
    if atom.ast_type != ASTType.SymbolicAtom:
        if atom.ast_type in (ASTType.Comparison, ASTType.BooleanConstant):
            return None
        raise Unknown(f"an atom of kind {atom.ast_type}")
    term = atom.symbol
    if term.ast_type == ASTType.UnaryOperation:  # classical negation -p(X)
        term = term.argument
    if term.ast_type == ASTType.SymbolicTerm:
        symbol = term.symbol
        return (f"{symbol.name}/{len(symbol.arguments)}", "")
    if term.ast_type != ASTType.Function or term.external:
        raise Unknown(f"an atom term of kind {term.ast_type}")
    name = f"{term.name}/{len(term.arguments)}"
    if term.name == "holds" and term.arguments:
        fluent = term.arguments[0]
        if fluent.ast_type == ASTType.Function:
            return (name, f"{fluent.name}/{len(fluent.arguments)}")
        if fluent.ast_type == ASTType.SymbolicTerm and fluent.symbol.type == \
                clingo.SymbolType.Function:
            return (name, f"{fluent.symbol.name}/{len(fluent.symbol.arguments)}")
        return (name, ANY_FLUENT)
    return (name, "")


def _monotone(aggregate: ast.AST) -> bool:
    """#count or #sum+ with lower bounds only: more true atoms never make it false."""
    lower = (clingo.ast.ComparisonOperator.GreaterThan,
             clingo.ast.ComparisonOperator.GreaterEqual)
    upper_left = (clingo.ast.ComparisonOperator.LessThan,
                  clingo.ast.ComparisonOperator.LessEqual)
    if aggregate.function not in (clingo.ast.AggregateFunction.Count,
                                  clingo.ast.AggregateFunction.SumPlus):
        return False
    right, left = aggregate.right_guard, aggregate.left_guard
    return (right is None or right.comparison in lower) \
        and (left is None or left.comparison in upper_left)


def _body(items: Iterable[ast.AST], positive: set[Sig], negative: set[Sig]) -> None:
    for item in items:
        if item.ast_type == ASTType.Literal and item.atom.ast_type == ASTType.BodyAggregate:
            monotone = _monotone(item.atom) and item.sign == ast.Sign.NoSign
            for element in item.atom.elements:
                _body(element.condition, positive if monotone else negative, negative)
        elif item.ast_type == ASTType.Literal:
            sig = _signature(item.atom)
            if sig is not None:
                (positive if item.sign == ast.Sign.NoSign else negative).add(sig)
        elif item.ast_type == ASTType.ConditionalLiteral:
            _body([item.literal, *item.condition], negative, negative)
        else:
            raise Unknown(f"a body element of kind {item.ast_type}")


def _head(head: ast.AST, heads: set[Sig], reads: set[Sig]) -> bool:
    """The head's signatures into `heads`; whether the head constrains (bounds a choice)."""
    if head.ast_type == ASTType.Literal:
        sig = _signature(head.atom)
        if sig is None:  # #false or a comparison: a constraint
            return True
        heads.add(sig)
        return False
    if head.ast_type == ASTType.Aggregate:  # a choice {a; b}: bounded, it constrains
        for element in head.elements:
            _head(element.literal, heads, reads)
            _body(element.condition, reads, reads)
        raise Unknown("a choice rule at time 0")
    raise Unknown(f"a head of kind {head.ast_type}")


def pieces(statements: Iterable[ast.AST], part: str = "base") -> list[Piece]:
    """The rules of parsed statements, each summed up (``#program`` switches the part)."""
    found = []
    for statement in statements:
        if statement.ast_type == ASTType.Program:
            part = statement.name
            continue
        if statement.ast_type in _IGNORED or part not in _TIME_PARTS:
            continue
        if statement.ast_type != ASTType.Rule:
            raise Unknown(f"a statement of kind {statement.ast_type}")
        heads: set[Sig] = set()
        positive: set[Sig] = set()
        negative: set[Sig] = set()
        constraint = _head(statement.head, heads, positive)
        _body(statement.body, positive, negative)
        if part == "state" and _only_later(statement):
            continue  # "still(X,t) :- fixed(X), t > 0.": nothing at time 0
        found.append(Piece(str(statement), part, frozenset(heads), frozenset(positive),
                           frozenset(negative), constraint))
    return found


def _only_later(rule: ast.AST) -> bool:
    """Whether a state(t) rule has ``t > 0`` (or ``t >= 1``) in its body: false at 0."""
    for item in rule.body:
        atom = getattr(item, "atom", None)
        if item.ast_type != ASTType.Literal or atom is None \
                or atom.ast_type != ASTType.Comparison or item.sign != ast.Sign.NoSign:
            continue
        text = str(atom).replace(" ", "")
        if text in ("t>0", "t>=1", "0<t", "1<=t"):
            return True
    return False


@functools.cache
def substrate_pieces(substrate: Substrate) -> tuple[Piece, ...]:
    """The substrate's time-0 rules, summed up once."""
    return tuple(pieces(substrate.statements()))


_kept: dict[int, tuple[Translation, tuple[Piece, ...]]] = {}
_KEPT = 8192


def taught_pieces(translation: Translation, substrate: Substrate) -> tuple[Piece, ...]:
    """A translation's time-0 rules as the check grounds them (composed), summed up once."""
    kept = _kept.get(id(translation))
    if kept is not None and kept[0] is translation:
        return kept[1]
    parts = compose([translation], substrate)
    statements: list[ast.AST] = []
    program = "#program base.\n" + "\n".join(parts.base) + "\n#program state(t).\n" \
        + "\n".join(parts.state)
    try:
        ast.parse_string(program, statements.append)
    except RuntimeError:
        raise Unknown("a taught rule clingo cannot parse") from None
    made = tuple(pieces(statements))
    if len(_kept) >= _KEPT:
        _kept.clear()
    _kept[id(translation)] = (translation, made)  # holding it keeps its id unique
    return made


def prepared(translations: Iterable[Translation], substrate: Substrate | None = None) -> None:
    """Sum up these translations' rules now (each once), e.g. before a worker is forked."""
    try:
        indexed(substrate or default_substrate(),
                translations if isinstance(translations, tuple) else tuple(translations))
    except Unknown:
        pass  # the check grounds everything then


# --- following a change ---------------------------------------------------------------
class _Index:
    """Signatures to the rules that read and define them, kept as translations come and go.

    A fluent wildcard (``holds(F,T)``) reads and defines every fluent. The signature graph
    (head to what it reads, marked where through negation) is kept with it, so a change
    is checked for a cycle through negation by its own edges.
    """

    def __init__(self) -> None:
        self.readers: dict[Sig, dict[int, Piece]] = {}
        self.definers: dict[Sig, dict[int, Piece]] = {}
        self.edges: dict[tuple[Sig, Sig], list[int]] = {}  # → [positive, negative] counts
        self.graph: dict[Sig, dict[Sig, int]] = {}
        # the same edges from what is read to the heads reading it, and the constraints by
        # what they read: following a change goes through signatures, not through every
        # rule reading one (a rule touched in a forked worker is a page copied)
        self.feeds: dict[Sig, dict[Sig, int]] = {}
        self.checking: dict[Sig, dict[int, Piece]] = {}
        self.held: dict[int, tuple[object, tuple[Piece, ...]]] = {}  # id → (owner, pieces)
        self.size = 0  # pieces held

    def add(self, owner: object, made: Sequence[Piece]) -> None:
        if id(owner) in self.held:
            return
        self.held[id(owner)] = (owner, tuple(made))
        self._count(made, 1)
        self.size += len(made)

    def remove(self, key: int) -> None:
        _, made = self.held.pop(key)
        self._count(made, -1)
        self.size -= len(made)

    def _count(self, made: Sequence[Piece], step: int) -> None:
        for piece in made:
            for sig in piece.reads:
                _tally(self.readers.setdefault(sig, {}), piece, step)
                if piece.constraint:
                    _tally(self.checking.setdefault(sig, {}), piece, step)
            for sig in piece.heads:
                _tally(self.definers.setdefault(sig, {}), piece, step)
                for read in piece.reads:
                    counts = self.edges.setdefault((sig, read), [0, 0])
                    counts[read in piece.negative] += step
                    _step(self.graph.setdefault(sig, {}), read, step)
                    _step(self.feeds.setdefault(read, {}), sig, step)

    def _like(self, sig: Sig) -> list[Sig]:
        if sig[1] == ANY_FLUENT:
            return [s for s in {*self.readers, *self.definers} if s[0] == sig[0]]
        return [sig, (sig[0], ANY_FLUENT)]

    def fed(self, sig: Sig) -> Iterable[Sig]:
        """The heads of the rules that read `sig` (a wildcard: any fluent like it)."""
        return (h for s in self._like(sig) for h in self.feeds.get(s, {}))

    def checked(self, sig: Sig) -> Iterable[Piece]:
        """The constraints that read `sig`."""
        return (p for s in self._like(sig) for p in self.checking.get(s, {}).values())

    def defining(self, sig: Sig) -> Iterable[Piece]:
        return (p for s in self._like(sig) for p in self.definers.get(s, {}).values())

    def reaches(self, start: Sig, goal: Sig) -> bool:
        """Whether `goal` is read, transitively, by the rules defining `start`."""
        seen, todo = {start}, [start]
        while todo:
            for nxt in (t for r in self.graph.get(todo.pop(), {}) for t in self._like(r)):
                if nxt == goal:
                    return True
                if nxt not in seen:
                    seen.add(nxt)
                    todo.append(nxt)
        return False

    def check_stratified(self, edges: Iterable[tuple[Sig, Sig]]) -> None:
        """Unknown if one of these edges lies on a cycle through negation."""
        negative = [e for e, (_, n) in self.edges.items() if n > 0]
        for head, read in edges:
            if not self.reaches(read, head) and head != read:
                continue  # on no cycle
            for first, second in negative:  # is a negative edge on a cycle with it?
                if (first == second or self.reaches(second, first)) \
                        and (self.reaches(second, head) or second == head) \
                        and (self.reaches(read, first) or read == first):
                    raise Unknown("a cycle through negation at time 0")


def _step(row: dict[Sig, int], sig: Sig, step: int) -> None:
    row[sig] = row.get(sig, 0) + step
    if row[sig] <= 0:
        del row[sig]


def _tally(table: dict[int, Piece], piece: Piece, step: int) -> None:
    if step > 0:
        table[id(piece)] = piece
    else:
        table.pop(id(piece), None)


def _downstream(index: _Index, changed: Iterable[Sig]) -> set[Sig]:
    reached: set[Sig] = set()
    todo = list(changed)
    while todo:
        sig = todo.pop()
        if sig in reached:
            continue
        reached.add(sig)
        todo.extend(h for h in index.fed(sig) if h not in reached)
    return reached


_index = _Index()  # the time-0 program of the last check: its rules come and go with the KB
_substrate_in: list[Substrate] = []
# what the index holds, while that is known: a sequence the caller keeps (a tuple) and the
# few translations a check added after it. Asked again with the same, nothing is gone
# through; nor when the two differ at their end (a worker forked from this process would
# copy every page it touched, even to count a reference)
_made_of: list[tuple[Sequence[Translation], tuple[Translation, ...]]] = []


def indexed(substrate: Substrate, translations: Sequence[Translation]) -> _Index:
    """The index of the substrate and these translations, changed from the last one's."""
    global _index
    if _substrate_in != [substrate]:
        _index, _substrate_in[:] = _Index(), [substrate]
        _made_of.clear()
        made = substrate_pieces(substrate)
        _index.add(substrate, made)
        _index.check_stratified({(h, r) for p in made for h in p.heads for r in p.reads})
    if _made_of and _made_of[0][0] is translations and not _made_of[0][1]:
        return _index
    if not (_made_of and _changed_at_end(substrate, *_made_of.pop(), translations)):
        wanted = {id(t): t for t in translations}
        for key in [k for k, (owner, _) in _index.held.items()
                    if k not in wanted and owner is not substrate]:
            _index.remove(key)
        _add(substrate, translations)
    if isinstance(translations, tuple):
        _made_of.append((translations, ()))
    return _index


def _changed_at_end(substrate: Substrate, base: Sequence[Translation],
                    extra: tuple[Translation, ...], after: Sequence[Translation]) -> bool:
    """Change the index from `base` and `extra` (what it holds) to `after` at their ends.

    Teaching appends a sentence (read back from the KB: a new translation of the one just
    checked) and undo takes it back: only those are gone through, so a check costs the same
    in a KB of any size. False (nothing done) for any other change.
    """
    if len(_index.held) != len(base) + len(extra) + 1:
        return False  # held less than one owner per item (one was there twice)
    shared = min(len(base), len(after))
    if all(map(operator.is_, base, after)):
        if shared == len(base):  # then how much of `extra` `after` has too
            shared += next((i for i, (a, b) in enumerate(zip(extra, after[shared:],
                                                                strict=False)) if a is not b),
                           min(len(extra), len(after) - shared))
    else:
        shared -= 1
        if shared < 0 or not all(map(operator.is_, base[:shared], after[:shared])):
            return False
    for translation in (*base[shared:], *extra[max(0, shared - len(base)):]):
        _index.remove(id(translation))
    _add(substrate, after[shared:])
    return True


def _add(substrate: Substrate, translations: Iterable[Translation]) -> None:
    try:
        for translation in translations:
            if id(translation) not in _index.held:
                made = taught_pieces(translation, substrate)
                _index.add(translation, made)
                _index.check_stratified({(h, r) for p in made for h in p.heads
                                         for r in p.reads})
    except Unknown:
        _substrate_in.clear()  # built again (and refused again) next time
        raise


def reached(index: _Index, changed: Iterable[Sig], new: Sequence[Piece]) -> Reached:
    """The constraints a change can make fail, and the rules and facts they need.

    `index` holds the whole time-0 program after the change, `changed` the signatures
    the change defines, removes or moves, `new` its own rules (their constraints count).
    """
    down = _downstream(index, [*changed, *(s for p in new for s in p.heads)])
    constraints = {id(p): p for sig in down for p in index.checked(sig)}
    constraints.update({id(p): p for p in new if p.constraint})
    needed: dict[int, Piece] = dict(constraints)
    read: set[Sig] = set()
    todo = [s for p in constraints.values() for s in p.reads]
    while todo:
        sig = todo.pop()
        if sig in read:
            continue
        read.add(sig)
        for piece in index.defining(sig):
            if id(piece) not in needed:
                needed[id(piece)] = piece
                todo.extend(piece.reads)
    return Reached(tuple(constraints.values()), tuple(needed.values()), frozenset(read))


# --- the check ------------------------------------------------------------------------
def changed_signatures(placements: Iterable[Placement]) -> set[Sig]:
    """What placements change in the world's facts (where things are, a new thing's sorts)."""
    return {sig for p in placements for sig in p.signatures()}


def still_consistent(world: World | Callable[[], World], taught: Sequence[Translation],
                     new: Sequence[Translation], changed: Iterable[Sig],
                     substrate: Substrate | None = None, limits: Limits | None = None
                     ) -> bool:
    """Whether the KB, consistent before, stays so with `new` and the world `world`.

    `world` is the world after the change (or makes it: it is needed only when a
    constraint is reached). `taught` are the sentences in force (consistent with the
    world before), `new` the rules added, `changed` what else differs (the placements'
    signatures, a sentence left out's heads). Only the constraints the change reaches
    are grounded, with what they read.

    Raises:
        Unknown: the analysis is not exact for this program; check it all.
    """
    substrate = substrate or default_substrate()
    index = indexed(substrate, taught)
    if new:
        held = _made_of.pop() if _made_of else None  # it holds more than `taught` now
        _add(substrate, new)
        if held is not None:
            _made_of.append((held[0], (*held[1], *new)))
    mine = [p for t in new for p in taught_pieces(t, substrate)]
    found = reached(index, changed, mine)
    last_check.clear()
    last_check.update(rules=len(found.needed), constraints=len(found.constraints),
                      program=index.size)
    if not found.constraints:
        return True
    return _satisfiable(world if isinstance(world, World) else world(), found, limits)


last_check: dict[str, int] = {}  # what the last check grounded (for tests and benchmarks)


def _satisfiable(world: World, found: Reached, limits: Limits | None) -> bool:
    solver = Solver(limits or Limits.none())
    base = [p.text for p in found.needed if p.part == "base"]
    state = [p.text for p in found.needed if p.part == "state"]
    solver.add("base", [], world.asp_of(found.facts))
    solver.add("base", [], "\n".join([*base, "#show kejia_nothing/0."]))
    solver.add("state", ["t"], "\n".join(state))
    solver.ground([("base", []), ("state", [clingo.Number(0)])])
    return solver.first_model(shown=True) is not None
