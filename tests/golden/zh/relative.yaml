# A place before 的 (桌子上的罐子, 在卧室里的弗朗西斯) in a task: the thing and where it is now,
# the English relative clause "… which is on the table" (or "the can on the table").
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
    error: "这里不能用“的”"
    note: a place before 的 is said in a task only (the English has no relative clause in information)
  - sentence: 把在桌子的书拿给我。
    error: "这里可以接：方位词（上、里）"
    note: 在 X 的 would read X as an owner; say 在桌子上的书
