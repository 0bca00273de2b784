# Things coordinated with 和 or 、 after 把 (the English "Bring me the book and the cup."):
# each is the object of the same task, 它们 (them) names them together; 机器人，请… (Robot please).
# After a plain verb too (拿起书和杯子: Pick up the book and the cup.), where 和 joins tasks as
# well (拿起书和打开门); 什么都 in a task is everything (or, under 不要, anything).
pairs:
  - sentence: 把书和杯子给我。
    english: Give the book to me and give the cup to me.
  - sentence: 把书和杯子拿给我。
    english: Bring the book to me and bring the cup to me.
  - sentence: 把书和杯子都放在桌子上。
    english: Put the book on the table and put the cup on the table.
  - sentence: 把书、杯子和瓶子给吉姆。
    english: Give the book to Jim, give the cup to Jim and give the bottle to Jim.
  - sentence: 把书和杯子给我，然后打开门。
    english: Give the book to me, give the cup to me and open the door.
  - sentence: 把书和杯子拿起，然后把它们放在桌子上。
    english: Pick up the book and the cup and put them on the table.
  - sentence: 机器人，请把可乐拿给我。
    english: Robot please bring the coke to me.
  - sentence: 机器人请打开门。
    english: Robot please open the door.
  # near misses
  - sentence: 把书和它给我。
    error: "这句话里“它”前面没有可以指的东西"
  # after a plain verb
  - sentence: 拿起书和杯子。
    english: Pick up the book and the cup.
  - sentence: 拿起书和杯子，然后把它们放在桌子上。
    english: Pick up the book and the cup and put them on the table.
  - sentence: 打开厨房门和冰箱。
    english: Open the kitchen door and the fridge.
  - sentence: 找到吉姆和露西，然后跟着他们。
    english: Find Jim and Lucy and follow them.
  - sentence: 去厨房，拿起可乐和雪碧，然后把它们放在餐桌上。
    english: Go to the kitchen, pick up the coke and the sprite, and put them on the dining table.
  - sentence: 拿起书和打开门。
    english: Pick up the book and open the door.
  - sentence: 拿起书和它。
    error: "1:5: 这句话里“它”前面没有可以指的东西"
  # everything, anything
  - sentence: 什么都不要打开。
    english: Do not open anything.
  - sentence: 什么都拿给我。
    english: Bring everything to me.
  - sentence: 什么都放回去。
    english: Put everything back.
  - sentence: 去厨房，什么都拿给我，然后打开门。
    english: Go to the kitchen, bring everything to me and open the door.
  - sentence: 什么都不要打开，然后去厨房。
    english: Do not open anything and go to the kitchen.
  - sentence: 去厨房，然后什么都放回去。
    english: Go to the kitchen and put everything back.
  - sentence: 什么都不能打开。
    error: "1:6: “打开”是一个任务，不是会自己发生的事"
    note: 不能 says what may not happen (什么都不能掉下来); forbid a task with 不要
  - sentence: 把每两个杯子放在桌子上。
    error: "1:2: “每两个杯子”和数量或“另一个”一起用没有意思"
