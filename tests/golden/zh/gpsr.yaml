# RoboCup@home GPSR commands in Chinese (the English: tests/golden/gpsr*.yaml), with the
# arena's words in rules/lexicon/zh/gpsr.yaml: counting (告诉我…有几个…), superlatives
# (最重的, 最大的: ranked over the phrase's own things), what is (…是什么), the place said before
# the verb (在厨房里找到…), people by pose (坐着的人), meet, follow, guide (back); what one
# tells (说时间, 告诉我现在几点, 告诉我出口的人的名字), people by gesture and gender (挥手的人,
# 男性的人), pour (倒进), where someone is (…，你可以在出口找到他), whom to with where they are
# (给在餐桌的斯凯勒…), relations decided by positions (薯片左边的) and those kept as said
# (后面, 下面, 上方), 从…到…, and the generator's forms (../shared/gpsr: Category I-III).
pairs:
  - sentence: 从边桌上拿雪碧给我。
    english: Bring me the sprite from the side table
  - sentence: 从橱柜里拿起面条，然后把它放在餐桌上。
    english: Pick up the noodles from the cupboard and put it on the dining table
  - sentence: 去橱柜，找到薯片，然后把它送给我。
    english: Go to the cupboard, find the potato chips, and deliver it to me
  - sentence: 去厨房，找到一个杯子，然后把它拿给我。
    english: Go to the kitchen, find a cup, and bring it to me.
  - sentence: 在厨房里找到葡萄汁。
    english: Find the grape juice in the kitchen
  - sentence: 在客厅里找零食。
    english: Look for the snacks in the living room
  - sentence: 把可乐送到厨房。
    english: Deliver the coke to the kitchen
  - sentence: 带领玛丽到厨房。
    english: Guide Mary to the kitchen
  - sentence: 跟着詹妮弗到厨房。
    english: Follow Jennifer to the kitchen.
  - sentence: 去出口，见弗朗西斯，然后跟着他。
    english: Go to the exit, meet Francis, and follow him
  - sentence: 在水槽旁边见亚历克斯，然后跟着他。
    english: Meet Alex at the sink and follow him.
  - sentence: 在书架旁边见罗宾，跟着他，然后带领他回去。
    english: Meet Robin at the bookcase, follow him, and guide him back
  - sentence: 请找到一个女人。
    english: Please find a woman
  - sentence: 在厨房里找到一个坐着的人。
    english: Find a sitting person in the kitchen.
  # counting
  - sentence: 告诉我柜台上有几块饼干。
    english: Tell me how many crackers there are on the counter
  - sentence: 告诉我桌子上有多少罐子。
    english: Tell me how many cans there are on the table.
  - sentence: 告诉我厨房里有几个人躺着。
    english: Tell me how many people in the kitchen are lying down
  # superlatives and what is
  - sentence: 告诉我书架上最大的物体是什么。
    english: Tell me what's the largest object on the bookcase
  - sentence: 告诉我客厅里最重的东西是什么。
    english: Tell me what's the heaviest thing in the living room.
  - sentence: 告诉我储物桌上三个最细的食物是什么。
    english: Tell me which are the three thinnest food on the storage table
  - sentence: 从茶几上拿最轻的物体给我。
    english: Bring me the lightest object from the end table
  - sentence: 从书架上拿最重的水果给我。
    english: Bring me the heaviest fruit from the bookcase.
  # near misses: the English questions back and refusals
  - sentence: 在书桌旁边见玛丽，然后带领她。
    error: "“带领”需要一个地方：我应该把她带领到哪里？"
  - sentence: 跟着亚历克斯，然后带领他回去。
    error: "带回到哪里？没有说过亚历克斯在哪里"
  - sentence: 告诉我桌子上有几个。
    error: "1:10: 这里不能用“。”"
    note: how many of what? The noun comes after 几个

  # --- what one tells (terms: the time, a joke, a name, the day) ---------------------
  - sentence: 说时间。
    english: Say the time
  - sentence: 告诉我时间。
    english: Tell me the time.
  - sentence: 告诉我现在几点。
    english: Tell me what time is it
  - sentence: 说现在几点了。
    english: Say what time is it
  - sentence: 告诉吉姆现在几点。
    english: Tell Jim what time is it
  - sentence: 告诉我出口的人的名字。
    english: Tell me the name of the person at the exit
  - sentence: 告诉我卧室里的人的名字。
    english: Tell me the name of the person in the bedroom
  - sentence: 告诉我客厅里的人的性别。
    english: Tell me the gender of the person in the living room
  - sentence: 告诉我在客厅里的人的性别。
    english: Tell me the gender of the person in the living room
  - sentence: 告诉我出口的人的姿势。
    english: Tell me the pose of the person at the exit
  - sentence: 讲一个笑话。
    english: Tell a joke
  - sentence: 给吉姆讲一个笑话。
    english: Say a joke to Jim.
  - sentence: 告诉吉姆笑话。
    english: Tell Jim a joke
  - sentence: 说明天是星期几。
    english: Say what day is tomorrow
  - sentence: 告诉我今天是星期几。
    english: Tell me what day is today
  - sentence: 说今天星期几。
    english: Say what day is today
  - sentence: 说今天是几号。
    english: Say what day is today
  - sentence: 说星期几。
    english: Tell the day of the week
  - sentence: 说几号。
    english: Tell the day of the month
  - sentence: 说一些关于你自己的事。
    english: Tell something about yourself
  - sentence: 介绍一下你自己。
    english: Tell something about yourself
  - sentence: 给吉姆介绍一下你自己。
    english: Tell Jim something about yourself
  - sentence: 找一个人，然后说出你的名字。
    english: Look for a person and say your name
  - sentence: 在厨房里找到一个人，然后说出你的队伍的国家。
    english: Locate a person in the kitchen and tell your team's country
  - sentence: 说出你的队伍的名字。
    english: Say your team's name
  - sentence: 说出你的队伍的机构。
    english: Say your team's affiliation
  - sentence: 在卧室里找一个人，然后说时间。
    english: Look for a person in the bedroom and say the time
  - sentence: 去厨房，找到一个人，然后讲一个笑话。
    english: Go to the kitchen, find a person, and tell a joke
  - sentence: 去过道，找到罗宾，然后回答一个问题。
    english: Navigate to the corridor, locate Robin, and answer a question
  - sentence: 对厨房里指向右边的人说时间。
    english: Say the time to the person pointing to the right in the kitchen
  - sentence: 对在床的玛丽说时间。
    english: Tell the time to Mary at the bed
  - sentence: 对在餐桌的约翰回答一个问题。
    english: Answer a question to John at the dining table.
  # near misses
  - sentence: 说书是星期几。
    error: "1:2: “书”不是一天"
  - sentence: 介绍一下书。
    error: "1:5: 这里不能用“书”"
    note: 介绍一下 whom? Something about a person said by a pronoun (你自己)
  - sentence: 告诉我出口的人。
    english: Tell me the person at the exit
    note: the person at the exit, as the English reads it (出口的人 is at the exit)
  - sentence: 对在餐桌的约翰。
    error: "1:8: 这里不能用“。”"
    note: what to say to him? A verb and what is said come after
  # --- people by gesture, pose and gender ---------------------------------------------
  - sentence: 找到一个挥手的人。
    english: Find a person waving
  - sentence: 在厨房里找到挥手的人。
    english: Find the waving person in the kitchen
  - sentence: 找到一个坐着的人。
    english: Locate a person sitting
  - sentence: 找到一个女人。
    english: Find a woman
  - sentence: 找到一个男性的人。
    english: Find a male person
  - sentence: 在厨房里找到一个举起左臂的人。
    english: Find a person raising their left arm in the kitchen.
  - sentence: 在餐厅里找到一个女孩，然后回答一个问题。
    english: Locate a girl in the dining room and answer a question
  - sentence: 吉姆挥手。
    english: Jim is waving.
  - sentence: 告诉我过道里有几个女人。
    english: Tell me how many people in the corridor are women
  # near misses: a gesture names no one
  - sentence: 找到一个挥手的。
    error: "1:1: “一个挥手的”是手势，但“找到”的对象要一个东西或一个人"
  - sentence: 去过道，然后找到指向左边的。
    error: "1:9: “指向左边”说的是一个人的样子，不是哪个人"
  # --- pour ---------------------------------------------------------------------------
  - sentence: 把牛奶倒进碗里。
    english: Pour the milk into the bowl
  - sentence: 把可乐倒进杯子里。
    english: Pour the coke into the cup
  - sentence: 把麦片倒入碗。
    english: Pour some cereals into the bowl
  - sentence: 把牛奶倒进碗里，然后把它拿给我。
    english: Pour the milk into the bowl and bring it to me.
  - sentence: 把牛奶倒进。
    error: "1:4: “倒进”需要一个地方：我应该把它倒进到哪里？"
    note: pour into what? asked back, as in English
  # --- where someone is, whom to with where they are ---------------------------------
  - sentence: 护送亚历克斯到出口，你可以在书桌找到她。
    english: Escort Alex to the exit, you can find her at the desk
  - sentence: 领着约翰到沙发，你会在床旁边找到他。
    english: Lead John to the couch, you will find him at the bed
  - sentence: 给在餐桌的斯凯勒边桌上的饼干。
    english: Give to Skyler at the dining table the crackers from the side table
  - sentence: 给在餐桌旁边的斯凯勒饼干。
    english: Give to Skyler at the dining table the crackers
  - sentence: 从边桌上拿饼干给在餐桌的斯凯勒。
    english: Give to Skyler at the dining table the crackers from the side table
  - sentence: 从边桌上拿饼干给餐桌旁边的斯凯勒。
    english: Give to Skyler at the dining table the crackers from the side table
  - sentence: 从餐桌上抓麦片，然后把它送给在床的玛丽。
    english: Grasp the cereal from the dining table and deliver it to Mary at the bed
  - sentence: 从餐桌上抓麦片，然后把它送给在床旁边的玛丽。
    english: Grasp the cereal from the dining table and deliver it to Mary at the bed
  - sentence: 给我拿可乐。
    english: Fetch me the coke
  # near misses
  - sentence: 去厨房，你可以在出口找到他。
    error: "1:13: “他”指的是一个人，但“厨房”是一个东西"
  - sentence: 给在餐桌的桌子饼干。
    error: "1:8: 这里不能用“饼干”"
    note: the one given to, after 在…的, is a name or a pronoun
  # --- from … to … -------------------------------------------------------------------
  - sentence: 跟着斯凯勒从床到厨房。
    english: Follow Skyler from the bed to the kitchen
  - sentence: 带领玛丽从餐桌到沙发。
    english: Take Mary from the dining table to the couch.
  - sentence: 把可乐从厨房带到餐桌上。
    english: Bring the coke from the kitchen to the dining table
  - sentence: 去出口，见弗朗西斯，然后带领他到厨房。
    english: Go to the exit, meet Francis, and guide him to the kitchen
  - sentence: 在书架旁边见罗宾，跟着他，然后去厨房。
    english: Meet Robin at the bookcase, follow him, and go to the kitchen
  - sentence: 带领迈克尔从出口到出口。
    error: "1:1: “带领”需要另一个地方：我应该把他带领到哪里？他已经在出口了。"
  # --- relations decided by positions, and those the world cannot tell ---------------
  - sentence: 从书架上拿薯片左边的物体给我。
    english: Bring me the object at the left of the potato chips from the bookcase
  - sentence: 把书右边的杯子拿给我。
    english: Bring the cup at the right of the book to me
  - sentence: 从书架上拿在薯片左边的物体给我。
    english: Bring me the object at the left of the potato chips from the bookcase
  - sentence: 书在杯子左边。
    english: The book is at the left of the cup.
  - sentence: 杯子右边有一本书。
    english: There is a book at the right of the cup.
  - sentence: 从餐桌上拿最左边的物体给我。
    english: Bring me the left most object from the dining table
  - sentence: 从边桌上拿最右边的物体给我。
    english: Give me the right most object from the side table
  # kept as said (behind, under, above, on top of): the planner names them as what the
  # world cannot tell (tests/test_zh_gpsr.py)
  - sentence: 从储物桌上拿盘子后面的物体给我。
    english: Bring me the object behind the dish from the storage table
  - sentence: 从书架上拿碗下面的东西给我。
    english: Bring me the thing under the bowl from the bookcase
  - sentence: 从书架上拿碗上方的物体给我。
    english: Bring me the object above the bowl from the bookcase
  - sentence: 从储物桌上拿盘子顶上的物体给我。
    english: Bring me the object on top of the dish from the storage table
  - sentence: 在客厅里找到三个清洁用品。
    english: Locate three cleaning stuff in the living room
  # --- the generator's other forms ----------------------------------------------------
  - sentence: 你能把可乐拿给我吗？
    english: Could you bring the coke to me
  - sentence: 你可以请打开门吗？
    english: Could you please open the door
  - sentence: 你能打开门和冰箱吗？
    english: Could you open the door and the fridge
  - sentence: 对厨房里挥手的人回答一个问题。
    english: Answer a question to the person waving in the kitchen
  - sentence: 在书桌旁边见亚历克斯，然后带领她到出口。
    english: Meet Alex at the desk and guide her to the exit
  - sentence: 在书架旁边见罗宾，跟着他，然后带领他回去。
    english: Meet Robin at the bookcase, follow him, and guide him back
  - sentence: 去橱柜，找到面条，然后把它放在餐桌上。
    english: Go to the cupboard, find the noodles, and put it on the dining table
  - sentence: 告诉我厨房里有几个男人。
    english: Tell me how many people in the kitchen are men
  # 能不能…, 可不可以… (a request, as 你能…吗; 你 may be left out)
  - sentence: 能不能把可乐拿给我？
    english: Could you bring the coke to me
  - sentence: 你能不能打开门？
    english: Could you open the door
  - sentence: 可不可以请打开门？
    english: Could you please open the door
  - sentence: 你可不可以把可乐拿给我？
    english: Could you bring the coke to me
  - sentence: 能不能打开门和冰箱？
    english: Could you open the door and the fridge
  - sentence: 你能不能把可乐拿给我吗？
    error: "1:11: 这里不能用“吗”"
  # 给 whom after things joined after a verb; 什么都 after 和
  - sentence: 拿书和杯子给我。
    english: Fetch me the book and the cup.
  - sentence: 拿可乐和雪碧给吉姆。
    english: Fetch Jim the coke and the sprite.
  - sentence: 打开门和什么都放回去。
    english: Open the door and put everything back.
  - sentence: 拿起可乐和什么都放回去。
    english: Pick up the coke and put everything back.
  - sentence: 打开门和什么都放回去给我。
    error: "1:11: 这里的“给……”前面要有用“和”并列的东西"
  # a person owned by a place is at it (出口的人, 在出口的人: the person at the exit); parts
  # and terms keep their owner (厨房的门 the door of the kitchen, 吉姆的名字)
  - sentence: 找到出口的人。
    english: Find the person at the exit
  - sentence: 找到在出口的人。
    english: Find the person at the exit
  - sentence: 告诉我在出口的人的名字。
    english: Tell me the name of the person at the exit
  - sentence: 告诉我在出口的人的姿势。
    english: Tell me the pose of the person at the exit
  - sentence: 把可乐给出口的人。
    english: Give the coke to the person at the exit
  - sentence: 把可乐拿给书桌的人。
    english: Bring the coke to the person at the desk
  - sentence: 找到书桌的人，然后跟着他。
    english: Find the person at the desk and follow him
  - sentence: 对在出口的人说时间。
    english: Say the time to the person at the exit
  - sentence: 对在出口的挥手的人说时间。
    english: Say the time to the waving person at the exit
  - sentence: 把可乐拿给在书桌的人。
    english: Bring the coke to the person at the desk
  - sentence: 打开厨房的门。
    english: Open the door of the kitchen.
  - sentence: 告诉我吉姆的名字。
    english: Tell me the name of Jim
  - sentence: 你能吗？
    error: "1:3: 这里不能用“吗”"
