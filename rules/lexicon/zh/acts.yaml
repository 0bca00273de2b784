# Turns about the dialogue itself, in Chinese (workbench/dialogue/dialogue_acts.py has the
# English ones): the whole turn, its final sign aside. `forget` words start a turn that
# names a taught sentence: 忘记不要打开厨房门。 forgets 不要打开厨房门。
lexicon: 1
language: zh

acts:
  undo: [撤销, 撤回, 取消刚才的]
  forget_last: [忘记上一句, 忘记上一句话, 忘掉上一句, 忘记它]
  why: [为什么, 为什么不, 为什么这样, 解释一下]
  do: [做吧, 执行, 执行计划, 去做吧]
  forget: [忘记, 忘掉]
