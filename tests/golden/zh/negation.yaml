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
