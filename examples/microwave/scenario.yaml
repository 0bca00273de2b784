# kejia run examples/microwave
world: world.yaml
cases:
  - task: Push the button.
    note: the button is on the microwave on the counter; the robot walks there and presses it
    expect:
      status: plan
      actions: [goto(counter1), push(start_button)]
  - task: Put the cup on the counter and push the button.
    expect:
      status: plan
      actions: [goto(table1), pick_up(cup1), goto(counter1), "put_on(cup1,counter1)",
                push(start_button)]
