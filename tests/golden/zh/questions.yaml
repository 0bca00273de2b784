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
