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
    match: {shape: conditional/rule, polarity: positive}
    asp: |
      _effect(T) :- _conditions(T), _restrictions.

  - id: negative
    # "A door is not open if it is locked.": the conclusion is a constraint.
    match: {shape: conditional/rule, polarity: negative}
    asp: |
      :- _effect(T), _conditions(T), _restrictions.
