"""Golden comparison is up to variable names and literal order, and no looser."""

from __future__ import annotations

from kejia.transform.canonical import canonical_program


def same(a: str, b: str) -> bool:
    return canonical_program(a) == canonical_program(b)


def test_renaming_and_reordering_are_the_same_program():
    assert same("holds(samelocation(X,Y),0) :- book(X), table(Y).",
                "holds(samelocation(A,B),0) :- table(B), book(A).")


def test_rule_order_does_not_matter():
    assert same("a :- b. :- not a.", ":- not a. a :- b.")


def test_swapped_arguments_differ():
    assert not same("p(X,Y) :- q(X), r(Y).", "p(Y,X) :- q(X), r(Y).")


def test_literals_sharing_a_shape_are_matched_by_structure():
    paper = ("f(X,T) :- on(X,Y,T), s(Y), e(Y,Z), b(Z), e(U,Z), U != Y, not o(U,T).")
    shuffled = ("f(A,T) :- e(C,B), e(D,B), on(A,D,T), b(B), s(D), C != D, not o(C,T).")
    assert same(paper, shuffled)
    assert not same(paper, paper.replace("not o(U,T)", "not o(Y,T)"))


def test_duplicates_count():
    assert not same("a. a.", "a.")
