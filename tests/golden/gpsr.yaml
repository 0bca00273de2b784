# The command forms of RoboCup@home GPSR Category I (../shared/gpsr), with the arena
# vocabulary of rules/lexicon/gpsr.yaml. Places named in a command say where things
# and people are now (time 0).
cases:
  - sentence: Bring me the sprite from the side table
    asp: |
      goal :- holds(with(X,user),lasttime), sprite(X), side_table(Y), holds(samelocation(X,Y),0).
      :- not goal.

  - sentence: Give to Skyler at the dining table the crackers from the side table
    asp: |
      goal :- holds(delivered(X,Y),lasttime), skyler(Y), dining_table(Z), crackers(X), side_table(U), holds(samelocation(Y,Z),0), holds(samelocation(X,U),0).
      :- not goal.

  - sentence: Pick up the noodles from the cupboard and put it on the dining table
    asp: |
      goal :- holds(holding(X),T), holds(on(X,Y),lasttime), noodles(X), cupboard(Z), holds(samelocation(X,Z),0), dining_table(Y).
      :- not goal.

  - sentence: Navigate to the cupboard, locate the pringles, and deliver it to me
    asp: |
      goal :- holds(samelocation(agent,X),T1), holds(seen(Y),lasttime), holds(delivered(Y,user),lasttime), cupboard(X), pringles(Y), holds(samelocation(Y,X),0).
      :- not goal.

  - sentence: Tell me the name of the person at the exit
    asp: |
      goal :- holds(told(user,name(X)),lasttime), person(X), exit(Y), holds(samelocation(X,Y),0).
      :- not goal.

  - sentence: Tell me how many crackers there are on the counter
    asp: |
      goal :- holds(told(user,how_many(crackers,on,X)),lasttime), counter(X).
      :- not goal.

  - sentence: Find the grape juice in the kitchen
    asp: |
      goal :- holds(seen(X),lasttime), grape_juice(X), kitchen(Y), holds(samelocation(X,Y),0).
      :- not goal.

  - sentence: Look for a person in the bedroom and say the time
    note: told to the one found before (the lexicon default [previous, me])
    asp: |
      goal :- holds(seen(X),lasttime), holds(told(X,time),lasttime), person(X), bedroom(Y), holds(samelocation(X,Y),0).
      :- not goal.

  - sentence: Locate a person in the kitchen and tell your team's country
    asp: |
      goal :- holds(seen(X),lasttime), holds(told(X,country(team)),lasttime), person(X), kitchen(Y), holds(samelocation(X,Y),0).
      :- not goal.

  - sentence: Navigate to the corridor, locate Robin, and answer a question
    note: the question is asked by the person; it is a term, not a thing in the world
    asp: |
      goal :- holds(samelocation(agent,X),T1), holds(seen(Y),lasttime), holds(answered(question,Y),lasttime), corridor(X), robin(Y), holds(samelocation(Y,X),0).
      :- not goal.

  - sentence: Grasp the cereal from the dining table and deliver it to Mary at the bed
    asp: |
      goal :- holds(holding(X),T1), holds(delivered(X,Y),lasttime), cereal(X), dining_table(Z), holds(samelocation(X,Z),0), mary(Y), bed(U), holds(samelocation(Y,U),0).
      :- not goal.

  - sentence: Say what day is tomorrow
    asp: |
      goal :- holds(told(user,day(tomorrow)),lasttime).
      :- not goal.

  - sentence: Tell the day of the week
    asp: |
      goal :- holds(told(user,day(week)),lasttime).
      :- not goal.

  - sentence: Tell something about yourself
    asp: |
      goal :- holds(told(user,about(agent)),lasttime).
      :- not goal.

  - sentence: Get the chocolate drink and put it on the end table
    asp: |
      goal :- holds(holding(X),T), chocolate_drink(X), holds(on(X,Y),lasttime), end_table(Y).
      :- not goal.

  - sentence: Robot please bring me the coke
    asp: |
      goal :- holds(with(X,user),lasttime), coke(X).
      :- not goal.

  - sentence: Find the drinks in the corridor
    note: a category, in the plural
    asp: |
      goal :- holds(seen(X),lasttime), drink(X), corridor(Y), holds(samelocation(X,Y),0).
      :- not goal.

  - sentence: Take the fruits from the side table and bring it to Francis which is in the bedroom
    note: a relative clause says where Francis is now
    asp: |
      goal :- holds(holding(X),T1), holds(delivered(X,Y),lasttime), fruit(X), side_table(Z), holds(samelocation(X,Z),0), francis(Y), bedroom(U), holds(samelocation(Y,U),0).
      :- not goal.

  - sentence: Carry the coke to the kitchen
    asp: |
      goal :- holds(delivered(X,Y),lasttime), coke(X), kitchen(Y).
      :- not goal.

  - sentence: Reach the kitchen and speak the time
    asp: |
      goal :- holds(samelocation(agent,X),T), kitchen(X), holds(told(user,time),lasttime).
      :- not goal.

  - sentence: Guide Mary to the kitchen
    asp: |
      goal :- holds(samelocation(X,Y),lasttime), holds(accompanied(X),lasttime), mary(X), kitchen(Y).
      :- not goal.

  - sentence: Follow Skyler from the bed to the kitchen
    note: the phrase 'from the bed' says where Skyler is now
    asp: |
      goal :- holds(samelocation(X,Y),lasttime), holds(accompanied(X),lasttime), skyler(X), bed(Z), holds(samelocation(X,Z),0), kitchen(Y).
      :- not goal.

  - sentence: Get into the dining room and find the waving
    error: "'the waving' is a gesture, but 'find' needs a thing or a person as its theme"

  - sentence: Look for a person and say your name
    note: your name is the robot's name
    asp: |
      goal :- holds(seen(X),lasttime), holds(told(X,name(agent)),lasttime), person(X).
      :- not goal.

  - sentence: Navigate to the living room, find coke and say what time is it
    note: told to the coke, which planning refuses as a mismatch (a GPSR incongruent command)
    asp: |
      goal :- holds(samelocation(agent,X),T1), holds(seen(Y),lasttime), holds(told(Y,time),lasttime), living_room(X), coke(Y), holds(samelocation(Y,X),0).
      :- not goal.

  - sentence: Look for a orange in the living room and follow her to the corridor
    error: "'her' needs a person, but 'a orange' is a thing"

  - sentence: Get the orange from the counter and carry it
    error: "'carry' needs a place or someone to take it to: Where should I carry it, or to whom?"

  - sentence: Get the orange from the counter and deliver it
    note: GPSR's incomplete commands; deliver says nothing of whom to
    error: "'deliver' needs a place or someone to take it to: Where should I deliver it, or to whom?"

  - sentence: Get the orange from the counter and take it
    note: taking it again would add nothing to getting it, so where to was left out
    error: "'take' needs a place or someone to take it to: Where should I take it, or to whom?"

  - sentence: Take the orange from the counter and bring it
    note: GPSR's incomplete commands ("bring it", meta "Deliver to {name} in the {room}"); bring names no one, so ask
    error: "'bring' needs a place or someone to take it to: Where should I bring it, or to whom?"

  - sentence: Go to the corridor and find the pointing to the left
    note: GPSR's incongruent commands; a gesture names no one to find
    error: "'pointing to the left' says how someone is, not who: a task needs a person or a thing there; say 'the person pointing to the left'"
