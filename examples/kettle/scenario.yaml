# kejia run examples/kettle: the kettle before anything is taught (dialogue.yaml reads its
# manual afterwards). The switch is a control of the kettle: pressing it is an action of
# the substrate; what it does is not known yet, so boiling water is impossible.
world: world.yaml
cases:
  - task: Push the switch.
    note: the switch is on the kettle on the counter; the robot walks there and presses it
    expect:
      status: plan
      actions: [goto(counter1), push(kettle_switch)]
  - task: Boil the water.
    note: no action is known to make water hot before the manual is read
    expect:
      status: infeasible
      reason: "no action of mine makes the water hot"
