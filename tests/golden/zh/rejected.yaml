# Chinese near misses: rejected, with where and what to say instead.
pairs:
  - sentence: 书在卓子上。
    error: "不认识的词“卓子”"
  - sentence: 书在卓子上。
    error: "你是不是想说“桌子”"
  - sentence: 书在桌子x上。
    error: "1:5: 不认识的词“x”"
  - sentence: 书在。
    error: "这里不能用“。”"
  - sentence: 把红色的瓶子。
    error: "这里不能用“。”"
  - sentence: 给桌子一个红瓶子。
    error: "这里不能用“桌子”"
  - sentence: 如果一个物体在桌子上。
    error: "这里不能用“。”"
  - sentence: 把它放在桌子上。
    error: "这句话里“它”前面没有可以指的东西"
  - sentence: 什么都会掉下来。
    error: "这里不能用“会”"
  - sentence: 红罐子在木板的另一端上。
    error: "“木板的另一端”：这句话前面还没有提到过端"
    note: as in English, 'the other end' needs an end named before it in the sentence
  - sentence: 把另一个罐子给吉姆。
    error: "“另一个罐子”：这句话前面还没有提到过罐子"
  - sentence: 把书放在第二个架子上。
    error: "“第二个架子”不是这个世界里的东西（“第二个架子”指的是像shelf2这样带编号的东西）"
    note: an ordinal names a world's numbered id (tests/test_zh.py checks it with one); none here
