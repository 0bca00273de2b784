# Issue 9, objects: superlatives ranked over the phrase's own description by the world's
# measures (measure(O,weight,N) …), pouring into a thing, relations decided by positions,
# categories as any member. `kejia test tests/golden/gpsr_objects.yaml`.
cases:
  - sentence: Tell me what's the heaviest fruit on the bookcase
    note: compared with the fruit on the bookcase only, not the snacks beside them
    asp: |
      goal :- holds(told(user,X),lasttime), fruit(X), object(X), bookcase(Y), holds(samelocation(X,Y),0), not outranked_heaviest_fruit_on_bookcase(X).
      :- not goal.
      outranked_heaviest_fruit_on_bookcase(X) :- measure(X,weight,M__2), fruit(O__2_1), holds(samelocation(O__2_1,Y),0), bookcase(Y), measure(O__2_1,weight,V__2_1), V__2_1 > M__2.

  - sentence: Bring me the lightest object from the end table
    asp: |
      goal :- holds(with(X,user),lasttime), object(X), end_table(Y), holds(samelocation(X,Y),0), not outranked_lightest_thing_from_end_table(X).
      :- not goal.
      outranked_lightest_thing_from_end_table(X) :- measure(X,weight,M__2), holds(samelocation(O__2_1,Y),0), end_table(Y), measure(O__2_1,weight,V__2_1), V__2_1 < M__2.

  - sentence: Tell me which are the three thinnest food on the storage table
    note: three distinct things, each outranked by fewer than three of the food there
    asp: |
      goal :- holds(told(user,X),lasttime), holds(told(user,Y),lasttime), holds(told(user,Z),lasttime), food(X), object(X), food(Y), object(Y), food(Z), object(Z), storage_table(U), holds(samelocation(X,U),0), holds(samelocation(Y,U),0), holds(samelocation(Z,U),0), X < Y, Y < Z, not outranked_thinnest_3_food_on_storage_table(X), not outranked_thinnest_3_food_on_storage_table(Y), not outranked_thinnest_3_food_on_storage_table(Z).
      :- not goal.
      outranked_thinnest_3_food_on_storage_table(X) :- measure(X,width,M__2), food(O__2_1), holds(samelocation(O__2_1,Y),0), storage_table(Y), measure(O__2_1,width,V__2_1), food(O__2_2), holds(samelocation(O__2_2,Y),0), storage_table(Y), measure(O__2_2,width,V__2_2), food(O__2_3), holds(samelocation(O__2_3,Y),0), storage_table(Y), measure(O__2_3,width,V__2_3), V__2_1 < M__2, V__2_2 < M__2, O__2_1 < O__2_2, V__2_3 < M__2, O__2_2 < O__2_3.

  - sentence: Give me the right most object from the side table
    asp: |
      goal :- holds(with(X,user),lasttime), object(X), side_table(Y), holds(samelocation(X,Y),0), not outranked_right_most_thing_from_side_table(X).
      :- not goal.
      outranked_right_most_thing_from_side_table(X) :- measure(X,position,M__2), holds(samelocation(O__2_1,Y),0), side_table(Y), measure(O__2_1,position,V__2_1), V__2_1 > M__2.

  - sentence: Pour the coke into the cup
    note: poured/2 of the substrate's pour action; the cup is a thing, not a place
    asp: |
      goal :- holds(poured(X,Y),lasttime), coke(X), cup(Y).
      :- not goal.

  - sentence: Bring me the object at the left of the pringles from the bookcase
    note: left_of is derived from the world's positions at time 0
    asp: |
      goal :- holds(with(X,user),lasttime), pringles(Y), bookcase(Z), holds(left_of(X,Y),0), holds(samelocation(Y,Z),0).
      :- not goal.

  - sentence: Look for the snacks in the living room
    note: any snack that is in the living room (the dialogue asks no "which one")
    asp: |
      goal :- holds(seen(X),lasttime), snack(X), living_room(Y), holds(samelocation(X,Y),0).
      :- not goal.

  - sentence: Please locate three cleaning stuff in the living room
    asp: |
      goal :- holds(seen(X),lasttime), holds(seen(Y),lasttime), holds(seen(Z),lasttime), cleaning_stuff(X), cleaning_stuff(Y), cleaning_stuff(Z), living_room(U), holds(samelocation(X,U),0), holds(samelocation(Y,U),0), holds(samelocation(Z,U),0), X < Y, Y < Z.
      :- not goal.
