# A place before 的 (桌子上的罐子, 在卧室里的弗朗西斯) in a task: the thing and where it is now,
# the English relative clause "… which is on the table" (or "the can on the table").
# In information the English has none ("The can which is on the table is red." is refused),
# nor a relative clause of a verb ("the book I gave you"): the near misses below.
pairs:
  - sentence: 把桌子上的罐子放在架子上。
    english: Put the can which is on the table on the shelf.
    note: the place before 的 says where the can is; the place after the verb where it goes
  - sentence: 拿桌子上的罐子给我。
    english: Bring me the can on the table.
  - sentence: 把桌子上的红色的罐子给吉姆。
    english: Give the red can which is on the table to Jim.
  - sentence: 把水果给在卧室里的弗朗西斯。
    english: Give the fruits to Francis which is in the bedroom.
  - sentence: 从边桌上拿水果，然后把它带给在卧室里的弗朗西斯。
    english: Fetch the fruits from the side table and bring it to Francis which is in the bedroom
  - sentence: 把在桌子上的书拿给我。
    english: Bring the book which is on the table to me.
  # near misses
  - sentence: 桌子上的罐子是红色的。
    error: "1:1: “桌子上的罐子”用地方来指罐子"
    note: >-
      the English refuses "The can which is on the table is red." (no relative clause in
      information): the Chinese too, at the Chinese words, with the sentence to say instead
  - sentence: 桌子上的罐子是红色的。
    error: "请用单独的句子说它在哪里：罐子在桌子上。"
  - sentence: 在厨房里的人是吉姆。
    error: "1:1: “在厨房里的人”用地方来指人"
    note: English "The person who is in the kitchen is Jim." is refused the same
  - sentence: 桌子上的书在厨房里。
    error: "把地方放在“的”前面只能在任务里说"
  - sentence: 如果桌子上的罐子是红色的，那么它会掉下来。
    error: "“桌子上的罐子”用地方来指罐子"
  - sentence: 我给你的书在桌子上。
    error: "1:1: “我给你的书”用对它做过的事来指一个东西"
    note: English has no relative clause of a verb ("the book I gave you") either
  - sentence: 把我给你的书放在桌子上。
    error: "1:2: “我给你的书”用对它做过的事来指一个东西"
  - sentence: 拿吉姆给我的书。
    error: "请说它是什么或者在哪里：红色的书、桌子上的书"
  - sentence: 把在桌子的书拿给我。
    error: "这里可以接：方位词（上、里）"
    note: 在 X 的 would read X as an owner; say 在桌子上的书
