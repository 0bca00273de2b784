# The RoboCup@Home GPSR arena (Montreal 2018 test data), written from the entity lists in
# ../shared/gpsr/data (Locations.xml, Objects.xml, Names.xml; GPSRCmdGen, MIT). Facts only.
# The lists give no doors: every room opens onto the corridor. Beacons that are no
# placements (exit, couch, bed, …) have surface: false. Objects stand at their
# category's default location; where people are is not known (GPSR), except the user. A command's own
# information ("from the counter", "James at the desk") overrides these defaults.
# A few people have a gender or pose; the others' are unknown, and any description fits them.
schema: 1
rooms: [corridor, bedroom, dining_room, living_room, kitchen]
doors:
  - {between: [corridor, bedroom]}
  - {between: [corridor, dining_room]}
  - {between: [corridor, living_room]}
  - {between: [corridor, kitchen]}
robot: {at: corridor, hands: 2}
user: {at: living_room}
people:
  - {id: alex}
  - {id: charlie}
  - {id: elizabeth}
  - {id: francis}
  - {id: jennifer}
  - {id: linda}
  - {id: mary, gender: female}
  - {id: patricia}
  - {id: robin}
  - {id: skyler}
  - {id: james}
  - {id: john, gender: male}
  - {id: michael}
  - {id: robert}
  - {id: william, gender: male, pose: standing}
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
  - {id: cloth, sort: cloth, category: cleaning_stuff, on: side_table}
  - {id: scrubby, sort: scrubby, category: cleaning_stuff, on: side_table}
  - {id: sponge, sort: sponge, category: cleaning_stuff, on: side_table}
  - {id: cascade_pod, sort: cascade_pod, category: cleaning_stuff, on: side_table}
  - {id: tray, sort: tray, category: container, on: end_table}
  - {id: basket, sort: basket, category: container, on: end_table, container: true}
  - {id: bag, sort: bag, category: container, on: end_table, container: true}
  - {id: fork, sort: fork, category: cutlery, on: storage_table}
  - {id: knife, sort: knife, category: cutlery, on: storage_table}
  - {id: spoon, sort: spoon, category: cutlery, on: storage_table}
  - {id: chocolate_drink, sort: chocolate_drink, category: drink, on: counter}
  - {id: coke, sort: coke, category: drink, on: counter}
  - {id: grape_juice, sort: grape_juice, category: drink, on: counter}
  - {id: orange_juice, sort: orange_juice, category: drink, on: counter}
  - {id: sprite, sort: sprite, category: drink, on: counter}
  - {id: cereal, sort: cereal, category: food, on: cupboard}
  - {id: noodles, sort: noodles, category: food, on: cupboard}
  - {id: sausages, sort: sausages, category: food, on: cupboard}
  - {id: apple, sort: apple, category: fruit, on: bookcase}
  - {id: orange, sort: orange, category: fruit, on: bookcase}
  - {id: paprika, sort: paprika, category: fruit, on: bookcase}
  - {id: pringles, sort: pringles, category: snack, on: bookcase}
  - {id: crackers, sort: crackers, category: snack, on: bookcase}
  - {id: potato_chips, sort: potato_chips, category: snack, on: bookcase}
  - {id: dish, sort: dish, category: tableware, on: storage_table}
  - {id: bowl, sort: bowl, category: tableware, on: storage_table}
  - {id: cup, sort: cup, category: tableware, on: storage_table}
