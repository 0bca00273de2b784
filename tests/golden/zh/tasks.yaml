# Tasks in Chinese: 把 before the verb, 给 X Y, 从 X V Y 给 Z, classifiers and numbers.
pairs:
  - sentence: 把红色的瓶子给吉姆。
    english: Give the red bottle to Jim.
  - sentence: 给吉姆一个红瓶子。
    english: Give Jim a red bottle.
  - sentence: 给我一罐啤酒。
    english: Give me a beer.
  - sentence: 从餐厅拿两罐啤酒给我。
    english: Fetch me two beers from the dining room.
  - sentence: 从餐厅拿两罐啤酒。
    english: Fetch two beers from the dining room.
  - sentence: 从餐厅拿2罐啤酒。
    english: Fetch 2 beers from the dining room.
  - sentence: 从餐厅拿两个罐子。
    english: Fetch two cans from the dining room.
  - sentence: 把绿色的罐子放在桌子上。
    english: Put the green can on the table.
  - sentence: 把书放在盒子里。
    english: Put the book in the box.
  - sentence: 去厨房。
    english: Go to the kitchen.
  - sentence: 打开门。
    english: Open the door.
  - sentence: 请打开厨房门。
    english: Please open the kitchen door.
  - sentence: 拿起书，然后把它放在桌子上。
    english: Pick up the book and then put it on the table.
  - sentence: 拿书给我。
    english: Fetch me the book.
  # the verbs of the English list (README "The language (LSNL)": tasks) not paired above
  - sentence: 把书送到厨房。
    english: Deliver the book to the kitchen.
  - sentence: 把书带到厨房。
    english: Take the book to the kitchen.
    note: bring, take and deliver to a place all mean delivered there
  - sentence: 拿走书。
    english: Take the book.
  - sentence: 把书拿走。
    english: Take the book.
  - sentence: 抓住杯子。
    english: Grasp the cup.
  - sentence: 抓杯子。
    english: Grasp the cup.
  - sentence: 拿起杯子。
    english: Pick up the cup.
  - sentence: 把书摆在桌子上。
    english: Place the book on the table.
  - sentence: 放下书。
    english: Put down the book.
  - sentence: 把书放下。
    english: Put down the book.
  - sentence: 把书移动到厨房。
    english: Move the book to the kitchen.
  - sentence: 前往厨房。
    english: Navigate to the kitchen.
  - sentence: 进入厨房。
    english: Enter the kitchen.
  - sentence: 关上门。
    english: Close the door.
  - sentence: 按开始键。
    english: Press the start button.
  - sentence: 找书。
    english: Find the book.
  - sentence: 寻找书。
    english: Look for the book.
  - sentence: 回答问题。
    english: Answer a question.
  - sentence: 把书放回去。
    english: Put the book back.
  - sentence: 找到玛丽，然后把书给她。
    english: Find Mary and then give the book to her.
    note: 她 (her) is the woman named before, as 'her' in English
  - sentence: 给女人一个瓶子。
    english: Give the woman a bottle.
    note: 给 with a noun before the thing, when the noun is a person's
  - sentence: 永远不要打开厨房门，然后去厨房。
    english: Never open the kitchen door and then go to the kitchen.
  # English verbs whose meaning another verb has: the Chinese verb of that meaning
  - sentence: 拿起书。
    english: Get the book.
    note: get a thing is picking it up (holding), as grasp and pick up
  - sentence: 给我拿书。
    english: Get me the book.
  - sentence: 找到书。
    english: Locate the book.
  - sentence: 把书送到厨房。
    english: Carry the book to the kitchen.
  - sentence: 告诉吉姆时间。
    english: Tell Jim the time.
  - sentence: 对吉姆说时间。
    english: Say the time to Jim.
  # near misses: 给 a thing to furniture
  - sentence: 给桌子一个瓶子。
    error: "1:2: 这里不能用“桌子”：“给桌子一个瓶子”是把一个瓶子交给一个人，而桌子不是人"
    note: English "Give the table a bottle." is accepted (with(X,Y) for a table); in Chinese 给 gives to someone
  - sentence: 给桌子一个瓶子。
    error: "要把它放在那里，请说“把一个瓶子放在桌子上。”"
  - sentence: 给架子红瓶子。
    error: "要把它放在那里，请说“把红瓶子放在架子上。”"
  - sentence: 把她给我。
    error: "1:2: 这句话里“她”前面没有可以指的人"
  - sentence: 带可乐。
    error: "1:1: “带”需要一个地方或者要交给的人：我应该把它带到哪里，或者带给谁？"
    note: as English "Bring the coke.", asked back
  - sentence: 送书。
    error: "我应该把它送到哪里，或者送给谁？"
  - sentence: 把书放在它上。
    error: "1:5: 这句话里“它”前面没有可以指的东西"
    note: a pronoun never points into its own clause ("Put the book on it.")
  - sentence: 从餐厅拿21罐啤酒。
    error: "1:5: “21”：东西的数量必须在1到20之间"
