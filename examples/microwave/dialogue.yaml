# kejia run examples/microwave (after scenario.yaml): the KeJia paper's breakfast with the
# microwave oven (issue 12), turn by turn in a fresh knowledge base. Before the robot knows
# what the buttons do, heating the milk is impossible; it reads the oven's manual
# (manual.txt: most of its lines are not about the task, and are listed for review), and
# plans the paper's course of actions, citing the manual's lines when asked why;
# forgetting what the start button does takes the plan away again, and telling it in a
# sentence gives it back.
world: breakfast.yaml
turns:
  - say: Heat the milk and bring it to me.
    expect: {kind: infeasible, text: "no action of mine makes the milk hot"}
  - read: manual.txt
    expect: {kind: learned, text: "manual.txt: learned 6 sentences, 29 lines for review"}
  - say: Heat the milk and bring it to me.
    expect:
      kind: plan
      actions: [goto(counter1), open(microwave_door), pick_up(milk1),
                "put_in(milk1,microwave1)", close(microwave_door), push(start_reheat_button),
                push(pause_cancel_button), open(microwave_door), pick_up(milk1),
                goto(living_room), "hand_over(milk1,user)"]
      # planned through the manual's heating procedure (its heading is line 44): its
      # four steps are steps 2, 4, 5 and 6 of the plan; the goto and the pick-up it
      # leaves out, and the pause before the door may open again, are the planner's
      text: "Planned by the procedure 'To heat food' (manual.txt:44) for heat(milk1): steps 2, 4, 5 and 6."
  - say: Why?
    # the button's function is line 34 of the manual (its table of buttons)
    expect: {kind: explanation, text: "the microwave will heat.  (manual.txt:34)"}
  - say: Why?
    expect: {kind: explanation, text: "(manual.txt:44)\n      the plan follows it for heat(milk1): its steps 2, 4, 5 and 6"}
  # the procedure and the rules are taught for food; bread is food (the world's
  # category). Heating alone: the bread is hot a step after the heating starts, and the
  # robot waits that step (no walk elsewhere to fill it)
  - say: Heat the bread.
    expect:
      kind: plan
      actions: [goto(counter1), open(microwave_door), pick_up(bread1),
                "put_in(bread1,microwave1)", close(microwave_door), push(start_reheat_button),
                wait]
  - say: Forget that if you press the start button when the door of the microwave is closed, the microwave will heat.
    expect: {kind: forgotten}
  - say: Heat the milk and bring it to me.
    expect: {kind: infeasible}
  # said instead of read: the same rule, and its frame axiom, without a line of the manual
  - say: If you press the start button when the door of the microwave is closed, the microwave will heat.
    expect: {kind: learned, text: "holds(heating(X),T) :- holds(heating(X),T-1), not ends(heating(X),T)."}
  - say: If you press the pause button, the microwave will stop heating.
    expect: {kind: learned, text: "ends(heating(X),T) :- occurs(push(Y),T)"}
  - say: Heat the milk and bring it to me.
    expect: {kind: plan, text: "push(pause_cancel_button)"}
