# The Chinese LSNL's own refusals, in Chinese (grammar/zh_errors.py reads and checks them).
# The segmenter (grammar/zh_lexicon.py) and the parser (grammar/zh_parser.py) say these;
# line:column and the caret under the characters are added by grammar/errors.py.
# Every key is needed; a {field} is filled in by the code.
schema: 1
language: zh

messages:
  # a run of characters that starts no word of the lexicon
  unknown_word: "不认识的词“{word}”"
  did_you_mean: "你是不是想说{words}？"
  did_you_mean_or: "或"
  add_the_word: "请把它加到中文词典文件里（rules/lexicon/zh/，language: zh）"
  too_many_words: "这段文字超过{count}个词和符号：请分成几个短一些的句子"
  # the parser
  ends_too_soon: "句子到这里就结束了，还缺少后面的部分"
  unexpected: "这里不能用“{word}”"
  expected: "这里可以接：{words}"
  expected_and: "、"
  # a word of the grammar (在, 把, 。) as the list of what may come names it
  keyword: "“{word}”"
  keyword_or: "或"

# what the list of what may come calls each kind of word (the grammar's terminals)
terminals:
  N: "名词（书、桌子……）"
  NAME: "名字（吉姆……）"
  ADJ: "形容词（红色……）"
  STATE: "状态（开着、关着）"
  PRON: "代词（我、它……）"
  V: "动词（给、拿、放……）"
  NUM: "数词（一、两……）"
  CL: "量词（个、罐、瓶……）"
  LOC: "方位词（上、里）"
  $END: "句子的结尾"
