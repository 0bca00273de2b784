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
  # superlatives: ranked over the phrase's own things by the world's measures
  最重: heaviest
  最轻: lightest
  最大: biggest
  最小: smallest
  最细: thinnest

states:
  坐着: sitting
  站着: standing
  躺着: lying down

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
