# Questions in Chinese: 哪里 (where), 有什么 (what), 谁 (who), 吗 (yes or no).
pairs:
  - sentence: 书在哪里？
    english: Where is the book?
  - sentence: 红色的罐子在哪儿？
    english: Where is the red can?
  - sentence: 桌子上有什么？
    english: What is on the table?
  - sentence: 谁在厨房里？
    english: Who is in the kitchen?
  - sentence: 厨房里有谁？
    english: Who is in the kitchen?
  - sentence: 门开着吗？
    english: Is the door open?
  - sentence: 门是开着的吗？
    english: Is the door open?
  - sentence: 书在桌子上吗？
    english: Is the book on the table?
  # is there (有…吗): a thing there, not the one named before
  - sentence: 桌子上有罐子吗？
    english: Is a can on the table?
  - sentence: 桌子上有一个红色的罐子吗？
    english: Is a red can on the table?
  - sentence: 桌子上有东西吗？
    english: Is anything on the table?
  # near misses: what the English does not ask either
  - sentence: 桌子上有几个罐子？
    error: "问有几个要说成一个任务"
  - sentence: 桌子上有几个罐子？
    error: "请说“告诉我桌子上有几个罐子。”"
  - sentence: 书不在桌子上吗？
    error: "no transformation rule handles a negative question"
    note: the English refuses "Is the book not on the table?" with this message too
  - sentence: 门不是开着的吗？
    error: "no transformation rule handles a negative question/yesno sentence"
    note: English "Is the door not open?" is refused the same
  - sentence: 门没有开着吗？
    error: "no transformation rule handles a negative question/yesno sentence"
  - sentence: 吉姆不在厨房里吗？
    error: "no transformation rule handles a negative question/yesno sentence"
  # could you (a task asked, as English "Could you …?")
  - sentence: 你能打开门吗？
    english: Could you open the door?
  - sentence: 你可以把书给我吗？
    english: Could you give the book to me?
  - sentence: 你能去厨房，然后把书拿给我吗？
    english: Could you go to the kitchen and bring the book to me?
