# Questions → answer/1 over the state at time 0.
cases:
  - sentence: Where is the book?
    asp: |
      answer(Y) :- holds(samelocation(X,Y),0), book(X).

  - sentence: What is on the table?
    asp: |
      answer(X) :- holds(samelocation(X,Y),0), table(Y).

  - sentence: Who is in the kitchen?
    asp: |
      answer(X) :- holds(samelocation(X,Y),0), person(X), kitchen(Y).

  - sentence: Is the door open?
    asp: |
      answer(yes) :- holds(open(X),0), door(X).

  - sentence: Is the book on the table?
    asp: |
      answer(yes) :- holds(samelocation(X,Y),0), book(X), table(Y).

  - sentence: Is the door not open?
    error: "no transformation rule handles a negative question/yesno sentence"

  - sentence: Is anything on the table?
    asp: |
      answer(yes) :- holds(samelocation(X,Y),0), table(Y).
