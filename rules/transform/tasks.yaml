# (b) A task becomes a goal over lasttime (paper, section 3.2b): "Give Jim a red
# bottle." →
#   goal :- holds(with(X,Y),lasttime), jim(Y), bottle(X), red(X).
#   :- not goal.
# (The paper's goal is samelocation(X,Y) and handempty; on the grid of places the
# bottle ends in Jim's hands: the verbs' goals are in rules/lexicon/verbs.yaml.)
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
