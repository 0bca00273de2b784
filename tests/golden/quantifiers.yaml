# every, each, all (issue 10, point 1): a task is one goal over all the things it names,
# information a claim about each; where no reading can be given, a refusal at the words.
# A universal goal is read negated in an auxiliary (transform/universal.py): the goal holds
# when no cup is left out. Plans over small worlds: tests/test_quantifiers.py.
cases:
  # --- tasks: a goal over all of them ------------------------------------------------
  - sentence: Put every cup in the dishwasher.
    asp: |
      goal :- not cup_not_in_dishwasher(lasttime).
      :- not goal.
      cup_not_in_dishwasher(T) :- cup(X), dishwasher(Y), time(T), not holds(in(X,Y),T).

  - sentence: Put every cup on the table.
    note: was some cup (goal :- holds(on(X,Y),lasttime), cup(X), table(Y).)
    asp: |
      goal :- not cup_not_on_table(lasttime).
      :- not goal.
      cup_not_on_table(T) :- cup(X), table(Y), time(T), not holds(on(X,Y),T).

  - sentence: Bring all the cans to the kitchen.
    asp: |
      goal :- not can_not_delivered_kitchen(lasttime).
      :- not goal.
      can_not_delivered_kitchen(T) :- can(X), kitchen(Y), time(T), not holds(delivered(X,Y),T).

  - sentence: Bring me every red can.
    note: me is one person, so the goal is every red can in the user's hands
    asp: |
      goal :- not red_can_not_with_user(lasttime).
      :- not goal.
      red_can_not_with_user(T) :- can(X), red(X), time(T), not holds(with(X,user),T).

  - sentence: Put each thing where it belongs.
    note: over the things a world gives a place (belongs(O,F), a world file's belongs key)
    asp: |
      goal :- not thing_not_delivered(lasttime).
      :- not goal.
      thing_not_delivered(T) :- object(X), belongs(X,Y), time(T), not holds(delivered(X,Y),T).

  - sentence: Put everything back.
    asp: |
      goal :- not thing_not_delivered(lasttime).
      :- not goal.
      thing_not_delivered(T) :- object(X), belongs(X,Y), time(T), not holds(delivered(X,Y),T).

  - sentence: Put the book back.
    note: one thing put back is where it belongs too
    asp: |
      goal :- holds(delivered(X,Y),lasttime), book(X), belongs(X,Y).
      :- not goal.

  - sentence: Put everything on the table.
    note: everything is every thing that may be moved, object/1
    asp: |
      goal :- not thing_not_on_table(lasttime).
      :- not goal.
      thing_not_on_table(T) :- object(X), table(Y), time(T), not holds(on(X,Y),T).

  - sentence: Bring all the cans from the kitchen to the table.
    note: where they are now restricts which cans, in the auxiliary
    asp: |
      goal :- not can_not_delivered_table(lasttime).
      :- not goal.
      can_not_delivered_table(T) :- can(X), kitchen(Y), table(Z), holds(samelocation(X,Y),0), time(T), not holds(delivered(X,Z),T).

  - sentence: Put every cup in the dishwasher and bring me the book.
    note: the other task keeps its own goal literals beside the universal one
    asp: |
      goal :- holds(with(X,user),lasttime), book(X), not cup_not_in_dishwasher(lasttime).
      :- not goal.
      cup_not_in_dishwasher(T) :- cup(X), dishwasher(Y), time(T), not holds(in(X,Y),T).

  - sentence: Find every cup.
    note: seen is read negated; substrate.yaml's seen need (negated, otherwise looking) offers sought(X) for the cups
    asp: |
      goal :- not cup_not_seen(lasttime).
      :- not goal.
      cup_not_seen(T) :- cup(X), time(T), not holds(seen(X),T).

  - sentence: Bring all of the cans to me.
    asp: |
      goal :- not can_not_delivered_user(lasttime).
      :- not goal.
      can_not_delivered_user(T) :- can(X), time(T), not holds(delivered(X,user),T).

  # --- information: a claim about each -----------------------------------------------
  - sentence: Every cup is on the table.
    asp: |
      holds(samelocation(X,Y),0) :- cup(X), table(Y).

  - sentence: All the books are on the shelf.
    asp: |
      holds(samelocation(X,Y),0) :- book(X), shelf(Y).

  - sentence: Every cup is red.
    asp: |
      red(X) :- cup(X).

  - sentence: Every cup may not fall.
    note: a norm about each cup
    asp: |
      :- holds(falling(X),T), cup(X).

  - sentence: Everything is red.
    note: everything is every thing that may be moved, object/1, in information too
    asp: |
      red(X) :- object(X).

  - sentence: Everything may not fall.
    asp: |
      :- holds(falling(X),T), object(X).

  # --- refused: no reading to give ----------------------------------------------------
  - sentence: Put every cup on a table.
    error: "'a table' with 'every cup': one for all of them, or one each?"
  - sentence: Every cup is on a table.
    error: "one for all of them, or one each?"
  - sentence: Every cup is not on the table.
    error: "none of them, or not all of them?"
  - sentence: Is every cup on the table?
    error: "'every' in a question"
  - sentence: Do not open every door.
    error: "none of them, or not all?"
  - sentence: Grasp every cup.
    error: "each one at some time is no goal to plan"
  - sentence: Put the cup on every table.
    error: "only what a task acts on or a sentence is about can be every one"
  - sentence: Put every two cups on the table.
    error: "'every' with a number or 'other' has no reading"
  - sentence: There is every cup on the table.
    error: "'there is every …' has no reading"
  - sentence: If every cup is on the table, the door is open.
    error: "'every' in an if-rule"
  - sentence: Give every person every cup.
    error: "two of 'every' in one sentence"
