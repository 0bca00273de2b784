# Negation in Chinese: 不要/别 (do not), 什么都 … 不能 (nothing may), 不能 (may not).
pairs:
  - sentence: 不要打开门。
    english: Do not open the door.
  - sentence: 别打开厨房门。
    english: Don't open the kitchen door.
  - sentence: 不要打开厨房门。
    english: Do not open the kitchen door.
  - sentence: 什么都不能掉下来。
    english: Nothing may fall.
  - sentence: 红色的罐子不能掉下来。
    english: The red can may not fall.
  - sentence: 永远不要打开门。
    english: Never open the door.
  - sentence: 永远别打开厨房门。
    english: Never open the kitchen door.
  - sentence: 没有罐子能掉下来。
    english: No can may fall.
    note: 没有 + a noun is 'no …' (information.yaml has its claims)
  - sentence: 厨房门没有开着。
    english: The kitchen door is not open.
  - sentence: 如果一个罐子不在桌子上，那么它会掉下来。
    english: If a can is not on a table, it will fall.
    note: not in an if-clause
  - sentence: 如果一个物体在一个木板伸出的一端上，并且木板的另一端上什么都没有，那么它会掉下来。
    english: >-
      If an object is on the sticking-out end of a board and there is nothing on the other
      end of the board, then it will fall.
    note: the owner said with 一个 (an indefinite owner), as 'a board'
  # near misses
  - sentence: 永远不要每个杯子。
    error: "这里不能用“每”"
  # nothing, not … anything
  - sentence: 桌子上什么都没有。
    english: There is not anything on the table.
  - sentence: 什么都不在桌子上。
    english: Nothing is on the table.
  - sentence: 什么都不在厨房里。
    english: Nothing is in the kitchen.
