# kejia run examples/kettle (after scenario.yaml): a second appliance learned in the
# microwave's way, with nothing added but its words (rules/lexicon/kettle.yaml). Before
# the robot knows what the switch does, boiling water is impossible; it reads the
# kettle's manual (most of whose lines are about other things and are listed for review)
# and plans: the lid opened, the water in, the lid closed, the switch pressed to boil and
# pressed again to stop (the lid may be opened only when the kettle is not boiling), the
# water taken out and brought to the user.
world: world.yaml
turns:
  - say: Boil the water and bring it to me.
    expect: {kind: infeasible, text: "no action of mine makes the water hot"}
  - read: manual.txt
    expect: {kind: learned, text: "manual.txt: learned 6 sentences, 22 lines for review"}
  - say: Boil the water and bring it to me.
    expect:
      kind: plan
      actions: [goto(counter1), open(kettle_lid), pick_up(water1), "put_in(water1,kettle1)",
                close(kettle_lid), push(kettle_switch), push(kettle_switch), open(kettle_lid),
                pick_up(water1), goto(living_room), "hand_over(water1,user)"]
  - say: Why?
    # the switch's function is a row of the manual's table (line 22)
    expect: {kind: explanation, text: "the kettle will boil.  (manual.txt:22)"}
