# kejia run examples/gpsr_arena
# Deliveries, looking and speaking on the grid of places: the robot goes to the piece of
# furniture a thing is on, hands a delivery over to the person, looks before it tells.
world: world.yaml
cases:
  - task: Bring me the potato chips.
    note: the chips are on the bookcase, across the room from me; they end in my hands
    expect:
      status: plan
      actions: [goto(bookcase), pick_up(potato_chips), goto(living_room),
                "hand_over(potato_chips,user)"]
  - task: Give the coke to Alex at the desk.
    note: into Alex's hands, at the desk, not onto a table beside him
    expect:
      status: plan
      actions: [goto(counter), pick_up(coke), goto(desk), "hand_over(coke,alex)"]
  - task: Bring the coke to the bookcase.
    note: a delivery to a piece of furniture ends with the thing on it
    expect:
      status: plan
      actions: [goto(counter), pick_up(coke), goto(bookcase), "put_on(coke,bookcase)"]
  - task: Tell me how many sausages there are on the cupboard.
    note: look at the cupboard first, then tell me where I am
    expect:
      status: plan
      actions: [goto(cupboard), look(cupboard), goto(living_room),
                "tell(user,how_many(sausages,on,cupboard))"]
  - task: Tell me the name of the person in the bedroom.
    note: go to the bedroom and look there before telling
    expect:
      status: plan
      actions: [goto(bedroom), look(bedroom), goto(living_room), "tell(user,name(someone_1))"]
  - task: Find the sponge in the bedroom.
    note: finding is seeing it (seen(sponge) in the final state)
    expect:
      status: plan
      length: 2
      actions_include: [goto(bedroom)]
  - task: Tell the time to the person at the exit.
    note: speaking to someone at a beacon means going there
    expect:
      status: plan
      actions: [goto(exit), "tell(someone_1,time)"]
