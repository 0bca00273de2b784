# kejia run examples/general_service
world: world.yaml
cases:
  - task: Bring me the can.
    note: underspecified, two cans match
    expect:
      status: clarify
      question: "Which one do you mean by 'the can': can1 (red) or can2 (green)?"
  - task: Bring me the can.
    answer: the red one
    expect:
      status: plan
      actions_include: [pick_up(can1)]
  - task: Give Jim the fridge.
    note: unachievable, and the robot says why
    expect:
      status: infeasible
      reason: "I cannot give Jim the fridge: only small objects can be picked up, and the fridge is large."
  - task: Bring me the blue can.
    expect:
      status: unknown_referent
      reason: there is no blue can here
