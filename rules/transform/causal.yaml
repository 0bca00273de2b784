# (c) Causal knowledge becomes rules over holds(F,T) with negation as failure
# (paper, section 3.2c). "An object will fall if it is on the sticking-out end of
# a board and there is nothing on the other end of the board." →
#   holds(falling(X),T) :- holds(on(X,Y),T), sticking_out(Y), endof(Y,Z), board(Z),
#                          endof(U,Z), U != Y, not something_on(U,T).
#   something_on(U,T) :- holds(on(V,U),T).
# The paper prints `not holds(on(V,U),T)`, which leaves V unsafe (clingo refuses it),
# and lets "the other end" be the same end; 'nothing' therefore compiles to negation
# as failure over an auxiliary predicate, and 'other' to U != Y.
module: causal
description: causal knowledge → rules over holds(F,T) with negation as failure
rules:
  - id: rule
    match: {shape: conditional/rule, polarity: positive, anchored: true}
    asp: |
      _effect(T) :- _conditions(T), _restrictions.

  - id: unanchored
    # "If a can is not on a table, it will fall.": the if-clause names no state that
    # holds at T, so nothing would bind T; it ranges over the planner's time steps.
    match: {shape: conditional/rule, polarity: positive, anchored: false}
    asp: |
      _effect(T) :- _conditions(T), _restrictions, time(T).

  - id: negative
    # "A can will not fall if it is on a table.": the conclusion is a constraint.
    match: {shape: conditional/rule, polarity: negative}
    asp: |
      :- _effect(T), _conditions(T), _restrictions.
