# Things coordinated with 和 or 、 after 把 (the English "Bring me the book and the cup."):
# each is the object of the same task, 它们 (them) names them together; 机器人，请… (Robot please).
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
  - sentence: 拿起书和杯子。
    error: "1:5: 这里不能用“杯子”"
    note: after a verb 和 joins tasks (拿起书和打开门); things coordinated are said with 把
