# kejia run examples/general_service (after scenario.yaml): asking back and being answered in
# the next turn, an impossible task and why, and knowledge that changes the answer.
world: world.yaml
turns:
  - say: Bring me the can.
    expect: {kind: clarify, text: "can1 (red) or can2 (green)"}
  - say: the green one
    expect: {kind: plan, text: pick_up(can2)}
  - say: Give Jim the fridge.
    expect: {kind: infeasible, text: "only small objects can be picked up, and the fridge is large"}
  - say: Why?
    expect: {kind: explanation, text: "size(fridge1,large)"}
  - say: Where is the red can?
    expect: {kind: answer, text: "The red can is on the counter (counter1)."}
  - say: Is Jim in the kitchen?
    expect: {kind: answer, text: "Not as far as I know."}
  - say: Jim is in the kitchen.
    expect: {kind: learned, text: jim is now at kitchen}
  - say: Is Jim in the kitchen?
    expect: {kind: answer, text: "Yes."}
  - say: Forget that Jim is in the kitchen.
    expect: {kind: forgotten}
  - say: Where is Jim?
    expect: {kind: answer, text: "Jim is in the living room."}
