# Action descriptions in Chinese (issue 12's manual sentences, tests/golden/actions.yaml):
# what an action does or ends under conditions, when it may be done, what comes about
# over time, procedures, and tasks of a state. grammar/lsnl_zh.lark's section "actions and
# manuals", turned into the English trees by grammar/zh_actions.py.
pairs:
  # --- effects of actions under conditions ---------------------------------------------
  - sentence: 如果微波炉的门关着，你按开始键，微波炉就会加热。
    english: If you press the start button when the door of the microwave is closed, the microwave will heat.
  - sentence: 如果你按开始键，并且微波炉的门关着，那么微波炉会加热。
    english: If the door of the microwave is closed and you press the start button, the microwave will heat.
  - sentence: 如果你按开始键，微波炉就会加热。
    english: If you press the start button, the microwave will heat.
  - sentence: 如果你按开始键，微波炉就会开始加热。
    english: The microwave starts heating when you press the start button.
  - sentence: 按开始键会开始加热。
    english: Pressing the start button starts the heating.
  - sentence: 按开始键开始加热。
    note: the manual's table says it so (Press the start button to start heating.)
    english: Press the start button to start heating.
  - sentence: 你按开始键。
    error: "你做的动作要放在“如果”分句里说"
  - sentence: 按按钮会开始加热。
    note: a plain button is a control of nothing the lexicon says
    error: "没有说是什么在加热"
  # without 如果: the action said as a command, then what comes of it (…，…就会…)
  - sentence: 按开始键，微波炉就会加热。
    english: If you press the start button, the microwave will heat.
  - sentence: 一按开始键，微波炉就开始加热。
    note: 一…就… (as soon as) says the rule of 如果…就…
    english: The microwave starts heating when you press the start button.
  - sentence: 一按开始键，微波炉就加热。
    english: If you press the start button, the microwave will heat.
  - sentence: 按下开始键后，微波炉开始加热。
    note: 后 (after) says the same rule
    english: The microwave starts heating when you press the start button.
  - sentence: 如果你按开始键，微波炉就加热。
    english: If you press the start button, the microwave will heat.
  - sentence: 门关着的时候按开始键，微波炉就会加热。
    english: If you press the start button when the door is closed, the microwave will heat.
  - sentence: 微波炉的门关着时，按“开始”键，微波炉就会加热。
    note: 时 for 的时候; a button named by its label in quotes (rules/lexicon/zh/appliances.yaml)
    english: If you press the start button when the door of the microwave is closed, the microwave will heat.
  - sentence: 当微波炉的门关着时按“开始/再加热”键，微波炉就会加热。
    english: If you press the start button when the door of the microwave is closed, the microwave will heat.
  - sentence: 按“开始”键即可开始加热。
    note: "即可 (and so): Press the start button to start heating."
    english: Press the start button to start heating.
  - sentence: 两按开始键，微波炉就会加热。
    note: only 一 says 'as soon as'
    error: "“两”不能放在动作前面"
  - sentence: 按开始键，门关着。
    note: what comes of an action is a happening, not a state said as it is
    error: 动作后面要说会发生什么
  - sentence: 不要按开始键，微波炉就会加热。
    error: "“，……就会”前面要说一个动作和它作用的一个东西"
  - sentence: 把食物放进微波炉，微波炉就会加热。
    note: the English if-clause has no action with a place (If you put … in …)
    error: "“，……就会”前面要说一个动作和它作用的一个东西"
  - sentence: 微波炉的门关着的时候按开始键。
    note: the condition and the action, but nothing that comes of them
    error: "这里可以接：“，”"

  # --- actions that end a state -----------------------------------------------------------
  - sentence: 按暂停键会停止加热。
    english: Pressing the pause button stops the heating.
  - sentence: 按暂停键停止加热。
    english: Press the pause button to stop heating.
  - sentence: 如果你按暂停键，微波炉就会停止加热。
    english: If you press the pause button, the microwave will stop heating.
  - sentence: 如果你打开微波炉的门，微波炉就会停止加热。
    english: If you open the door of the microwave, the microwave will stop heating.
  - sentence: 如果你按暂停键，微波炉不会加热。
    english: If you press the pause button, the microwave will not heat.
  - sentence: 按下暂停键，微波炉就会停止加热。
    english: If you press the pause button, the microwave will stop heating.
  - sentence: 按下暂停键以后，微波炉就会停止加热。
    english: If you press the pause button, the microwave will stop heating.
  - sentence: 按下“暂停/取消”键，微波炉就会停止加热。
    english: If you press the pause button, the microwave will stop heating.
  - sentence: 打开门，微波炉就会停止加热。
    english: If you open the door, the microwave will stop heating.
  - sentence: 按暂停键，微波炉不会加热。
    english: If you press the pause button, the microwave will not heat.
  - sentence: 按暂停键即可停止加热。
    english: Press the pause button to stop heating.
  - sentence: 按开始键，微波炉就会停止打开。
    error: "“打开”不是东西可以处于的状态"
  - sentence: 微波炉会停止加热。
    error: "让一个状态停止的必须是一个动作"
  - sentence: 如果微波炉的门开着，微波炉就会停止加热。
    note: a state does not end of itself; only an action in the if-clause ends it
    error: "让一个状态停止的必须是一个动作"
  - sentence: 按暂停键会停止打开。
    note: 打开 (open) is an action, not a state the lexicon gives a verb
    error: "“打开”不是东西可以处于的状态"
  - sentence: 打开门会停止加热。
    note: the English lexicon has 'pressing' and 'pushing', no 'opening'
    error: "“打开”（open）在词典里没有 -ing 形式"

  # --- preconditions -----------------------------------------------------------------------
  - sentence: 只有微波炉不在加热的时候，你才能打开微波炉的门。
    english: You can open the door of the microwave only if the microwave is not heating.
  - sentence: 只有在微波炉没有在加热的时候，你才能打开微波炉的门。
    english: You can open the door of the microwave only if the microwave is not heating.
  - sentence: 只有微波炉在加热的时候，你才能打开微波炉的门。
    english: You can open the door of the microwave only if the microwave is heating.
  - sentence: 只有微波炉不在加热并且门没有锁着的时候，你才能打开微波炉的门。
    english: You can open the door of the microwave only if the microwave is not heating and the door is not locked.
  - sentence: 只有微波炉不在加热，并且门关着，你才能打开门。
    english: You can open the door only if the microwave is not heating and the door is closed.
  - sentence: 只有微波炉不在加热时，你才能打开门。
    english: You can open the door only if the microwave is not heating.
  - sentence: 只有微波炉不在加热并且门没有锁着时，你才能打开微波炉的门。
    english: You can open the door of the microwave only if the microwave is not heating and the door is not locked.
  - sentence: 只有你按开始键的时候，你才能打开门。
    error: "“只有……的时候”后面请说一个状态"
  - sentence: 只有微波炉不在加热的时候，你打开微波炉的门。
    note: 只有 … 才能 go together
    error: "这里不能用“打开”"

  # --- prohibitions ------------------------------------------------------------------------
  - sentence: 微波炉加热的时候不要打开它。
    note: 它 names the microwave of the while-clause, as 'it' does in English the other way round
    english: Do not open the microwave while it is heating.
  - sentence: 微波炉在加热的时候，不要打开微波炉的门。
    english: Do not open the door of the microwave while the microwave is heating.
  - sentence: 不要打开门。
    english: Do not open the door.
  - sentence: 微波炉加热时不要打开门。
    english: Do not open the door while the microwave is heating.
  - sentence: 当微波炉在加热时，不要打开微波炉的门。
    english: Do not open the door of the microwave while the microwave is heating.
  - sentence: 微波炉加热时请勿打开它。
    note: 请勿 (please do not), as manuals say it
    english: Do not open the microwave while it is heating.
  - sentence: 微波炉加热过程中请勿打开它。
    note: 过程中 (in the course of) as 的时候
    english: Do not open the microwave while it is heating.
  - sentence: 请勿打开炉门。
    note: "炉门 says its owner (rules/lexicon/zh/appliances.yaml: {noun: door, of: microwave})"
    english: Do not open the door of the microwave.
  - sentence: 微波炉加热时请勿打开炉门。
    english: Do not open the door of the microwave while the microwave is heating.
  - sentence: 关上炉门。
    english: Close the door of the microwave.
  - sentence: 切勿打开门。
    english: Never open the door.
  - sentence: 微波炉加热时请勿。
    error: "这里不能用“。”"

  # --- states that come about over time ------------------------------------------------------
  - sentence: 微波炉加热的时候，微波炉里的食物会变热。
    english: Food in the microwave becomes hot while the microwave is heating.
  - sentence: 微波炉在加热的时候，微波炉里的牛奶会变热。
    english: Milk in the microwave becomes hot while the microwave is heating.
  - sentence: 微波炉加热时，微波炉里的食物会变热。
    english: Food in the microwave becomes hot while the microwave is heating.
  - sentence: 当微波炉加热时，微波炉里的牛奶会变热。
    english: Milk in the microwave becomes hot while the microwave is heating.
  - sentence: 微波炉在加热的过程中，微波炉里的食物会变热。
    english: Food in the microwave becomes hot while the microwave is heating.
  - sentence: 微波炉加热的时候，微波炉里的食物会变红色。
    note: the message names the English word the Chinese one means; the caret is under 红色
    error: "“红色”不是一个东西能变成的状态"
  - sentence: 微波炉加热的时候，微波炉里的食物会变。
    error: "这里不能用“。”"

  # --- procedures ----------------------------------------------------------------------------
  - sentence: 要加热食物，打开微波炉的门，把食物放进微波炉，关上门，然后按开始键。
    english: To heat food, open the door of the microwave, put the food in the microwave, close the door and press the start button.
  - sentence: 为了加热牛奶，打开微波炉的门，然后按开始键。
    english: To heat the milk, open the door of the microwave and press the start button.
  # a heading that names the steps (加热步骤：, 加热食物的步骤：, 如何加热食物：), said with
  # its steps on one line as kejia read says a heading over numbered steps
  - sentence: 加热食物的步骤：打开微波炉的门，把食物放进微波炉，关上门，然后按开始键。
    english: To heat food, open the door of the microwave, put the food in the microwave, close the door and press the start button.
  - sentence: 加热步骤：打开微波炉的门，把食物放进微波炉，关上门，然后按开始键。
    note: no thing in the heading; the thing is the one the steps put somewhere (the food)
    english: To heat food, open the door of the microwave, put the food in the microwave, close the door and press the start button.
  - sentence: 加热方法：打开微波炉的门，把牛奶放入微波炉，关好门，然后按“开始”键。
    english: To heat the milk, open the door of the microwave, put the milk in the microwave, close the door and press the start button.
  - sentence: 如何加热食物：打开微波炉的门，然后按开始键。
    english: To heat food, open the door of the microwave and press the start button.
  - sentence: 加热牛奶的步骤：打开微波炉的门，然后按开始键。
    english: To heat the milk, open the door of the microwave and press the start button.
  - sentence: 加热食物的步骤：打开微波炉的门，将食物放入微波炉，关闭炉门，然后按开始键。
    english: To heat food, open the door of the microwave, put the food in the microwave, close the door and press the start button.
  - sentence: 加热步骤：打开微波炉的门，然后按开始键。
    note: nothing in the heading, and no step puts a thing somewhere
    error: "“加热步骤”没有说对什么做"
  - sentence: 加热：打开微波炉的门，把食物放进微波炉，然后按开始键。
    note: a heading that names the task only (as 'Heating:' in English) is no procedure
    error: "这里不能用“：”"
  - sentence: 加热食物的步骤：打开微波炉的门，不要打开门。
    error: "步骤的第2步是在禁止或者等待"
  - sentence: 打开门的步骤：按开始键。
    error: "“打开”是机器人本来就会做的动作"
  - sentence: 要加热食物，打开微波炉的门，寻找食物，然后按开始键。
    error: "步骤的第2步“寻找”不是机器人会做的动作"
  - sentence: 要加热食物，打开微波炉的门，然后加热食物。
    error: "步骤的第2步“加热”不是机器人会做的动作"
  - sentence: 要打开门，按开始键。
    error: "“打开”是机器人本来就会做的动作"
  - sentence: 要加热食物，不要打开微波炉的门。
    error: "步骤的第1步是在禁止或者等待"
  - sentence: 要加热食物。
    note: a procedure gives its steps after a comma
    error: "这里可以接：“，”"
  - sentence: 要加热食物，打开微波炉的门，跳舞，然后按开始键。
    error: "不认识的词“跳舞”"

  # --- tasks of a state ----------------------------------------------------------------------
  - sentence: 把牛奶加热。
    english: Heat the milk.
  - sentence: 热一下牛奶。
    english: Heat the milk.
  - sentence: 使牛奶变热。
    english: Make the milk hot.
  - sentence: 让牛奶变热，然后拿给我。
    note: 拿给我 without a thing takes the thing of the task before (it)
    english: Make the milk hot and bring it to me.
  - sentence: 把牛奶加热，然后拿给我。
    english: Heat the milk and bring it to me.
  - sentence: 使门变关着。
    english: Make the door closed.
  - sentence: 使牛奶变红色。
    error: "“红色”不是一个任务能带来的状态"
  - sentence: 使牛奶变锁着。
    error: "我不知道有哪个任务能让东西变成“锁着”"
  - sentence: 把食物放进微波炉。
    english: Put the food in the microwave.
  - sentence: 将食物放入微波炉。
    note: 将 as 把, as a manual's steps say it
    english: Put the food in the microwave.
  - sentence: 将门关闭。
    english: Close the door.
  - sentence: 将食物拿微波炉。
    error: "没有说放到哪里"
  - sentence: 把食物拿微波炉。
    error: "没有说放到哪里"
  - sentence: 拿给我。
    note: nothing named before for the thing left out
    error: "“拿”没有说拿什么，这句话前面也没有可以指的东西"
