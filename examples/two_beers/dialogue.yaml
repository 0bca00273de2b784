# kejia run examples/two_beers (after scenario.yaml): a prohibition taught as knowledge makes
# a task impossible, naming the sentence; information that contradicts earlier information is
# refused; switching knowledge off.
world: world.yaml
turns:
  - say: Do not open the kitchen door.
    expect: {kind: learned}
  - say: Go to the kitchen.
    expect: {kind: infeasible, conflicts: [1], text: "forbids opening it"}
  - say: Forget that do not open the kitchen door.
    expect: {kind: forgotten}
  - say: Go to the kitchen.
    expect: {kind: plan, actions: [goto(dining_room), open(kitchen_door), goto(kitchen)]}
  - say: The kitchen door is open.
    expect: {kind: learned}
  - say: The kitchen door is not open.
    expect: {kind: refused, conflicts: [2]}
  - say: Go to the kitchen.
    # one goto through the open doors, whatever the distance (the grid of places)
    expect: {kind: plan, actions: [goto(kitchen)]}
  - say: Undo.
    expect: {kind: undone, text: The kitchen door is open.}
  - say: Fetch two beers from the dining room.
    expect: {kind: plan, text: "Plan of 6 steps"}
