"""Rules whose grounding is finite by construction: no recursion through arithmetic.

clingo grounds ``n(X+1) :- n(X).`` forever (and the planner with it), and grounding
cannot be interrupted. Rules from disk (templates of a ``--rules`` module, a hand-edited
``knowledge.yaml``) are refused when a rule computes a new term with arithmetic — in its
head, or through an assignment ``Y = X+1`` that binds a head variable — and its head
predicate depends on itself through the rules (the same strongly connected component of
the predicate dependency graph). Arithmetic over a finite domain (``T-1`` in a body, a
head computed from non-recursive facts) stays allowed.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence

from kejia.transform.terms import BinOp, BodyItem, Cmp, Fn, Lit, Rule, Term, Var

Predicate = tuple[str, int]


def _terms(term: Term) -> Iterator[Term]:
    yield term
    if isinstance(term, (Fn, BinOp)):
        children = term.args if isinstance(term, Fn) else (term.left, term.right)
        for child in children:
            yield from _terms(child)


def _has_arithmetic(term: Term) -> bool:
    return any(isinstance(t, BinOp) for t in _terms(term))


def computes(rule: Rule) -> bool:
    """Whether a rule computes a term: arithmetic in its head or in an assignment."""
    if rule.head is None:
        return False
    return _has_arithmetic(rule.head.atom) or any(
        isinstance(item, Cmp) and item.op == "=" and (
            _has_arithmetic(item.left) or _has_arithmetic(item.right)) for item in rule.body)


def _computed_head(rule: Rule, cyclic: set[Predicate]) -> bool:
    """Whether the head holds a term made by arithmetic that nothing finite bounds.

    ``n(X+1) :- n(X)`` computes in the head; ``n(Y) :- n(X), Y = X+1`` through an
    assignment, unless Y is also bound by an atom outside the recursion
    (``n(Y) :- n(X), dom(Y), Y = X+1`` only checks the sum over a finite ``dom``).
    """
    if rule.head is None:
        return False
    if _has_arithmetic(rule.head.atom):
        return True
    head_vars = {t.name for t in _terms(rule.head.atom) if isinstance(t, Var)}
    bounded = {t.name for item in rule.body if isinstance(item, Lit) and not item.negated
               and (item.atom.name, len(item.atom.args)) not in cyclic
               for t in _terms(item.atom) if isinstance(t, Var)}
    for item in rule.body:
        if isinstance(item, Cmp) and item.op == "=":
            for side, other in ((item.left, item.right), (item.right, item.left)):
                if isinstance(side, Var) and side.name in head_vars - bounded \
                        and _has_arithmetic(other):
                    return True
    return False


def _predicate(item: BodyItem) -> Predicate | None:
    return (item.atom.name, len(item.atom.args)) if isinstance(item, Lit) else None


def unbounded(rules: Sequence[Rule]) -> int | None:
    """The index of the first rule that recurses through arithmetic, or None.

    `rules` are all the rules that are grounded together (a module's templates, a KB).
    """
    if not any(computes(rule) for rule in rules):
        return None  # nothing to refuse: no need for the dependency graph (nor networkx)
    import networkx as nx  # only here: importing it costs a start-up a good part of a second

    graph: nx.DiGraph = nx.DiGraph()
    for rule in rules:
        if rule.head is None:
            continue
        head = (rule.head.atom.name, len(rule.head.atom.args))
        graph.add_node(head)
        for item in rule.body:
            if (body := _predicate(item)) is not None:
                graph.add_edge(body, head)
    cyclic = {node for component in nx.strongly_connected_components(graph)
              for node in component
              if len(component) > 1 or graph.has_edge(node, node)}
    for index, rule in enumerate(rules):
        if rule.head is not None and (rule.head.atom.name, len(rule.head.atom.args)) in cyclic \
                and _computed_head(rule, cyclic):
            return index
    return None


REASON = ("it computes a new term with arithmetic from its own predicate, so its grounding "
          "would never end (as with n(X+1) :- n(X)); bind the new term by a finite domain "
          "(n(Y) :- n(X), dom(Y), Y = X+1) or write a time step from a body atom at T-1")
