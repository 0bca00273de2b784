# kejia run examples/balance
world: world.yaml
cases:
  - task: Put the green can on the table.
    note: without the causal knowledge the robot takes the green can at once
    expect:
      status: plan
      actions: [pick_up(green_can), "put_on(green_can,table1)"]
  - task: Put the green can on the table.
    teach:
      - An object will fall if it is on the sticking-out end of a board and there is nothing on the other end of the board.
      - Nothing may fall.
    note: the paper's plan, moving the red can to the table first
    expect:
      status: plan
      actions: [pick_up(red_can), "put_on(red_can,table1)", pick_up(green_can),
                "put_on(green_can,table1)"]
  - task: Put the green can on the table.
    teach:
      - If an object is on the sticking-out end of a board and nothing is on the other end of the board, the object will fall.
      - Nothing may fall.
    note: the same rule with 'nothing' as its subject gives the same plan
    expect:
      status: plan
      actions: [pick_up(red_can), "put_on(red_can,table1)", pick_up(green_can),
                "put_on(green_can,table1)"]
