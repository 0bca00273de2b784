# RoboCup@home GPSR commands in Chinese (the English: tests/golden/gpsr*.yaml), with the
# arena's words in rules/lexicon/zh/gpsr.yaml: counting (告诉我…有几个…), superlatives
# (最重的, 最大的: ranked over the phrase's own things), what is (…是什么), the place said before
# the verb (在厨房里找到…), people by pose (坐着的人), meet, follow, guide (back).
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
