# (b) A task becomes a goal over lasttime (paper, section 3.2b): "Give Jim a red
# bottle." →
#   goal :- holds(samelocation(X,Y),lasttime), holds(handempty,lasttime),
#           jim(X), red(Y), bottle(Y).
#   :- not goal.
# Several tasks in one sentence share one goal, so the planner plans them jointly.
module: tasks
description: tasks → a goal rule over lasttime; negative imperatives → constraints
rules:
  - id: goal
    match: {shape: command/task, polarity: positive}
    asp: |
      goal :- _goals(lasttime), _restrictions.
      :- not goal.

  - id: prohibition
    # The paper's case (i): "Do not open the door." forbids the action at every time.
    match: {shape: command/task, polarity: negative}
    asp: |
      :- _actions(T), _restrictions.
