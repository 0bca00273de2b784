# kejia run examples/balance (after scenario.yaml): the paper's teaching session, turn by turn,
# in a fresh knowledge base: the plan before and after teaching, Why, a contradiction refused,
# a restart, and undo.
world: world.yaml
turns:
  - say: Put the green can on the table.
    expect: {kind: plan, actions: [pick_up(green_can), "put_on(green_can,table1)"]}
  - say: An object will fall if it is on the sticking-out end of a board and there is nothing on the other end of the board.
    expect: {kind: learned}
  - say: Nothing may fall.
    expect: {kind: learned}
  - say: Put the green can on the table.
    expect:
      kind: plan
      actions: [pick_up(red_can), "put_on(red_can,table1)", pick_up(green_can),
                "put_on(green_can,table1)"]
  - say: Why?
    expect: {kind: explanation, text: "without it: pick_up(green_can), put_on(green_can,table1)"}
  - say: The green can is on the table.
    expect: {kind: refused, conflicts: [1, 2], text: "holds(on(red_can,end1),0)"}
  - say: Where is the red can?
    expect: {kind: answer, text: "The red can is on end1, the sticking-out end of board1."}
  - restart: true
  - say: Put the green can on the table.
    expect: {kind: plan, text: "Plan of 4 steps"}
  - say: Forget the last sentence.
    expect: {kind: forgotten, text: Nothing may fall.}
  - say: Put the green can on the table.
    expect: {kind: plan, actions: [pick_up(green_can), "put_on(green_can,table1)"]}
