# (c) Causal knowledge → rules over holds(F,T).
cases:
  - sentence: A cup will break if it is in the sink.
    asp: |
      holds(broken(X),T) :- holds(in(X,Y),T), cup(X), sink(Y).

  - sentence: If the door is open, the can will fall.
    asp: |
      holds(falling(X),T) :- holds(open(Y),T), door(Y), can(X).

  - sentence: If the door is open then the can will fall.
    asp: |
      holds(falling(X),T) :- holds(open(Y),T), door(Y), can(X).

  - sentence: An object will fall if it is on a board and the board is not on a table.
    note: the second 'board' is the board of the first clause
    asp: |
      holds(falling(X),T) :- holds(on(X,Y),T), board(Y), not on_table(Y,T).
      on_table(X,T) :- holds(on(X,Y),T), table(Y).

  - sentence: A red can will fall if it is on a board.
    asp: |
      holds(falling(X),T) :- holds(on(X,Y),T), red(X), can(X), board(Y).

  - sentence: A bottle will break if it will fall.
    asp: |
      holds(broken(X),T) :- holds(falling(X),T), bottle(X).

  - sentence: The can will fall if the box is on it.
    asp: |
      holds(falling(X),T) :- holds(on(Y,X),T), can(X), box(Y).

  - sentence: If there is nothing on the board, the board will fall.
    asp: |
      holds(falling(X),T) :- board(X), time(T), not something_on(X,T).
      something_on(U,T) :- holds(on(V,U),T).

  - sentence: If an object is on the sticking-out end of a board and nothing is on the other end of the board, the object will fall.
    note: >-
      the paper's rule with 'nothing' as the subject: the other end is there (outside the
      negation), only what is on it is negated; the same ASP as the paper's wording
    asp: |
      holds(falling(X),T) :- holds(on(X,Y),T), board(Z), sticking_out(Y), endof(Y,Z), endof(U,Z), U != Y, not something_on(U,T).
      something_on(X,T) :- holds(on(Y,X),T).

  - sentence: If nothing is on the board, the board will fall.
    asp: |
      holds(falling(X),T) :- board(X), time(T), not something_on(X,T).
      something_on(U,T) :- holds(on(V,U),T).

  - sentence: If the door is open, open the door.
    error: "a task cannot stand under 'if'"

  - sentence: Nothing may fall.
    note: a norm, a rule without 'if' whose conclusion is negated; at every time
    asp: |
      :- holds(falling(X),T).

  - sentence: The red can may not fall.
    asp: |
      :- holds(falling(X),T), red(X), can(X).

  - sentence: No can may fall.
    asp: |
      :- holds(falling(X),T), can(X).

  - sentence: A can may fall.
    error: "'may' is understood in 'may not' and 'nothing may' only"
