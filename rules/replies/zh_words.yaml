# The Chinese words of a world's things, for a plan said in Chinese (verbalise.py): a
# world's ids, sorts and colours (as world files write them) → Chinese, the measure word
# of a noun (its sort; "default" for the rest) and the counts in words. An id or sort not
# listed is said as it is written in the world file.
schema: 1
words:
  # rooms and doors
  living_room: 客厅
  dining_room: 餐厅
  kitchen: 厨房
  bedroom: 卧室
  bathroom: 浴室
  study: 书房
  corridor: 走廊
  hallway: 走廊
  kitchen_door: 厨房门
  door: 门
  # furniture
  table: 桌子
  side_table: 边桌
  desk: 书桌
  shelf: 架子
  bookshelf: 书架
  bookcase: 书架
  end_table: 茶几
  bed: 床
  sofa: 沙发
  couch: 沙发
  chair: 椅子
  cupboard: 橱柜
  cabinet: 柜子
  counter: 台面
  sink: 水槽
  fridge: 冰箱
  microwave: 微波炉
  kettle: 水壶
  # an appliance's parts and controls (examples/microwave, examples/kettle)
  microwave_door: 微波炉的门
  start_reheat_button: 开始键
  pause_cancel_button: 暂停键
  start_button: 开始键
  pause_button: 暂停键
  display: 显示屏
  kettle_lid: 水壶盖
  kettle_switch: 水壶开关
  switch: 开关
  board: 木板
  stand: 架子
  # things
  beer: 啤酒
  can: 罐子
  bottle: 瓶子
  cup: 杯子
  mug: 马克杯
  glass: 玻璃杯
  book: 书
  box: 盒子
  plate: 盘子
  bowl: 碗
  apple: 苹果
  orange: 橙子
  banana: 香蕉
  milk: 牛奶
  bread: 面包
  water: 水
  juice: 果汁
  coke: 可乐
  sprite: 雪碧
  sponge: 海绵
  # colours
  red: 红色的
  green: 绿色的
  blue: 蓝色的
  yellow: 黄色的
  white: 白色的
  black: 黑色的
  # sizes (substrate.yaml's too_large: "not small" is not_small)
  large: 大的
  medium: 中等大小的
  not_small: 不小的
  # people
  jim: 吉姆
  # verbs of a taught procedure's task (heat(milk1): 为加热牛奶做的计划)
  heat: 加热
  wash: 洗
  clean_up: 收拾
  # what a display shows (shows(D,S,F) in a world: display1 显示加热)
  heating: 加热
  # states, as "no action of mine makes the milk hot" says them (让牛奶变热)
  hot: 热
  cold: 冷
  warm: 温
  clean: 干净
  dirty: 脏
  full: 满
  empty: 空
classifiers:
  beer: 罐
  can: 个
  bottle: 个
  cup: 个
  book: 本
  default: 个
numbers:
  1: 一
  2: 两
  3: 三
  4: 四
  5: 五
  6: 六
  7: 七
  8: 八
  9: 九
  10: 十
