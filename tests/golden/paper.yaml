# The listings of the paper (KeJia 2011, section 3.2), reproduced by the default
# rules up to variable names and literal order.
cases:
  - sentence: The book is on the table.
    note: (a) information → a rule at time 0; samelocation is the paper's reading of "on"
    asp: |
      holds(samelocation(X,Y),0) :- book(X), table(Y).

  - sentence: Give Jim a red bottle.
    note: (b) a task → a goal over lasttime and the constraint that the goal is reached
    asp: |
      goal :- holds(with(X,Y),lasttime), jim(Y), bottle(X), red(X).
      :- not goal.

  - sentence: An object will fall if it is on the sticking-out end of a board and there is nothing on the other end of the board.
    note: >
      (c) causal knowledge. The paper prints `not holds(on(V,U),T)`, where V is unsafe
      (clingo refuses the rule), and lets "the other end" be the same end. Made safe:
      'nothing' is negation as failure over the auxiliary something_on/2, and 'other'
      adds U != Y.
    asp: |
      holds(falling(X),T) :- holds(on(X,Y),T), sticking_out(Y), endof(Y,Z), board(Z), endof(U,Z), U != Y, not something_on(U,T).
      something_on(U,T) :- holds(on(V,U),T).

  - sentence: the object will fall, if the object is on the sticking-out end of the board and there is nothing on the other end of the board.
    note: the paper's own wording of the same knowledge gives the same rule
    asp: |
      holds(falling(X),T) :- holds(on(X,Y),T), sticking_out(Y), endof(Y,Z), board(Z), endof(U,Z), U != Y, not something_on(U,T).
      something_on(U,T) :- holds(on(V,U),T).

  - sentence: If an object is on the sticking-out end of a board and there is nothing on the other end of the board, then it will fall.
    note: the if-first form
    asp: |
      holds(falling(X),T) :- holds(on(X,Y),T), sticking_out(Y), endof(Y,Z), board(Z), endof(U,Z), U != Y, not something_on(U,T).
      something_on(U,T) :- holds(on(V,U),T).

  - sentence: Do not open the door.
    note: the paper's case (i) of 'not', a negative imperative → a constraint over occurs/2
    asp: |
      :- occurs(open(X),T), door(X).

  - sentence: Fetch two cans from the dining room.
    note: >
      the two-beers case study: two distinct cans (X < Y breaks the symmetry), both
      with the speaker at the end; "from the dining room" says where they are now
    asp: |
      goal :- holds(with(X,user),lasttime), holds(with(Y,user),lasttime), can(X), can(Y), dining_room(Z), holds(samelocation(X,Z),0), holds(samelocation(Y,Z),0), X < Y.
      :- not goal.
