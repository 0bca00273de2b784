# GPSR people (issue 9): taking a person somewhere guides them, following is an action
# of its own (followed), guiding back goes to where the person was met, a question is
# answered to the person named (the phrase after the name says where they are).
cases:
  - sentence: Take Mary from the dining table to the couch.
    asp: |
      goal :- holds(samelocation(X,Y),lasttime), holds(accompanied(X),lasttime), mary(X), dining_table(Z), couch(Y), holds(samelocation(X,Z),0).
      :- not goal.
  - sentence: Meet Alex at the sink and take him to the entrance.
    asp: |
      goal :- holds(samelocation(agent,X),T1), holds(samelocation(X,Y),lasttime), holds(accompanied(X),lasttime), alex(X), sink(Z), holds(samelocation(X,Z),0), entrance(Y).
      :- not goal.
  - sentence: Take the coke to the exit.
    asp: |
      goal :- holds(delivered(X,Y),lasttime), coke(X), exit(Y).
      :- not goal.
  - sentence: Meet Robin at the end table and follow her.
    asp: |
      goal :- holds(samelocation(agent,X),T1), holds(followed(X),lasttime), robin(X), end_table(Y), holds(samelocation(X,Y),0).
      :- not goal.
  - sentence: Follow Jennifer to the kitchen.
    asp: |
      goal :- holds(samelocation(X,Y),lasttime), holds(accompanied(X),lasttime), jennifer(X), kitchen(Y).
      :- not goal.
  - sentence: Meet John at the dishwasher, follow him, and take him back.
    asp: |
      goal :- holds(samelocation(agent,X),T1), holds(followed(X),lasttime), holds(samelocation(X,Y),lasttime), holds(accompanied(X),lasttime), john(X), dishwasher(Y), holds(samelocation(X,Y),0).
      :- not goal.
  - sentence: Answer a question to John at the dining table.
    asp: |
      goal :- holds(answered(question,X),lasttime), john(X), dining_table(Y), holds(samelocation(X,Y),0).
      :- not goal.
  - sentence: Find a person raising their left arm in the kitchen.
    asp: |
      goal :- holds(seen(X),lasttime), person(X), raising_left_arm(X), kitchen(Y), holds(samelocation(X,Y),0).
      :- not goal.
  # the sense is chosen by the theme's kind: 'her' is a person, 'it' a thing
  - sentence: Find Lucy and take her to the kitchen.
    asp: |
      goal :- holds(seen(X),lasttime), holds(samelocation(X,Y),lasttime), holds(accompanied(X),lasttime), lucy(X), kitchen(Y).
      :- not goal.
  - sentence: Take the book and take it to the kitchen.
    asp: |
      goal :- holds(holding(X),T1), holds(delivered(X,Y),lasttime), book(X), kitchen(Y).
      :- not goal.

  - sentence: Locate a girl in the dining room and answer a question
    note: no world says a person's age; a girl is a female person (or one whose gender nobody stated)
    asp: |
      goal :- holds(seen(X),lasttime), holds(answered(question,X),lasttime), female(X), dining_room(Y), holds(samelocation(X,Y),0).
      :- not goal.
  - sentence: Meet Linda and take her
    note: GPSR's incomplete commands ("Linda must be taken from bed to couch"); a person is taken somewhere, so where to is asked, not "a person is no thing"
    error: "'take' needs a place: Where should I take her?"
  - sentence: Could you lead Michael from the exit to the exit
    note: GPSR's erroneous commands ("Destination is …"); the place said twice asks where to
    error: "'lead' needs a place other than where it is: Where should I lead him? The exit is where he is already."
  - sentence: Go to the end table, meet Robin, and follow her to the end table
    note: she is met at the end table (meet's sent role), so following her there goes nowhere
    error: "'follow' needs a place other than where it is: Where should I follow Robin? The end table is where Robin is already."
