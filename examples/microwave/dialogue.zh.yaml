# dialogue.yaml's turns said in Chinese (issue 12 point 4, issue 13): the KeJia paper's
# breakfast, whose demonstration was given in Chinese. Before the robot knows what the
# buttons do, heating the milk is impossible; it reads the oven's manual in Chinese
# (manual.zh.txt: the same knowledge as manual.txt, most of its lines listed for
# review), and plans the paper's course of actions; forgetting what the start button
# does takes the plan away, and saying it gives it back. The replies' words come from
# the reply templates (rules/replies/zh.yaml); mostly their kinds and plans are expected
# here (tests/test_zh_manual.py checks them turn by turn against dialogue.yaml).
world: breakfast.yaml
turns:
  - say: 把牛奶加热，然后拿给我。
    expect: {kind: infeasible, text: 我做不到：我没有任何动作能让牛奶变热。}
  - read: manual.zh.txt
    expect: {kind: learned}
  - say: 把牛奶加热，然后拿给我。
    expect:
      kind: plan
      actions: [goto(counter1), open(microwave_door), pick_up(milk1),
                "put_in(milk1,microwave1)", close(microwave_door), push(start_reheat_button),
                push(pause_cancel_button), open(microwave_door), pick_up(milk1),
                goto(living_room), "hand_over(milk1,user)"]
  - say: 为什么？
    expect: {kind: explanation, text: "(manual.zh.txt:34)"}
  - say: 为什么？
    expect: {kind: explanation, text: "(manual.zh.txt:44)"}
  # bread is food (the world's category): the procedure and rules taught for food apply
  - say: 把面包加热。
    expect:
      kind: plan
      actions: [goto(counter1), open(microwave_door), pick_up(bread1),
                "put_in(bread1,microwave1)", close(microwave_door), push(start_reheat_button),
                wait]
  - say: 忘记如果微波炉的门关着，你按开始键，微波炉就会加热。
    expect: {kind: forgotten}
  - say: 把牛奶加热，然后拿给我。
    expect: {kind: infeasible, text: 我做不到：我没有任何动作能让牛奶变热。}
  # said instead of read: the same rule, and its frame axiom, without a line of the manual
  - say: 如果微波炉的门关着，你按开始键，微波炉就会加热。
    expect: {kind: learned, text: "holds(heating(X),T) :- holds(heating(X),T-1), not ends(heating(X),T)."}
  - say: 如果你按暂停键，微波炉就会停止加热。
    expect: {kind: learned, text: "ends(heating(X),T) :- occurs(push(Y),T)"}
  - say: 把牛奶加热，然后拿给我。
    expect: {kind: plan, text: "push(pause_cancel_button)"}
