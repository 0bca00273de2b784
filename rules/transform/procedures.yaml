# (e) Procedures (issue 12): a task defined by the actions it is done with, in order; the
# heating procedure of an appliance's manual. The task is the verb after 'To' (one the
# lexicon gives a goal: heat → hot(Theme)); each step is a primitive action of the robot
# on the things named, with its number:
#   "To heat food, open the door of the microwave, put the food in the microwave, close
#    the door and press the start button." →
#     procedure_step(heat(X),1,open(Y)) :- food(X), door_of(Y,Z), microwave(Z), …
#     procedure_step(heat(X),2,put_in(X,Z)) :- …
# These facts are data for the hierarchical planner, not rules of the flat model:
# planner/macros.py reads them back as a method of the task (README: "Procedures").
module: procedures
description: procedures → the ordered steps of a task, as macro data
rules:
  - id: procedure
    match: {shape: conditional/procedure}
    asp: |
      _steps :- _restrictions.
