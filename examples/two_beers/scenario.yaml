# kejia run examples/two_beers
world: world.yaml
cases:
  - task: Fetch two beers from the dining room.
    note: related goals, one trip with two hands, six steps (the shortest), into my hands
    expect:
      status: plan
      length: 6
      actions_include: [goto(table1), pick_up(beer1), pick_up(beer2), goto(living_room),
                        "hand_over(beer1,user)", "hand_over(beer2,user)"]
  - task: Go to the kitchen.
    note: the kitchen door starts closed, so the robot opens it on the way
    expect:
      status: plan
      actions: [goto(dining_room), open(kitchen_door), goto(kitchen)]
  - task: Go to the kitchen.
    teach: [Do not open the kitchen door.]
    expect:
      status: infeasible
      reason: "the kitchen door is closed and 'Do not open the kitchen door.' forbids opening it"
