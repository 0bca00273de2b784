# Questions become rules for answer/1 over the state at time 0, read the way
# information sentences are taught (locatives as samelocation).
module: questions
description: questions → answer/1 over the state at time 0
rules:
  - id: where
    match: {shape: question/where, polarity: positive}
    prepositions: locative
    asp: |
      answer(_answer) :- _fact(0), _restrictions.

  - id: what
    match: {shape: question/what, polarity: positive}
    prepositions: locative
    asp: |
      answer(_answer) :- _fact(0), _restrictions.

  - id: yesno
    match: {shape: question/yesno, polarity: positive}
    prepositions: locative
    asp: |
      answer(yes) :- _fact(0), _restrictions.
