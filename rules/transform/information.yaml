# (a) Sentences that give information about the environment become facts and
# rules at time 0 (paper, section 3.2a): "The book is on the table." →
#   holds(samelocation(X,Y),0) :- book(X), table(Y).
# A locative reads as samelocation: where the robot should look for the thing.
module: information
description: information about the environment → facts and rules at time 0
rules:
  - id: state
    match: {shape: assertion/state, polarity: positive}
    prepositions: locative
    asp: |
      _fact(0) :- _restrictions.

  - id: existence
    # "There is a red can on the table.": the indefinite introduces a new
    # individual, named after its sort (a Skolem constant).
    match: {shape: assertion/existence, polarity: positive}
    prepositions: locative
    skolem: true
    asp: |
      _describe(new).
      _fact(0) :- _restrictions.

  - id: negative
    # The paper's case (ii): a 'not' on the main verb is handled like a negative
    # imperative, as a constraint: the state must not hold at time 0. Places read as
    # in positive information, so "Jim is in the kitchen." and "Jim is not in the
    # kitchen." contradict each other.
    match: {shape: [assertion/state, assertion/existence], polarity: negative}
    prepositions: locative
    asp: |
      :- _fact(0), _restrictions.
