"""The engine's term walk: substitution of variables and renaming of constants."""

from __future__ import annotations

import pytest

from kejia.transform._ast import parse_statements
from kejia.transform.terms import (
    BinOp,
    Fn,
    Num,
    Rule,
    Var,
    map_terms,
    rename_constants,
    rule_from_ast,
    substitute,
)


def parse(text: str) -> Rule:
    """One rule, as the engine holds it."""
    (statement,) = parse_statements(text, "test")
    return rule_from_ast(statement)


@pytest.mark.parametrize(("rule", "mapping", "expected"), [
    ("holds(on(X,Y),T) :- cup(X), table(Y).", {"X": Fn("cup1"), "T": Num(0)},
     "holds(on(cup1,Y),0) :- cup(cup1), table(Y)."),
    ("next(T+1) :- step(T), T < lasttime.", {"T": Var("t")}, "next(t+1) :- step(t), t < lasttime."),
    (":- holds(falling(X),T), not safe(X).", {"X": Fn("f", (Var("Y"),))},
     ":- holds(falling(f(Y)),T), not safe(f(Y))."),
    ("p(X) :- q(X,Z), X != Z.", {}, "p(X) :- q(X,Z), X != Z."),
])
def test_substitute_replaces_variables_everywhere(rule: str, mapping, expected: str) -> None:
    assert str(substitute(parse(rule), mapping)) == expected


def test_substitute_leaves_constants_and_renaming_leaves_variables() -> None:
    rule = parse("goal :- holds(on(X,table),lasttime).")
    assert substitute(rule, {"table": Var("Q"), "lasttime": Num(9)}) == rule
    assert rename_constants(rule, {"X": Fn("cup1")}) == rule


@pytest.mark.parametrize(("rule", "mapping", "expected"), [
    ("goal :- holds(on(X,table),lasttime).", {"lasttime": Var("t")},
     "goal :- holds(on(X,table),t)."),
    ("p(cup_1) :- q(cup_1, T+cup_1).", {"cup_1": Fn("cup_2")}, "p(cup_2) :- q(cup_2,T+cup_2)."),
    ("on(a,b) :- a(X), X != a.", {"a": Fn("box")}, "on(box,b) :- a(X), X != box."),
])
def test_rename_constants_replaces_constants_not_predicate_names(rule: str, mapping,
                                                                  expected: str) -> None:
    assert str(rename_constants(parse(rule), mapping)) == expected


def test_a_term_replaced_whole_is_not_walked_into() -> None:
    seen: list[str] = []

    def change(term):  # noqa: ANN001, ANN202
        seen.append(str(term))
        return Fn("it") if term == Fn("f", (Var("X"),)) else None

    assert str(map_terms(parse("p(f(X),g(X)) :- q(X).").head, change)) == "p(it,g(X))"
    assert seen == ["p(f(X),g(X))", "f(X)", "g(X)", "X"]  # outermost first, not into f(X)


def test_terms_alone_are_walked_too() -> None:
    term = BinOp(Var("T"), "+", Num(1))
    assert substitute(term, {"T": Num(4)}) == BinOp(Num(4), "+", Num(1))
    assert rename_constants(Fn("a"), {"a": Num(3)}) == Num(3)
