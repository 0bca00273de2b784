# GPSR Category II and III forms (../shared/gpsr): meeting, guiding and following,
# people by gesture, pose and gender, counting people, superlatives, contractions, pour.
cases:
  - sentence: Meet Alex at the sink and take him to the entrance
    asp: |
      goal :- holds(samelocation(agent,X),T1), holds(samelocation(X,Y),lasttime), holds(accompanied(X),lasttime), alex(X), sink(Z), holds(samelocation(X,Z),0), entrance(Y).
      :- not goal.
  - sentence: Go to the exit, meet Francis, and follow him
    asp: |
      goal :- holds(samelocation(agent,X),T1), holds(samelocation(agent,Y),T2), holds(followed(Y),lasttime), exit(X), francis(Y), holds(samelocation(Y,X),0).
      :- not goal.

  - sentence: Meet Robin at the bookcase, follow him, and guide him back
    asp: |
      goal :- holds(samelocation(agent,X),T1), holds(followed(X),lasttime), holds(samelocation(X,Y),lasttime), holds(accompanied(X),lasttime), robin(X), bookcase(Y), holds(samelocation(X,Y),0).
      :- not goal.

  - sentence: Escort Alex to the exit, you can find her at the desk
    asp: |
      goal :- holds(samelocation(X,Y),lasttime), holds(accompanied(X),lasttime), alex(X), exit(Y), desk(Z), holds(samelocation(X,Z),0).
      :- not goal.

  - sentence: Lead John to the couch, you will find him at the bed
    asp: |
      goal :- holds(samelocation(X,Y),lasttime), holds(accompanied(X),lasttime), john(X), couch(Y), bed(Z), holds(samelocation(X,Z),0).
      :- not goal.

  - sentence: Find a person waving
    asp: |
      goal :- holds(seen(X),lasttime), person(X), waving(X).
      :- not goal.
  - sentence: Find the waving person in the kitchen
    asp: |
      goal :- holds(seen(X),lasttime), person(X), waving(X), kitchen(Y), holds(samelocation(X,Y),0).
      :- not goal.
  - sentence: Locate a person sitting
    asp: |
      goal :- holds(seen(X),lasttime), person(X), sitting(X).
      :- not goal.
  - sentence: Find a woman
    asp: |
      goal :- holds(seen(X),lasttime), female(X).
      :- not goal.
  - sentence: Find a male person
    asp: |
      goal :- holds(seen(X),lasttime), person(X), male(X).
      :- not goal.
  - sentence: Say the time to the person pointing to the right in the kitchen
    asp: |
      goal :- holds(told(X,time),lasttime), person(X), pointing_right(X), kitchen(Y), holds(samelocation(X,Y),0).
      :- not goal.

  - sentence: Tell me how many people in the kitchen are lying down
    asp: |
      goal :- holds(told(user,how_many(lying,in,X)),lasttime), kitchen(X).
      :- not goal.

  - sentence: Tell me how many people in the corridor are women
    asp: |
      goal :- holds(told(user,how_many(female,in,X)),lasttime), corridor(X).
      :- not goal.

  - sentence: Tell me the gender of the person in the living room
    asp: |
      goal :- holds(told(user,gender(X)),lasttime), person(X), living_room(Y), holds(samelocation(X,Y),0).
      :- not goal.

  - sentence: Tell me what's the largest object on the bookcase
    asp: |
      goal :- holds(told(user,X),lasttime), object(X), bookcase(Y), holds(samelocation(X,Y),0), not outranked_biggest_thing_on_bookcase(X).
      :- not goal.
      outranked_biggest_thing_on_bookcase(X) :- measure(X,volume,M__2), holds(samelocation(O__2_1,Y),0), bookcase(Y), measure(O__2_1,volume,V__2_1), V__2_1 > M__2.

  - sentence: Tell me which are the three heaviest objects on the side table
    asp: |
      goal :- holds(told(user,X),lasttime), holds(told(user,Y),lasttime), holds(told(user,Z),lasttime), object(X), object(Y), object(Z), side_table(U), holds(samelocation(X,U),0), holds(samelocation(Y,U),0), holds(samelocation(Z,U),0), X < Y, Y < Z, not outranked_heaviest_3_thing_on_side_table(X), not outranked_heaviest_3_thing_on_side_table(Y), not outranked_heaviest_3_thing_on_side_table(Z).
      :- not goal.
      outranked_heaviest_3_thing_on_side_table(X) :- measure(X,weight,M__2), holds(samelocation(O__2_1,Y),0), side_table(Y), measure(O__2_1,weight,V__2_1), holds(samelocation(O__2_2,Y),0), side_table(Y), measure(O__2_2,weight,V__2_2), holds(samelocation(O__2_3,Y),0), side_table(Y), measure(O__2_3,weight,V__2_3), V__2_1 > M__2, V__2_2 > M__2, O__2_1 < O__2_2, V__2_3 > M__2, O__2_2 < O__2_3.

  - sentence: Bring me the left most object from the dining table
    asp: |
      goal :- holds(with(X,user),lasttime), object(X), dining_table(Y), holds(samelocation(X,Y),0), not outranked_left_most_thing_from_dining_table(X).
      :- not goal.
      outranked_left_most_thing_from_dining_table(X) :- measure(X,position,M__2), holds(samelocation(O__2_1,Y),0), dining_table(Y), measure(O__2_1,position,V__2_1), V__2_1 < M__2.

  - sentence: Pour some cereals into the bowl
    asp: |
      goal :- holds(poured(X,Y),lasttime), cereal(X), bowl(Y).
      :- not goal.

  - sentence: Bring me the object behind the dish from the storage table
    asp: |
      goal :- holds(with(X,user),lasttime), dish(Y), storage_table(Z), holds(behind(X,Y),0), holds(samelocation(Y,Z),0).
      :- not goal.
  - sentence: Follow Alex and guide him back
    error: "'back' to where? No place was said for 'Alex'"

  - sentence: Tell me how many people in the kitchen are red
    error: "'… are red': 'red' is not a sort to count"

  - sentence: Find a waving
    error: "'a waving' is a gesture, but 'find' needs a thing or a person as its theme"

  - sentence: Meet Mary at the desk and escort her
    error: "'escort' needs a place: Where should I escort her?"

  - sentence: Go to the exit, meet Alex, and guide Alex
    error: "'guide' needs a place: Where should I guide Alex?"
