# Information in Chinese (README, "The language (LSNL)"): each Chinese sentence gives the
# same ASP as its English one, up to variable names and literal order.
pairs:
  - sentence: 书在桌子上。
    english: The book is on the table.
  - sentence: 吉姆在客厅里。
    english: Jim is in the living room.
  - sentence: 吉姆在客厅。
    english: Jim is in the living room.
    note: 在 X with no 上/里 is 'in' (the zh lexicon's place)
  - sentence: 瓶子是红色的。
    english: The bottle is red.
  - sentence: 桌子上有一个红色的罐子。
    english: There is a red can on the table.
  - sentence: 桌子上有一罐啤酒。
    english: There is a beer on the table.
  - sentence: 红色的罐子在木板伸出的一端上。
    english: The red can is on the sticking-out end of the board.
  - sentence: 吉姆是一个人。
    english: Jim is a person.
  - sentence: 厨房门开着。
    english: The kitchen door is open.
  - sentence: 厨房门是开着的。
    english: The kitchen door is open.
  - sentence: 厨房门没有开着。
    english: The kitchen door is not open.
  - sentence: 门不是开着的。
    english: The door is not open.
  - sentence: 书不在桌子上。
    english: The book is not on the table.
  - sentence: 绿色的罐子在桌子上。
    english: The green can is on the table.
  # none of a kind (没有 + a noun), as English "no can", "nobody"
  - sentence: 桌子上没有罐子。
    english: There is no can on the table.
  - sentence: 厨房里没有人。
    english: There is nobody in the kitchen.
  - sentence: 没有人在厨房里。
    english: Nobody is in the kitchen.
  - sentence: 没有罐子在桌子上。
    english: No can is on the table.
  - sentence: 没有罐子是红色的。
    english: No can is red.
  - sentence: 桌子上没有红色的罐子。
    english: There is no red can on the table.
  - sentence: 桌子上什么都没有。
    english: There is nothing on the table.
  # owners before an adjective without 的 (木板伸出的一端): a noun, an indefinite one, a described one
  - sentence: 红色的罐子在一个木板伸出的一端上。
    english: The red can is on the sticking-out end of a board.
  - sentence: 红色的罐子在红色的木板伸出的一端上。
    english: The red can is on the sticking-out end of the red board.
  - sentence: 红色的罐子在红木板伸出的一端上。
    english: The red can is on the sticking-out end of the red board.
  # near misses
  - sentence: 桌子上没有两个罐子。
    error: "“没有两个罐子”说的是某一类东西一个都没有"
  - sentence: 没有吉姆在厨房里。
    error: "比如“桌子上没有罐子。”或“没有人在厨房里。”"
    note: a name is one person, not a kind (English has no 'no Jim' either)
  - sentence: 没有罐子会掉下来。
    error: "1:3: “没有……”或“什么都……”不能当作会发生什么的主语"
    note: the English refusal of "No can will fall." at the Chinese words
