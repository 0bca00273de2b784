# (a) Information about the environment → facts and rules at time 0.
cases:
  - sentence: Jim is in the living room.
    asp: |
      holds(samelocation(X,Y),0) :- jim(X), living_room(Y).

  - sentence: The bottle is red.
    note: a static attribute, no time argument
    asp: |
      red(X) :- bottle(X).

  - sentence: The can is small.
    asp: |
      small(X) :- can(X).

  - sentence: The big box is heavy.
    note: the adjective 'big' is interpreted as the attribute large
    asp: |
      heavy(X) :- large(X), box(X).

  - sentence: The door is open.
    note: open is a fluent (actions change it)
    asp: |
      holds(open(X),0) :- door(X).

  - sentence: The kitchen door is closed.
    asp: |
      holds(closed(X),0) :- kitchen_door(X).

  - sentence: Jim is a person.
    asp: |
      person(X) :- jim(X).

  - sentence: The red can is on the sticking-out end of the board.
    asp: |
      holds(samelocation(X,Y),0) :- red(X), can(X), sticking_out(Y), endof(Y,Z), board(Z).

  - sentence: The green can is on the other end of the board.
    error: "'other end': no end was named before it"

  - sentence: The cup is next to the book.
    asp: |
      holds(samelocation(X,Y),0) :- cup(X), book(Y).

  - sentence: There is a red can on the table.
    note: the indefinite introduces a new individual, a Skolem constant named after its description
    asp: |
      can(red_can_1).
      red(red_can_1).
      holds(samelocation(red_can_1,X),0) :- table(X).

  - sentence: There are two cans on the table.
    asp: |
      can(can_1).
      can(can_2).
      holds(samelocation(can_1,X),0) :- table(X).
      holds(samelocation(can_2,X),0) :- table(X).

  - sentence: The book is on the table. The cup is in the kitchen.
    note: two sentences in one text
    asp: |
      holds(samelocation(X,Y),0) :- book(X), table(Y).
      holds(samelocation(X,Y),0) :- cup(X), kitchen(Y).

  - sentence: The open door is red.
    note: a description of the subject (open) is read at time 0, the claim (red) is the rule's head
    asp: |
      red(X) :- door(X), holds(open(X),0).

  - sentence: Tom is at the fridge.
    asp: |
      holds(samelocation(X,Y),0) :- tom(X), fridge(Y).

  - sentence: There is Jim in the kitchen.
    note: a name is no new individual, so this is information about Jim
    asp: |
      holds(samelocation(X,Y),0) :- jim(X), kitchen(Y).
