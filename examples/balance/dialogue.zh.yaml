# kejia run examples/balance: the teaching session of dialogue.yaml, said in Chinese, turn
# by turn, in a fresh knowledge base; it ends with the same plans. The replies' texts are
# not checked here (they are the replies' own, in the user's language): the kinds, the
# plans' actions and the sentences named are.
world: world.yaml
turns:
  - say: 把绿色的罐子放在桌子上。
    expect: {kind: plan, actions: [pick_up(green_can), "put_on(green_can,table1)"]}
  - say: 如果一个物体在木板伸出的一端上，并且木板的另一端上什么都没有，那么它会掉下来。
    expect: {kind: learned}
  - say: 什么都不能掉下来。
    expect: {kind: learned}
  - say: 把绿色的罐子放在桌子上。
    expect:
      kind: plan
      actions: [pick_up(red_can), "put_on(red_can,table1)", pick_up(green_can),
                "put_on(green_can,table1)"]
  - say: 为什么？
    expect: {kind: explanation}
  - say: 绿色的罐子在桌子上。
    expect: {kind: refused, conflicts: [1, 2]}
  - say: 红色的罐子在哪里？
    expect: {kind: answer}
  - restart: true
  - say: 把绿色的罐子放在桌子上。
    expect:
      kind: plan
      actions: [pick_up(red_can), "put_on(red_can,table1)", pick_up(green_can),
                "put_on(green_can,table1)"]
  - say: 忘记上一句。
    expect: {kind: forgotten}
  - say: 把绿色的罐子放在桌子上。
    expect: {kind: plan, actions: [pick_up(green_can), "put_on(green_can,table1)"]}
