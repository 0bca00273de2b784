"""Golden comparison is up to variable names and literal order, and no looser."""

from __future__ import annotations

import pytest

from kejia.transform.canonical import difference, same_program
from kejia.transform.errors import CompileError


def test_renaming_and_reordering_are_the_same_program():
    assert same_program("holds(samelocation(X,Y),0) :- book(X), table(Y).",
                        "holds(samelocation(A,B),0) :- table(B), book(A).")


def test_rule_order_does_not_matter():
    assert same_program("a :- b. :- not a.", ":- not a. a :- b.")


def test_swapped_arguments_differ():
    assert not same_program("p(X,Y) :- q(X), r(Y).", "p(Y,X) :- q(X), r(Y).")


def test_renaming_must_be_one_to_one():
    assert not same_program("p :- q(X,Y).", "p :- q(X,X).")
    assert not same_program("p :- q(X,X).", "p :- q(X,Y).")


def test_literals_sharing_a_shape_are_matched_by_structure():
    paper = "f(X,T) :- on(X,Y,T), s(Y), e(Y,Z), b(Z), e(U,Z), U != Y, not o(U,T)."
    shuffled = "f(A,T) :- e(C,B), e(D,B), on(A,D,T), b(B), s(D), C != D, not o(C,T)."
    assert same_program(paper, shuffled)
    assert not same_program(paper, paper.replace("not o(U,T)", "not o(Y,T)"))


def test_large_symmetric_rules_compare_whatever_the_names():
    five = ", ".join(f"holds(samelocation(user,{v}),lasttime), can({v})" for v in "ABCDE")
    chain = ", ".join(f"{a} < {b}" for a, b in zip("ABCD", "BCDE", strict=True))
    renamed = five.replace("A", "Q") + ", " + chain.replace("A", "Q")
    assert same_program(f"goal :- {five}, {chain}.", f"goal :- {renamed}.")


def test_duplicates_count():
    assert not same_program("a. a.", "a.")


def test_difference_shows_rules_as_written():
    missing, unexpected = difference("goal :- holds(closed(X),lasttime), door(X).",
                                     "goal :- holds(open(X),lasttime), door(X).")
    assert missing == ["goal :- holds(closed(X),lasttime), door(X)."]
    assert unexpected == ["goal :- holds(open(X),lasttime), door(X)."]


@pytest.mark.parametrize("text", ['#include "secret.lp".', "#script (python) x #end.",
                                  "#show a/0."])
def test_expected_asp_refuses_directives(text):
    with pytest.raises(CompileError):
        difference(text, "a.")
