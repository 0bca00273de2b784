# (b) Tasks → a goal over lasttime plus ":- not goal."; one goal for all the tasks of
# a sentence, so they are planned jointly. Verbs with "time: any" in the lexicon (go,
# find, pick up) need their goal at some time of their own (T, T1, ...).
cases:
  - sentence: Bring me the book.
    asp: |
      goal :- holds(with(X,user),lasttime), book(X).
      :- not goal.

  - sentence: Bring the book to Jim.
    asp: |
      goal :- holds(delivered(X,Y),lasttime), book(X), jim(Y).
      :- not goal.

  - sentence: Fetch the book.
    note: fetch defaults its recipient to the speaker
    asp: |
      goal :- holds(with(X,user),lasttime), book(X).
      :- not goal.

  - sentence: Fetch a can for Jim.
    asp: |
      goal :- holds(with(X,Y),lasttime), can(X), jim(Y).
      :- not goal.

  - sentence: Deliver the cup to Lucy.
    asp: |
      goal :- holds(delivered(X,Y),lasttime), cup(X), lucy(Y).
      :- not goal.

  - sentence: Take the book to the kitchen.
    asp: |
      goal :- holds(delivered(X,Y),lasttime), book(X), kitchen(Y).
      :- not goal.

  - sentence: Take the book.
    asp: |
      goal :- holds(holding(X),T), book(X).
      :- not goal.

  - sentence: Pick up the red can.
    asp: |
      goal :- holds(holding(X),T), red(X), can(X).
      :- not goal.

  - sentence: Put the book on the table.
    asp: |
      goal :- holds(on(X,Y),lasttime), book(X), table(Y).
      :- not goal.

  - sentence: Place the cup in the box.
    asp: |
      goal :- holds(in(X,Y),lasttime), cup(X), box(Y).
      :- not goal.

  - sentence: Put the green can on the table.
    note: the balance-board task
    asp: |
      goal :- holds(on(X,Y),lasttime), green(X), can(X), table(Y).
      :- not goal.

  - sentence: Put down the book.
    asp: |
      goal :- book(X), not holds(holding(X),lasttime).
      :- not goal.

  - sentence: Move the can to the kitchen.
    asp: |
      goal :- holds(delivered(X,Y),lasttime), can(X), kitchen(Y).
      :- not goal.

  - sentence: Go to the kitchen.
    asp: |
      goal :- holds(samelocation(agent,X),T), kitchen(X).
      :- not goal.

  - sentence: Open the door.
    asp: |
      goal :- holds(open(X),lasttime), door(X).
      :- not goal.

  - sentence: Close the kitchen door.
    asp: |
      goal :- holds(closed(X),lasttime), kitchen_door(X).
      :- not goal.

  - sentence: Push the button.
    asp: |
      goal :- holds(pushed(X),lasttime), button(X).
      :- not goal.

  - sentence: Press the button.
    asp: |
      goal :- holds(pushed(X),lasttime), button(X).
      :- not goal.

  - sentence: Find the book.
    asp: |
      goal :- holds(seen(X),lasttime), book(X).
      :- not goal.

  - sentence: Look for Jim in the kitchen.
    note: the phrase 'in the kitchen' is not in the frame, so it says where Jim is now
    asp: |
      goal :- holds(seen(X),lasttime), jim(X), kitchen(Y), holds(samelocation(X,Y),0).
      :- not goal.

  - sentence: Tell me the time.
    asp: |
      goal :- holds(told(user,time),lasttime).
      :- not goal.

  - sentence: Say a joke to Jim.
    asp: |
      goal :- holds(told(X,joke),lasttime), jim(X).
      :- not goal.

  - sentence: Bring me the book and give Jim a red bottle.
    note: related goals planned jointly
    asp: |
      goal :- holds(with(X,user),lasttime), holds(with(Y,Z),lasttime), book(X), jim(Z), bottle(Y), red(Y).
      :- not goal.

  - sentence: Pick up the book and put it on the table.
    note: it is the book (the last thing named as an object), not a place
    asp: |
      goal :- holds(holding(X),T), holds(on(X,Y),lasttime), book(X), table(Y).
      :- not goal.

  - sentence: Go to the kitchen, find the cup, and bring it to me.
    note: the cup is looked for where the robot was sent (in the kitchen, at time 0)
    asp: |
      goal :- holds(samelocation(agent,X),T1), holds(seen(Y),lasttime), holds(delivered(Y,user),lasttime), kitchen(X), cup(Y), holds(samelocation(Y,X),0).
      :- not goal.

  - sentence: Bring me the book and the cup.
    note: coordinated objects, one goal each
    asp: |
      goal :- holds(with(X,user),lasttime), holds(with(Y,user),lasttime), book(X), cup(Y).
      :- not goal.

  - sentence: Find Jim and give him the book.
    asp: |
      goal :- holds(seen(X),lasttime), holds(with(Y,X),lasttime), jim(X), book(Y).
      :- not goal.

  - sentence: Bring three cups to Jim.
    asp: |
      goal :- holds(delivered(X,Y),lasttime), holds(delivered(Z,Y),lasttime), holds(delivered(U,Y),lasttime), cup(X), cup(Z), cup(U), jim(Y), X < Z, Z < U.
      :- not goal.

  - sentence: Fetch 2 beers.
    asp: |
      goal :- holds(with(X,user),lasttime), holds(with(Y,user),lasttime), beer(X), beer(Y), X < Y.
      :- not goal.

  - sentence: Please open the door.
    asp: |
      goal :- holds(open(X),lasttime), door(X).
      :- not goal.

  - sentence: Could you please bring me the book?
    asp: |
      goal :- holds(with(X,user),lasttime), book(X).
      :- not goal.

  - sentence: Put the book on the table in the kitchen.
    note: the phrase after 'on the table' describes the table (the noun phrase just before it)
    asp: |
      goal :- holds(on(X,Y),lasttime), book(X), table(Y), kitchen(Z), holds(samelocation(Y,Z),0).
      :- not goal.

  - sentence: Find Lucy and give Jim the book and tell her the time.
    note: her agrees with Lucy (female in the lexicon), not with Jim
    asp: |
      goal :- holds(seen(X),lasttime), holds(with(Y,Z),lasttime), holds(told(X,time),lasttime), lucy(X), jim(Z), book(Y).
      :- not goal.

  - sentence: Fetch two cans and put them on the table.
    note: them is both cans
    asp: |
      goal :- holds(with(X,user),lasttime), holds(with(Y,user),lasttime), holds(on(X,Z),lasttime), holds(on(Y,Z),lasttime), can(X), can(Y), table(Z), X < Y.
      :- not goal.

  - sentence: Bring me the red can and the can.
    note: a conjunct is not the antecedent of its sibling, so two cans are meant
    asp: |
      goal :- holds(with(X,user),lasttime), holds(with(Y,user),lasttime), can(X), red(X), can(Y).
      :- not goal.

  - sentence: Put the book in the box on the table.
    note: the first phrase is the destination; the second says where the box is
    asp: |
      goal :- holds(in(X,Y),lasttime), book(X), box(Y), table(Z), holds(samelocation(Y,Z),0).
      :- not goal.

  - sentence: Put the red one on the table.
    asp: |
      goal :- holds(on(X,Y),lasttime), red(X), table(Y).
      :- not goal.

  - sentence: Give Jim a beer and bring me a beer.
    note: two indefinites of one sort in a command are two things
    asp: |
      goal :- holds(with(X,Y),lasttime), holds(with(Z,user),lasttime), jim(Y), beer(X), beer(Z), Z != X.
      :- not goal.

  - sentence: Give Jim the can.
    note: a delivery to a person ends with the thing in their hands (the grid of places)
    asp: |
      goal :- holds(with(X,Y),lasttime), jim(Y), can(X).
      :- not goal.

  - sentence: Bring the can to the table.
    note: >
      "to" may name a person, a piece of furniture or a room: delivered/2 of the substrate
      is in the person's hands, on or in the furniture, or left in the room
    asp: |
      goal :- holds(delivered(X,Y),lasttime), can(X), table(Y).
      :- not goal.

  - sentence: Find the cup in the kitchen.
    note: finding is seeing (the robot looks at a place or searches a room first)
    asp: |
      goal :- holds(seen(X),lasttime), cup(X), kitchen(Y), holds(samelocation(X,Y),0).
      :- not goal.

  - sentence: Go to the kitchen, find the cup in the bedroom.
    note: a phrase that says where the thing is wins over where the robot was sent
    asp: |
      goal :- holds(samelocation(agent,X),T1), holds(seen(Y),lasttime), kitchen(X), cup(Y), bedroom(Z), holds(samelocation(Y,Z),0).
      :- not goal.

  - sentence: Put the book on the table and find the cup.
    note: putting something somewhere does not send the robot to look there
    asp: |
      goal :- holds(on(X,Y),lasttime), holds(seen(Z),lasttime), book(X), table(Y), cup(Z).
      :- not goal.

  - sentence: Go to the kitchen, find a person, and tell the time.
    note: a person in the kitchen, whoever it is, told the time
    asp: |
      goal :- holds(samelocation(agent,X),T1), holds(seen(Y),lasttime), holds(told(Y,time),lasttime), kitchen(X), person(Y), holds(samelocation(Y,X),0).
      :- not goal.
