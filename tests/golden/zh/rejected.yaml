# Chinese near misses: rejected, with where and what to say instead.
pairs:
  - sentence: 书在卓子上。
    error: "unknown word '卓子'"
  - sentence: 书在卓子上。
    error: "'桌子'"
  - sentence: 书在桌子x上。
    error: "1:5: unknown word 'x'"
  - sentence: 书在。
    error: "unexpected '。'"
  - sentence: 把红色的瓶子。
    error: "unexpected '。'"
  - sentence: 给桌子一个红瓶子。
    error: "unexpected '桌子'"
  - sentence: 如果一个物体在桌子上。
    error: "unexpected '。'"
  - sentence: 把它放在桌子上。
    error: "'it' has nothing to refer to"
  - sentence: 什么都会掉下来。
    error: "unexpected '会'"
  - sentence: 红罐子在木板的另一端上。
    error: "'other end': no end was named before it in this sentence"
    note: as in English, 'the other end' needs an end named before it in the sentence
  - sentence: 把另一个罐子给吉姆。
    error: "'other can': no can was named before it in this sentence"
