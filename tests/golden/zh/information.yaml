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
