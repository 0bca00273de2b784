# (e) Procedures (issue 12): a task defined by the actions it is done with, in order; the
# heating procedure of an appliance's manual. The task is the verb after 'To' (one the
# lexicon gives a goal: heat → hot(Theme)); its steps are primitive actions of the robot
# on the things named, in the order said; what it achieves is the task's goal:
#   "To heat food, open the door of the microwave, put the food in the microwave, close
#    the door and press the start button." →
#     procedure(heat(X),steps(open(Y),put_in(X,Z),close(Y),push(U)),achieves(hot(X))) :-
#         microwave(Z), door(Y), door_of(Y,Z), start_button(U), food(X).
# The fact is data for the planner's macros (planner/macros.py, taught_macros: a task
# with one method), not a rule of the flat model (README: "Procedures").
module: procedures
description: procedures → the ordered steps of a task, as macro data
rules:
  - id: procedure
    match: {shape: conditional/procedure}
    asp: |
      _procedure :- _restrictions.
