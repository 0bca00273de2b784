# Conditionals and causal knowledge in Chinese: 如果 …，(并且 …，)那么 … 。
pairs:
  - sentence: 如果一个物体在木板伸出的一端上，并且木板的另一端上什么都没有，那么它会掉下来。
    english: If an object is on the sticking-out end of a board and there is nothing on the other end of the board, then it will fall.
  - sentence: 如果一个物体在木板伸出的一端上，并且木板的另一端上什么都没有，它就会掉下来。
    english: An object will fall if it is on the sticking-out end of a board and there is nothing on the other end of the board.
    note: without 那么, and with 就
  - sentence: 如果一个物体在木板伸出的一端上而且木板的另一端上什么都没有，那么它会掉下来。
    english: If an object is on the sticking-out end of a board and nothing is on the other end of the board, then it will fall.
  - sentence: 如果一个罐子不在桌子上，那么它会掉下来。
    english: If a can is not on a table, it will fall.
