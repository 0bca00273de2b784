# kejia run examples/microwave (after scenario.yaml): the KeJia paper's breakfast with the
# microwave oven (issue 12), turn by turn in a fresh knowledge base. Before the robot knows
# what the buttons do, heating the milk is impossible; taught the manual's sentences, it
# plans the paper's course of actions; forgetting what the start button does takes the
# plan away again.
world: breakfast.yaml
turns:
  - say: Heat the milk and bring it to me.
    expect: {kind: infeasible, text: "no action of mine makes hot(X) true"}
  - say: If you press the start button when the door of the microwave is closed, the microwave will heat.
    expect: {kind: learned, text: "holds(heating(X),T) :- holds(heating(X),T-1), not ends(heating(X),T)."}
  - say: Pressing the pause button stops the heating.
    expect: {kind: learned, text: "ends(heating(X),T) :- occurs(push(Y),T)"}
  - say: You can open the door of the microwave only if the microwave is not heating.
    expect: {kind: learned}
  - say: Do not open the microwave while it is heating.
    expect: {kind: learned}
  - say: Food in the microwave becomes hot while the microwave is heating.
    expect: {kind: learned, text: "holds(hot(X),T) :- holds(hot(X),T-1), not ends(hot(X),T)."}
  - say: Heat the milk and bring it to me.
    expect:
      kind: plan
      actions: [goto(counter1), open(microwave_door), pick_up(milk1),
                "put_in(milk1,microwave1)", close(microwave_door), push(start_reheat_button),
                push(pause_cancel_button), open(microwave_door), pick_up(milk1),
                goto(living_room), "hand_over(milk1,user)"]
  - say: Why?
    expect: {kind: explanation}
  # the rule is taught for food; bread is food (the world's category)
  - say: Heat the bread.
    expect: {kind: plan, text: "push(start_reheat_button)"}
  - say: Forget that if you press the start button when the door of the microwave is closed, the microwave will heat.
    expect: {kind: forgotten}
  - say: Heat the milk and bring it to me.
    expect: {kind: infeasible}
