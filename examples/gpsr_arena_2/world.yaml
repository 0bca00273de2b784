# A second layout of the RoboCup@Home GPSR arena (`kejia bench gpsr-plan` runs on both):
# the rooms, furniture, people and objects of ../gpsr_arena, but the user in the bedroom,
# the robot in the kitchen, every person at a beacon or a placement (James in the middle of
# the kitchen), and each category of objects on another placement than its default one.
# Facts only, schema 1. A command's own information ("from the counter", "James at the
# desk") overrides these places, as in the first layout. Some people have a gender, pose or
# gesture; the others' are unknown (any description by them fits).
schema: 1
rooms: [corridor, bedroom, dining_room, living_room, kitchen]
doors:
  - {between: [corridor, bedroom]}
  - {between: [corridor, dining_room]}
  - {between: [corridor, living_room]}
  - {between: [corridor, kitchen]}
robot: {at: kitchen, hands: 2}
user: {at: bedroom}
people:
  - {id: alex, at: exit}
  - {id: charlie, at: couch, pose: sitting}
  - {id: elizabeth, at: bed, gender: female, pose: lying}
  - {id: francis, at: dishwasher}
  - {id: jennifer, at: entrance}
  - {id: linda, at: desk, gender: female, pose: sitting}
  - {id: mary, at: dining_table}
  - {id: patricia, at: end_table, gender: female}
  - {id: robin, at: sink}
  - {id: skyler, at: side_table}
  - {id: james, at: kitchen, gender: male, pose: standing, gesture: waving}
  - {id: john, at: bookcase}
  - {id: michael, at: counter}
  - {id: robert, at: cupboard}
  - {id: william, at: storage_table}
furniture:
  - {id: entrance, sort: entrance, surface: false, at: corridor}
  - {id: bed, sort: bed, surface: false, at: bedroom}
  - {id: side_table, sort: side_table, at: bedroom}
  - {id: desk, sort: desk, at: bedroom}
  - {id: dining_table, sort: dining_table, at: dining_room}
  - {id: exit, sort: exit, surface: false, at: living_room}
  - {id: couch, sort: couch, surface: false, at: living_room}
  - {id: end_table, sort: end_table, at: living_room}
  - {id: bookcase, sort: bookcase, at: living_room}
  - {id: cupboard, sort: cupboard, at: kitchen}
  - {id: storage_table, sort: storage_table, at: kitchen}
  - {id: sink, sort: sink, at: kitchen}
  - {id: counter, sort: counter, at: kitchen}
  - {id: dishwasher, sort: dishwasher, surface: false, at: kitchen}
objects:
  - {id: cloth, sort: cloth, category: cleaning_stuff, on: sink}
  - {id: scrubby, sort: scrubby, category: cleaning_stuff, on: sink}
  - {id: sponge, sort: sponge, category: cleaning_stuff, on: sink}
  - {id: cascade_pod, sort: cascade_pod, category: cleaning_stuff, on: sink}
  - {id: tray, sort: tray, category: container, on: dining_table}
  - {id: basket, sort: basket, category: container, on: dining_table, container: true}
  - {id: bag, sort: bag, category: container, on: dining_table, container: true}
  - {id: fork, sort: fork, category: cutlery, on: counter}
  - {id: knife, sort: knife, category: cutlery, on: counter}
  - {id: spoon, sort: spoon, category: cutlery, on: counter}
  - {id: chocolate_drink, sort: chocolate_drink, category: drink, on: end_table}
  - {id: coke, sort: coke, category: drink, on: end_table}
  - {id: grape_juice, sort: grape_juice, category: drink, on: end_table}
  - {id: orange_juice, sort: orange_juice, category: drink, on: end_table}
  - {id: sprite, sort: sprite, category: drink, on: end_table}
  - {id: cereal, sort: cereal, category: food, on: storage_table}
  - {id: noodles, sort: noodles, category: food, on: storage_table}
  - {id: sausages, sort: sausages, category: food, on: storage_table}
  - {id: apple, sort: apple, category: fruit, on: desk}
  - {id: orange, sort: orange, category: fruit, on: desk}
  - {id: paprika, sort: paprika, category: fruit, on: desk}
  - {id: pringles, sort: pringles, category: snack, on: side_table}
  - {id: crackers, sort: crackers, category: snack, on: side_table}
  - {id: potato_chips, sort: potato_chips, category: snack, on: side_table}
  - {id: dish, sort: dish, category: tableware, on: cupboard}
  - {id: bowl, sort: bowl, category: tableware, on: cupboard}
  - {id: cup, sort: cup, category: tableware, on: cupboard}
