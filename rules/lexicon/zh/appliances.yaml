# The microwave oven's words in Chinese (issue 12's manual, examples/microwave/
# manual.zh.txt): each names an entry of the English lexicon (rules/lexicon/
# appliances.yaml, verbs.yaml), so a sentence of the Chinese manual means what the
# English manual's sentence does. The sentence forms are lsnl_zh.lark's section
# "actions and manuals"; the words of the forms themselves (停止, 开始, 只有, 才, 能,
# 的时候, 时, 当, 过程中, 即可, 后, 将, 变, 要, 为了, 步骤, 请勿, 使, 让) are the
# grammar's.
lexicon: 1
language: zh

nouns:
  食物: food
  # a noun that says its owner: 炉门 is the door of the microwave
  炉门: {noun: door, of: microwave}
  按键: button
  # a manual names a button by its label in quotes (按“开始”键, 按下“暂停/取消”键)
  “开始”键: start button
  “开始/再加热”键: start button
  “开始/加热”键: start button
  “暂停”键: pause button
  “暂停/取消”键: pause button

states:
  锁着: locked
  锁上了: locked

verbs:
  # 把食物放进微波炉: put the food in the microwave (the object is the landmark of 'in')
  放进: {verb: put, object: in}
  放入: {verb: put, object: in}
  热一下: heat
  按下: push
  关好: close
  关闭: close
  # 使牛奶变热 / 让牛奶变热: Make the milk hot (使, 让 are the grammar's words, as 给 is)
  使: make
  让: make
