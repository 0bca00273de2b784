"""The emitted programs mean what the sentences say: solved with world facts (clintest)."""

from __future__ import annotations

import pytest
from clintest.assertion import Contains, Not
from clintest.quantifier import All, Exact
from clintest.solver import Clingo
from clintest.test import Assert

from kejia.grammar.errors import SemanticError
from kejia.transform.validation import Validator


def _check(program: str, quantifier, assertion) -> None:
    test = Assert(quantifier, assertion)
    Clingo(["0"], program).solve(test)
    test.assert_()


BOARD = """
board(b). endof(e1,b). endof(e2,b). sticking_out(e1).
holds(on(red,e1),0).
"""


def test_information_locates_the_book_at_the_table(asp):
    program = asp("The book is on the table.") + "\nbook(b1). table(t1)."
    _check(program, All(), Contains("holds(samelocation(b1,t1),0)"))


def test_existential_introduces_a_new_can_on_each_table(asp):
    program = asp("There is a red can on the table.") + "\ntable(t1)."
    _check(program, All(), Contains("holds(samelocation(red_can_1,t1),0)"))
    _check(program, All(), Contains("red(red_can_1)"))


def test_falling_rule_when_the_other_end_is_empty(asp):
    rule = asp("An object will fall if it is on the sticking-out end of a board and there is "
               "nothing on the other end of the board.")
    _check(rule + BOARD, All(), Contains("holds(falling(red),0)"))


def test_nothing_falls_when_the_other_end_holds_a_counterweight(asp):
    rule = asp("An object will fall if it is on the sticking-out end of a board and there is "
               "nothing on the other end of the board.")
    _check(rule + BOARD + "holds(on(green,e2),0).", All(),
           Not(Contains("holds(falling(red),0)")))


def test_the_other_end_is_never_the_same_end(asp):
    # A board with one end only: that end is not "the other end" of itself.
    rule = asp("An object will fall if it is on the sticking-out end of a board and there is "
               "nothing on the other end of the board.")
    world = "board(b). endof(e1,b). sticking_out(e1). holds(on(red,e1),0)."
    _check(rule + world, All(), Not(Contains("holds(falling(red),0)")))


def test_the_papers_printed_rule_is_refused_by_clingo():
    printed = ("holds(falling(X),T) :- holds(on(X,Y),T), sticking_out(Y), endof(Y,Z), board(Z), "
               "endof(U,Z), not holds(on(V,U),T).")
    messages = Validator().check(printed, "paper")
    assert any("'V' is unsafe" in m for m in messages)


def test_give_jim_a_red_bottle_is_reached_only_in_the_right_final_state(asp):
    goal = asp("Give Jim a red bottle.") + "\njim(j). red(b). bottle(b)."
    _check(goal + "holds(with(b,j),lasttime).", Exact(1), Contains("goal"))  # in his hands
    _check(goal + "holds(samelocation(j,b),lasttime).", Exact(0), Contains("goal"))
    _check(goal, Exact(0), Contains("goal"))


def test_two_cans_need_two_distinct_cans_in_the_dining_room(asp):
    goal = asp("Fetch two cans from the dining room.") + """
        dining_room(d). can(c1). can(c2).
        holds(samelocation(c1,d),0). holds(with(c1,user),lasttime).
        holds(with(c2,user),lasttime).
    """
    _check(goal, Exact(0), Contains("goal"))  # c2 was not in the dining room
    _check(goal + "holds(samelocation(c2,d),0).", Exact(1), Contains("goal"))


def test_prohibition_rules_out_plans_that_open_the_door(asp):
    constraint = asp("Do not open the door.") + "\ndoor(d). window(w).\n"
    _check(constraint + "occurs(open(d),2).", Exact(0), Contains("door(d)"))
    _check(constraint + "occurs(open(w),2).", Exact(1), Contains("door(d)"))


def test_nothing_on_the_table_contradicts_a_book_on_it(asp):
    constraint = asp("There is nothing on the table.") + "\ntable(t).\n"
    _check(constraint + "holds(samelocation(b,t),0).", Exact(0), Contains("table(t)"))
    _check(constraint, Exact(1), Contains("table(t)"))


def test_where_is_the_book_answers_with_its_place(asp):
    program = asp("Where is the book?") + "\nbook(b). table(t). holds(samelocation(b,t),0)."
    _check(program, All(), Contains("answer(t)"))


def test_negative_if_clause_is_defeasible(asp):
    rule = asp("If a can is not on a table, it will fall.") + "\ncan(c). table(t). time(0).\n"
    _check(rule, All(), Contains("holds(falling(c),0)"))
    _check(rule + "holds(on(c,t),0).", All(), Not(Contains("holds(falling(c),0)")))


@pytest.mark.parametrize("sentence", [
    "Bring me the book and give Jim a red bottle.",
    "Go to the kitchen, find the cup, and bring it to me.",
    "Tell me the name of the person at the exit",
])
def test_task_programs_ground_and_solve_with_a_world(asp, sentence):
    program = asp(sentence) + "\nbook(b). jim(j). kitchen(k). cup(c). person(p). exit(e)."
    _check(program, Exact(0), Contains("goal"))  # no plan facts: the goal is unreachable


@pytest.mark.parametrize("sentence", [
    "The can will fall if nothing may fall.",
    "If the can may not fall, the box will fall.",
])
def test_a_norm_under_if_is_refused_with_what_to_say_instead(transformer, sentence):
    with pytest.raises(SemanticError) as caught:
        transformer.drs(sentence)
    assert "takes no 'if'" in str(caught.value) and "'Nothing may fall.'" in caught.value.hint
