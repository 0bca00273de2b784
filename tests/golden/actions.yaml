# (d) Action descriptions (issue 12, rules/transform/actions.yaml): the sentences of the
# microwave's manual. An action in an if-clause is occurs(A,T); the state it is done in
# holds at T-1. A fluent a rule concludes is inertial unless an action ends it: its frame
# axiom comes with the rule.
cases:
  # --- effects of actions under conditions ------------------------------------------
  - sentence: If you press the start button when the door of the microwave is closed, the microwave will heat.
    asp: |
      holds(heating(X),T) :- occurs(push(Y),T), holds(closed(Z),T-1), start_button(Y), microwave(X), door(Z), door_of(Z,X).
      holds(heating(X),T) :- holds(heating(X),T-1), not ends(heating(X),T).

  - sentence: If you press the start button, the microwave will heat.
    asp: |
      holds(heating(X),T) :- occurs(push(Y),T), start_button(Y), microwave(X).
      holds(heating(X),T) :- holds(heating(X),T-1), not ends(heating(X),T).

  - sentence: The microwave will heat if you push the start button and the door is closed.
    note: the if-clause after the main clause, 'and' for 'when'; push and press are one action
    asp: |
      holds(heating(X),T) :- occurs(push(Y),T), holds(closed(Z),T-1), start_button(Y), microwave(X), door(Z).
      holds(heating(X),T) :- holds(heating(X),T-1), not ends(heating(X),T).

  - sentence: The microwave will heat if you press the start button when the door is closed.
    asp: |
      holds(heating(X),T) :- occurs(push(Y),T), holds(closed(Z),T-1), microwave(X), start_button(Y), door(Z).
      holds(heating(X),T) :- holds(heating(X),T-1), not ends(heating(X),T).

  - sentence: You press the start button.
    error: "what you do is said in an if-clause"

  - sentence: If you heat the milk, the microwave will heat.
    note: heating the milk is a task (a goal), not an action an if-clause can name
    error: "'heat' names no action the robot can do"

  # --- actions that end a state --------------------------------------------------------
  - sentence: Pressing the pause button stops the heating.
    note: whatever is heating stops; the gerund names the action
    asp: |
      ends(heating(X),T) :- occurs(push(Y),T), holds(heating(X),T-1), pause_button(Y).

  - sentence: If you press the pause button, the microwave will stop heating.
    asp: |
      ends(heating(X),T) :- occurs(push(Y),T), holds(heating(X),T-1), microwave(X), pause_button(Y).

  - sentence: If you open the door of the microwave, the microwave will stop heating.
    note: a manual's other way to stop it; any action can end a state
    asp: |
      ends(heating(X),T) :- occurs(open(Y),T), holds(heating(X),T-1), microwave(X), door(Y), door_of(Y,X).

  - sentence: If you press the pause button, the microwave will not heat.
    note: >-
      'will not heat' after the action: it ends the heating where there was any (the frame
      axiom keeps it off where there was none), as 'will stop heating'
    asp: |
      ends(heating(X),T) :- occurs(push(Y),T), holds(heating(X),T-1), microwave(X), pause_button(Y).

  - sentence: The microwave will stop heating.
    error: "what stops a state is an action"

  # the other wordings of a manual: 'when' before or after, 'stops/starts heating',
  # 'Press … to start/stop heating' (the heating of what the button is a control of)
  - sentence: The microwave stops heating when you press the pause button.
    asp: |
      ends(heating(X),T) :- occurs(push(Y),T), holds(heating(X),T-1), microwave(X), pause_button(Y).

  - sentence: When you press the pause button, the microwave will stop heating.
    asp: |
      ends(heating(X),T) :- occurs(push(Y),T), holds(heating(X),T-1), microwave(X), pause_button(Y).

  - sentence: The microwave starts heating when you press the start button.
    asp: |
      holds(heating(X),T) :- occurs(push(Y),T), microwave(X), start_button(Y).
      holds(heating(X),T) :- holds(heating(X),T-1), not ends(heating(X),T).

  - sentence: When you press the start button when the door is closed, the microwave will heat.
    asp: |
      holds(heating(X),T) :- occurs(push(Y),T), holds(closed(Z),T-1), microwave(X), start_button(Y), door(Z).
      holds(heating(X),T) :- holds(heating(X),T-1), not ends(heating(X),T).

  - sentence: Press the start button to start heating.
    note: what heats is the appliance the button is a control of (start button, of control_of)
    asp: |
      holds(heating(X),T) :- occurs(push(Y),T), control_of(Y,X), start_button(Y).
      holds(heating(X),T) :- holds(heating(X),T-1), not ends(heating(X),T).

  - sentence: Pressing the start button starts the heating.
    note: as 'Press the start button to start heating.'
    asp: |
      holds(heating(X),T) :- occurs(push(Y),T), control_of(Y,X), start_button(Y).
      holds(heating(X),T) :- holds(heating(X),T-1), not ends(heating(X),T).

  - sentence: Pressing the button starts the heating.
    error: "'… starts the heating': what starts heating is not said"

  - sentence: Press the start button starts the heating.
    error: "'press … starts': say the action as '-ing'"

  - sentence: Press the pause button to stop heating.
    note: whatever is heating stops, as 'Pressing the pause button stops the heating.'
    asp: |
      ends(heating(X),T) :- occurs(push(Y),T), holds(heating(X),T-1), pause_button(Y).

  - sentence: The microwave starts heating.
    error: "what starts a state is an action"

  - sentence: The microwave stops heating if the door is open.
    error: "what stops a state is an action"

  - sentence: The microwave starts pushing when you press the start button.
    error: "'pushing' is no state the lexicon knows that starts"

  - sentence: Press the button to start heating.
    note: a plain button is a control of nothing the lexicon says
    error: "'to start heating': what starts heating is not said"

  - sentence: Press the start button and open the door to stop heating.
    error: "'… to start/stop …' says what one action is for"

  - sentence: Do not press the start button to start heating.
    error: "'Do not … to …': say what the action does instead"

  - sentence: The microwave will stop heating if the door is open.
    note: a state does not end of itself; only an action in the if-clause ends it
    error: "what stops a state is an action"

  - sentence: Press the pause button stops the heating.
    error: "'press … stops': say the action as '-ing'"

  - sentence: Pressing the pause button stops the pushing.
    error: "'pushing' is no state the lexicon knows that stops"

  # --- preconditions -------------------------------------------------------------------
  - sentence: You can open the door of the microwave only if the microwave is not heating.
    note: read as its contrapositive, the action is forbidden when the microwave heats
    asp: |
      :- occurs(open(X),T), holds(heating(Y),T-1), microwave(Y), door(X), door_of(X,Y).

  - sentence: You can open the door of the microwave only if the microwave is heating.
    note: the other way round, 'not' added
    asp: |
      :- occurs(open(X),T), not holds(heating(Y),T-1), microwave(Y), door(X), door_of(X,Y).

  - sentence: Do not open the microwave while it is heating.
    note: the prohibition form; 'it' is the microwave
    asp: |
      :- occurs(open(X),T), holds(heating(X),T-1), microwave(X).

  - sentence: Do not open the door.
    note: without 'while' still the prohibition at every time (tasks/prohibition)
    asp: |
      :- occurs(open(X),T), door(X).

  - sentence: Open the door while the microwave is heating.
    error: "'while' is understood after 'Do not …' only"

  - sentence: Do not open the microwave while it is heating and close the door.
    error: "'… while …' forbids one action alone"

  - sentence: You can open the door of the microwave only if the microwave is not heating and the door is not locked.
    note: >-
      'only if A and B': the action is forbidden when A fails and when B fails, one
      constraint each; 'the door' is the door of the microwave named before
    asp: |
      :- occurs(open(X),T), holds(heating(Y),T-1), microwave(Y), door(X), door_of(X,Y).
      :- occurs(open(X),T), holds(locked(X),T-1), microwave(Y), door(X), door_of(X,Y).

  - sentence: You can open the door only if the microwave is not heating and the door is closed.
    note: a constraint names only the things of its own state (no microwave in the second)
    asp: |
      :- occurs(open(X),T), holds(heating(Y),T-1), door(X), microwave(Y).
      :- occurs(open(X),T), door(X), not holds(closed(X),T-1).

  - sentence: You can open the door only if you press the start button and the door is closed.
    error: "after 'only if' say one state"

  - sentence: You can open the door of the microwave only if the microwave is not heating or the door is not locked.
    note: no 'or' in the LSNL; a manual's 'or' is said as two sentences
    error: "unknown word 'or'"

  # --- make + adjective: a task whose goal is that state ----------------------------------
  - sentence: Make the milk hot.
    note: the task of the verb whose goal is hot(Theme) (heat), so what is taught for heating applies
    asp: |
      goal :- holds(hot(X),lasttime), milk(X).
      :- not goal.

  - sentence: Make the milk hot and bring it to me.
    asp: |
      goal :- holds(hot(X),lasttime), holds(delivered(X,user),lasttime), milk(X).
      :- not goal.

  - sentence: Make the door closed.
    asp: |
      goal :- holds(closed(X),lasttime), door(X).
      :- not goal.

  - sentence: Make the milk red.
    error: "'red' is no state a task can bring about"

  - sentence: Make the milk locked.
    note: no verb of the lexicon has the goal locked(Theme)
    error: "no task I know makes a thing locked"

  - sentence: Make the hot milk.
    error: "'make …' needs the state after the thing"

  - sentence: Make the milk hot on the table.
    error: "'make' takes one thing and the state it is to be in"

  # --- states that come about over time ------------------------------------------------
  - sentence: Food in the microwave becomes hot while the microwave is heating.
    note: after a step in which the food was in the heating microwave it is hot, and stays so
    asp: |
      holds(hot(X),T) :- holds(in(X,Y),T-1), holds(heating(Y),T-1), food(X), microwave(Y), time(T).
      holds(hot(X),T) :- holds(hot(X),T-1), not ends(hot(X),T).

  - sentence: Milk in the microwave becomes hot while the microwave is heating.
    asp: |
      holds(hot(X),T) :- holds(in(X,Y),T-1), holds(heating(Y),T-1), milk(X), microwave(Y), time(T).
      holds(hot(X),T) :- holds(hot(X),T-1), not ends(hot(X),T).

  - sentence: Food in the microwave becomes red while the microwave is heating.
    error: "'red' is no state a thing can come to be in"

  # --- procedures (rules/transform/procedures.yaml) -----------------------------------
  # a task ("heat": its goal hot(Theme)) defined by its steps in order, each a primitive
  # action on the things named; data for the planner's macros, not a rule of the flat model
  - sentence: To heat food, open the door of the microwave, put the food in the microwave, close the door and press the start button.
    note: the food is the food of the heading, the door the door of the microwave named before
    asp: |
      procedure(heat(X),steps(open(Y),put_in(X,Z),close(Y),push(U)),achieves(hot(X))) :- microwave(Z), door(Y), door_of(Y,Z), start_button(U), food(X).

  - sentence: To heat the milk, open the door of the microwave and press the start button.
    asp: |
      procedure(heat(X),steps(open(Y),push(U)),achieves(hot(X))) :- microwave(Z), door(Y), door_of(Y,Z), start_button(U), milk(X).

  # near misses: a step that is no action, a step the lexicon does not know, a procedure
  # for what is an action already, a step that forbids, a heading without 'To'
  - sentence: To heat food, open the door of the microwave, find the food and press the start button.
    error: "step 2 of the procedure, 'find', is no action the robot knows"

  - sentence: To heat food, open the door of the microwave and heat the food.
    error: "step 2 of the procedure, 'heat', is no action the robot knows"

  - sentence: To heat food, open the door of the microwave, dance and press the start button.
    error: "unknown word 'dance'"

  - sentence: To open the door, press the start button.
    error: "'open' is an action the robot already does"

  - sentence: To heat food, do not open the door of the microwave.
    error: "step 1 of the procedure forbids or waits"

  - sentence: To heat food.
    error: "a procedure ('To heat food, …') gives its steps after a comma"

  - sentence: In heat food, press the start button.
    error: "a procedure begins with 'To'"
