# every, each, all in Chinese (the English: tests/golden/quantifiers.yaml): 每个 (every), 所有的
# (all the) with 都 before the verb; 都不 is none of them (no cup). A task is one goal over all
# the things named, information a claim about each; where the English has no reading, the
# same refusal at the Chinese words.
pairs:
  # --- tasks: a goal over all of them ------------------------------------------------
  - sentence: 把每个杯子都放在洗碗机里。
    english: Put every cup in the dishwasher.
  - sentence: 把所有的罐子都带到厨房。
    english: Bring all the cans to the kitchen.
  - sentence: 把每个红色的罐子都拿给我。
    english: Bring every red can to me.
    note: 拿给我 is 'to me' (delivered), as 把书给我 is 'give the book to me'
  - sentence: 拿所有的罐子给我。
    english: Bring me all the cans.
  - sentence: 打开所有的门。
    english: Open every door.
  - sentence: 把所有的东西都放在桌子上。
    english: Put everything on the table.
    note: 所有的东西 is every thing that may be moved, as 'everything'
  - sentence: 把所有的东西都放回去。
    english: Put everything back.
  - sentence: 把所有的杯子都放在洗碗机里，然后把书给我。
    english: Put all the cups in the dishwasher and give the book to me.
  # --- information: a claim about each -----------------------------------------------
  - sentence: 每个杯子都在桌子上。
    english: Every cup is on the table.
  - sentence: 所有的书都在架子上。
    english: All the books are on the shelf.
  - sentence: 每个杯子都是红色的。
    english: Every cup is red.
  - sentence: 每个杯子都不能掉下来。
    english: Every cup may not fall.
  - sentence: 每个杯子都会掉下来。
    english: Every cup will fall.
  - sentence: 每个杯子都不在桌子上。
    english: No cup is on the table.
    note: 都不 is none of them (the English 'Every cup is not on the table.' is refused)
  - sentence: 所有的杯子都不是红色的。
    english: No cup is red.
  # --- near misses: the English refusals, at the Chinese words -----------------------
  - sentence: 把每个杯子都放在一张桌子上。
    error: "“一张桌子”和“每个杯子”：是所有的共用一个，还是每个各一个？"
  - sentence: 每个杯子都在桌子上吗？
    error: "问题里的“每个杯子”：我只回答关于一个东西的问题"
  - sentence: 不要把每扇门都打开。
    error: "“不要……每扇门……”：是一个都不要，还是不要全部？"
  - sentence: 把每个杯子都抓。
    error: "“每个都在某个时候抓一下”不是一个能计划的目标"
  - sentence: 每个杯子在桌子上。
    error: "1:5: 这里不能用“在”\n  每个杯子在桌子上。\n          ^^\n这里可以接：“都”"
    note: a claim about each says 都 before the verb
  - sentence: 把每两个杯子都放在桌子上。
    error: "1:2: “每两个杯子”和数量或“另一个”一起用没有意思"
  - sentence: 如果每个杯子都在桌子上，那么它会掉下来。
    error: "1:3: 规则里的“每个杯子”：规则本来就是说每一个的"
  - sentence: 每个杯子都在每张桌子上。
    error: "1:7: 这里不能用“每”"
    note: English refuses a second every too ("Every cup is on every table.")
  # --- each: the same as every (README "Every, each, all") ----------------------------
  - sentence: 把每个杯子都放在洗碗机里。
    english: Put each cup in the dishwasher.
  - sentence: 把每个东西都放回去。
    english: Put each thing where it belongs.
    note: back is where each belongs (a world file's belongs:)
  - sentence: 把每个东西都放回去。
    english: Put each thing back.
