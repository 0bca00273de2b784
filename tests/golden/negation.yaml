# The paper's three cases of 'not' (section 3.1): (i) negative imperatives, (ii) 'not'
# on the main verb or in an if-clause, (iii) 'nothing' / 'not ... anything'.
cases:
  - sentence: Don't go to the kitchen.
    asp: |
      :- occurs(goto(X),T), kitchen(X).

  - sentence: Never pick up the red can.
    asp: |
      :- occurs(pick_up(X),T), red(X), can(X).

  - sentence: Do not give Jim the book.
    asp: |
      :- occurs(hand_over(Y,X),T), jim(X), book(Y).

  - sentence: Do not find the book.
    note: find has no primitive action, so the goal state is forbidden at every time
    asp: |
      :- holds(seen(X),T), book(X).

  - sentence: Bring me the book and do not open the door.
    note: the prohibition is about the door only; the book's rule does not restrict it
    asp: |
      goal :- holds(with(X,user),lasttime), book(X).
      :- not goal.
      :- occurs(open(X),T), door(X).

  - sentence: The door is not open.
    note: (ii) 'not' on the main verb → a constraint on the state at time 0
    asp: |
      :- holds(open(X),0), door(X).

  - sentence: Jim is not in the kitchen.
    note: places read as in "Jim is in the kitchen." so the two contradict each other
    asp: |
      :- holds(samelocation(X,Y),0), jim(X), kitchen(Y).

  - sentence: There is nothing on the table.
    note: (iii)
    asp: |
      :- holds(samelocation(X,Y),0), table(Y).

  - sentence: There is not anything on the table.
    asp: |
      :- holds(samelocation(X,Y),0), table(Y).

  - sentence: There is no can on the table.
    asp: |
      :- holds(samelocation(X,Y),0), can(X), table(Y).

  - sentence: No can is on the table.
    asp: |
      :- holds(samelocation(X,Y),0), can(X), table(Y).

  - sentence: There is anything on the table.
    error: "'anything' needs 'not' before it"

  - sentence: There is not nothing on the table.
    error: "'not' with 'nothing' is a double negation"

  - sentence: No can will fall if it is on a table.
    error: "'no …' or 'nothing' cannot be the subject of what happens"

  - sentence: Nobody will fall if the door is open.
    error: "cannot be the subject of what happens"

  - sentence: A can will not fall if it is on a table.
    asp: |
      :- holds(falling(X),T), holds(on(X,Y),T), can(X), table(Y).

  - sentence: If a can is not on a table, it will fall.
    note: >
      (ii) a negative if-clause is a defeasible condition; the table is local to the
      negation, hence the auxiliary; nothing positive binds T, so T ranges over time/1
    asp: |
      holds(falling(X),T) :- can(X), time(T), not on_table(X,T).
      on_table(X,T) :- holds(on(X,Y),T), table(Y).

  - sentence: If the door is not open, the can will fall.
    asp: |
      holds(falling(X),T) :- can(X), door(Y), time(T), not holds(open(Y),T).

  - sentence: A can will fall if it is on a board and nobody is near it.
    asp: |
      holds(falling(X),T) :- holds(on(X,Y),T), can(X), board(Y), not person_samelocation(X,T).
      person_samelocation(X,T) :- holds(samelocation(Y,X),T), person(Y).
