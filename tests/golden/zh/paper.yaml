# The KeJia paper's sentences (section 3.2 and section 6; tests/golden/paper.yaml) in
# Chinese: each gives the ASP of the English sentence the paper prints.
pairs:
  - sentence: 书在桌子上。
    english: The book is on the table.
  - sentence: 给吉姆一个红瓶子。
    english: Give Jim a red bottle.
  - sentence: 如果一个物体在木板伸出的一端上，并且木板的另一端上什么都没有，那么它会掉下来。
    english: An object will fall if it is on the sticking-out end of a board and there is nothing on the other end of the board.
  - sentence: 如果物体在木板伸出的一端上，并且木板的另一端上什么都没有，那么物体会掉下来。
    english: the object will fall, if the object is on the sticking-out end of the board and there is nothing on the other end of the board.
    note: the paper's own wording, with definites
  - sentence: 不要打开门。
    english: Do not open the door.
  - sentence: 从餐厅拿两个罐子。
    english: Fetch two cans from the dining room.
  - sentence: 把绿色的罐子放在桌子上。
    english: Put the green can on the table.
