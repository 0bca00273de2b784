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
