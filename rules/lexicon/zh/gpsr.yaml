# The RoboCup@home GPSR arena in Chinese (rules/lexicon/gpsr.yaml and descriptions.yaml
# have the English words these name): objects, categories, rooms and furniture, names,
# the verbs of the commands, superlatives (最重 heaviest: `ranks:` in the English entry)
# and poses said as states (坐着 sitting). Words only: the grammar is lsnl_zh.lark.
lexicon: 1
language: zh

nouns:
  # categories
  饮料: drink
  食物: food
  水果: fruit
  零食: snack
  餐具: tableware
  容器: container
  # objects
  清洁用品: cleaning stuff
  巧克力饮料: chocolate drink
  品客: pringles
  苹果: apple
  橙子: orange
  可乐: coke
  雪碧: sprite
  橙汁: orange juice
  葡萄汁: grape juice
  饼干: crackers
  薯片: potato chips
  麦片: cereal
  面条: noodles
  香肠: sausages
  海绵: sponge
  托盘: tray
  篮子: basket
  袋子: bag
  碗: bowl
  盘子: dish
  勺子: spoon
  叉子: fork
  刀: knife
  # rooms and places
  过道: corridor
  入口: entrance
  出口: exit
  床: bed
  边桌: side table
  书桌: desk
  餐桌: dining table
  沙发: couch
  茶几: end table
  书架: bookcase
  橱柜: cupboard
  储物桌: storage table
  水槽: sink
  柜台: counter
  洗碗机: dishwasher
  # people
  女孩: girl
  男孩: boy
  # what one tells (terms, not things): 说时间, 告诉我出口的人的名字, 讲一个笑话; 天 and
  # 星期 are what 星期几 asks (the day of the week), 时间 what 几点 asks
  名字: name
  时间: time
  笑话: joke
  天: day
  星期: week
  月份: month
  今天: today
  明天: tomorrow
  队伍: team
  国家: country
  性别: gender
  姿势: pose
  机构: affiliation
  问题: question

names:
  亚历克斯: Alex
  查理: Charlie
  伊丽莎白: Elizabeth
  弗朗西斯: Francis
  詹姆斯: James
  詹妮弗: Jennifer
  约翰: John
  琳达: Linda
  玛丽: Mary
  迈克尔: Michael
  帕特里夏: Patricia
  罗伯特: Robert
  罗宾: Robin
  斯凯勒: Skyler
  威廉: William

adjectives:
  # gender: 男性的人 (a male person); 女人, 女孩 are female people
  男性: male
  女性: female
  # superlatives: ranked over the phrase's own things by the world's measures
  最重: heaviest
  最轻: lightest
  最大: biggest
  最小: smallest
  最细: thinnest
  最左边: left most
  最右边: right most

states:
  坐着: sitting
  站着: standing
  躺着: lying down
  # gestures (descriptions.yaml): 挥手的人 (a person waving)
  挥手: waving
  挥着手: waving
  举起左臂: raising their left arm
  举着左臂: raising their left arm
  举起右臂: raising their right arm
  举着右臂: raising their right arm
  指向左边: pointing to the left
  指着左边: pointing to the left
  指向右边: pointing to the right
  指着右边: pointing to the right

verbs:
  告诉: tell
  说: say
  找到: find
  跟着: follow
  跟随: follow
  带领: guide
  引导: guide
  见: meet
  倒: pour
  # 把牛奶倒进碗里: pour the milk into the bowl (the object is the landmark of 'into')
  倒进: {verb: pour, object: into}
  倒入: {verb: pour, object: into}
  讲: tell
  说出: say
  # 介绍一下你自己 (tell something about yourself: 介绍 is the grammar's, as 给 is)
  介绍: tell
  回答: answer
  护送: escort
  领着: lead

# 薯片左边的东西 (the object at the left of the pringles): decided by the world's positions;
# 碗后面 (behind), 下面/下方 (under), 上方 (above) are kept as said, and the planner names
# them as what the world cannot tell (上面 is 'on', as 桌子上面)
locatives:
  左边: at the left of
  左侧: at the left of
  右边: at the right of
  右侧: at the right of
  上方: above
  顶上: on top of
  下方: under
