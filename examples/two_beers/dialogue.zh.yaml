# kejia run examples/two_beers: the turns of dialogue.yaml said in Chinese: a prohibition
# taught makes a task impossible, naming the sentence; forgetting it; information that
# contradicts earlier information is refused; undo; the two beers. The same plans as in
# English; the replies' texts are not checked here (they are in the user's language).
world: world.yaml
turns:
  - say: 不要打开厨房门。
    expect: {kind: learned}
  - say: 去厨房。
    expect: {kind: infeasible, conflicts: [1]}
  - say: 忘记不要打开厨房门。
    expect: {kind: forgotten}
  - say: 去厨房。
    expect: {kind: plan, actions: [goto(dining_room), open(kitchen_door), goto(kitchen)]}
  - say: 厨房门开着。
    expect: {kind: learned}
  - say: 厨房门没有开着。
    expect: {kind: refused, conflicts: [2]}
  - say: 去厨房。
    expect: {kind: plan, actions: [goto(kitchen)]}
  - say: 撤销。
    expect: {kind: undone}
  - say: 从餐厅拿两罐啤酒。
    expect:
      kind: plan
      actions: [goto(table1), pick_up(beer2), pick_up(beer1), goto(living_room),
                "hand_over(beer1,user)", "hand_over(beer2,user)"]
