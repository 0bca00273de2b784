# (d) Action descriptions (issue 12): what an action does, what it ends, when it may be
# done, and states that come about over time; the sentences of an appliance's manual.
# An action in an if-clause ("if you press the start button") is occurs(A,T); the state it
# is done in holds before the step, at T-1, as the substrate's preconditions are read:
#   "If you press the start button when the door of the microwave is closed, the
#    microwave will heat." →
#     holds(heating(X),T) :- occurs(push(Y),T), start_button(Y), holds(closed(Z),T-1),
#                            door_of(Z,X), microwave(X).
# A fluent a sentence introduces is inertial unless an action ends it: each rule that
# concludes one brings its frame axiom (the substrate's own fluents have theirs in
# household.lp), so forgetting the sentence takes the axiom with it:
#     holds(heating(X),T) :- holds(heating(X),T-1), not ends(heating(X),T).
module: actions
description: action descriptions → effect, ends and precondition rules over occurs(A,T)
rules:
  - id: effect
    match: {shape: conditional/action, polarity: positive}
    asp: |
      _effect(T) :- _occurs(T), _conditions(T-1), _restrictions.
      _effect(T) :- _effect(T-1), not _ended(T).

  - id: ends
    # "If you press the pause button, the microwave will stop heating.", "Pressing the
    # pause button stops the heating.": the action ends the state where it held.
    match: {shape: conditional/action, polarity: negative}
    asp: |
      _ended(T) :- _occurs(T), _conditions(T-1), _effect(T-1), _restrictions.

  - id: precondition
    # "You can open the door of the microwave only if the microwave is not heating." and
    # "Do not open the microwave while it is heating.": the action is not done at T when
    # the state held before it (the first is read as its contrapositive).
    match: {shape: conditional/precondition}
    asp: |
      :- _occurs(T), _conditions(T-1), _restrictions.

  - id: change
    # "Food in the microwave becomes hot while the microwave is heating.": after a step in
    # which the food was in the heating microwave, it is hot, and stays hot.
    match: {shape: conditional/change, polarity: positive}
    asp: |
      _effect(T) :- _conditions(T-1), _restrictions, time(T).
      _effect(T) :- _effect(T-1), not _ended(T).
