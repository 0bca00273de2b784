# The Chinese LSNL's words (grammar/lsnl_zh.lark). A Chinese word names an entry of the
# English lexicon (rules/lexicon/*.yaml): it means what that entry means, with the same
# sorts, attributes, fluents and verb frames, so a Chinese sentence builds the same DRS
# as its English one and every transformation rule applies unchanged.
#
# The segmenter cuts a sentence into these words by longest match (no statistical
# segmenter: the vocabulary is fixed); a run of characters that is no word is an error
# at its column, with the nearest words.
#
# Sections (each maps a Chinese word to an English lexicon word):
#   nouns, names, adjectives (红色的罐子, 瓶子是红色的), states (adjectives said without
#   是…的: 门开着), pronouns, verbs, numbers (Chinese numeral → N), classifiers (a list:
#   两罐啤酒), locatives (the word after a place: 在桌子上 → on, 在客厅里 → in),
#   place (the preposition of 在 X with no locative word: 吉姆在客厅).
# A verb may be {verb: WORD, object: PREP}: its object is the landmark of PREP in the
# English frame (去厨房 = go to the kitchen).
# The grammar's own words (在, 有, 是, 的, 把, 给, 从, 不要, 如果, 那么, 什么, 哪里, 吗, …)
# are in lsnl_zh.lark; no entry here may be one of them.
lexicon: 1
language: zh

nouns:
  书: book
  问题: question
  桌子: table
  桌: table
  瓶子: bottle
  罐子: can
  啤酒: beer
  杯子: cup
  盒子: box
  架子: shelf
  门: door
  厨房门: kitchen door
  按钮: button
  冰箱: fridge
  木板: board
  板: board
  物体: object
  东西: thing
  端: end
  一端: end
  房间: room
  客厅: living room
  餐厅: dining room
  厨房: kitchen
  卧室: bedroom
  走廊: hallway
  人: person
  男人: man
  女人: woman
  机器人: robot
  微波炉: microwave
  牛奶: milk
  面包: bread
  开始键: start button
  暂停键: pause button
  显示屏: display

names:
  吉姆: Jim
  汤姆: Tom
  露西: Lucy
  安: Ann

adjectives:
  红色: red
  红: red
  绿色: green
  绿: green
  蓝色: blue
  蓝: blue
  黄色: yellow
  白色: white
  黑色: black
  橙色: orange
  小: small
  大: large
  重: heavy
  轻: light
  伸出: sticking-out
  伸出去: sticking-out
  空: empty
  满: full
  坏: broken
  热: hot

states:
  开着: open
  打开着: open
  关着: closed
  空着: empty
  坏了: broken

pronouns:
  我: me
  你自己: yourself
  它: it
  他: him
  她: her
  它们: them
  他们: them
  她们: them

verbs:
  给: give
  递给: give
  拿: fetch
  取: fetch
  带: bring
  送: deliver
  放: put
  放下: put down
  拿起: pick up
  捡起: pick up
  抓: grasp
  移动: move
  去: {verb: go, object: to}
  走: {verb: go, object: to}
  进入: enter
  打开: open
  关上: close
  关: close
  按: push
  找: find
  寻找: find
  掉下来: fall
  掉: fall
  倒下: fall
  摔坏: break
  加热: heat
  # more verbs of the English list (README "The language (LSNL)": tasks)
  摆: place
  摆放: place
  拿走: take
  带走: take
  抓住: grasp
  前往: {verb: navigate, object: to}
  回答: answer

numbers:
  一: 1
  二: 2
  两: 2
  三: 3
  四: 4
  五: 5
  六: 6
  七: 7
  八: 8
  九: 9
  十: 10

classifiers: [个, 罐, 瓶, 本, 张, 只, 块, 杯, 件, 扇, 位, 盒]

locatives:
  上: "on"
  上面: "on"
  里: in
  里面: in
  中: in
  旁边: next to
  附近: near
  下面: under
  后面: behind

place: {在: in, 到: to}
