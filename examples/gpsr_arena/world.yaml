# The RoboCup@Home GPSR arena (Montreal 2018 test data), written from the entity lists in
# ../shared/gpsr/data (Locations.xml, Objects.xml, Names.xml; GPSRCmdGen, MIT). Facts only.
# The lists give no doors: every room opens onto the corridor. Beacons that are no
# placements (exit, couch, bed, …) have surface: false. Objects stand at their
# category's default location; where people are is not known (GPSR), except the user. A command's own
# information ("from the counter", "James at the desk") overrides these defaults.
# A few people have a gender or pose; the others' are unknown, and any description fits them.
# Measures (weight g, volume ml, width mm, position mm from the left of the placement)
# are our own estimates for the superlatives ("the heaviest", "the left most"): the GPSR
# object lists give names and categories only. No two things on a placement tie.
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
  - {id: cloth, sort: cloth, category: cleaning_stuff, on: side_table,
     weight: 50, volume: 300, width: 150, position: 100}
  - {id: scrubby, sort: scrubby, category: cleaning_stuff, on: side_table,
     weight: 20, volume: 150, width: 90, position: 250}
  - {id: sponge, sort: sponge, category: cleaning_stuff, on: side_table,
     weight: 15, volume: 200, width: 70, position: 400}
  - {id: cascade_pod, sort: cascade_pod, category: cleaning_stuff, on: side_table,
     weight: 25, volume: 30, width: 40, position: 550}
  - {id: tray, sort: tray, category: container, on: end_table,
     weight: 800, volume: 4000, width: 350, position: 100}
  - {id: basket, sort: basket, category: container, on: end_table, container: true,
     weight: 600, volume: 12000, width: 300, position: 250}
  - {id: bag, sort: bag, category: container, on: end_table, container: true,
     weight: 100, volume: 8000, width: 250, position: 400}
  - {id: fork, sort: fork, category: cutlery, on: storage_table,
     weight: 40, volume: 20, width: 25, position: 100}
  - {id: knife, sort: knife, category: cutlery, on: storage_table,
     weight: 60, volume: 30, width: 20, position: 250}
  - {id: spoon, sort: spoon, category: cutlery, on: storage_table,
     weight: 45, volume: 25, width: 35, position: 400}
  - {id: chocolate_drink, sort: chocolate_drink, category: drink, on: counter,
     weight: 400, volume: 375, width: 65, position: 100}
  - {id: coke, sort: coke, category: drink, on: counter,
     weight: 390, volume: 355, width: 66, position: 250}
  - {id: grape_juice, sort: grape_juice, category: drink, on: counter,
     weight: 1100, volume: 1000, width: 95, position: 400}
  - {id: orange_juice, sort: orange_juice, category: drink, on: counter,
     weight: 1050, volume: 1010, width: 90, position: 550}
  - {id: sprite, sort: sprite, category: drink, on: counter,
     weight: 540, volume: 500, width: 70, position: 700}
  - {id: cereal, sort: cereal, category: food, on: cupboard,
     weight: 500, volume: 3500, width: 72, position: 100}
  - {id: noodles, sort: noodles, category: food, on: cupboard,
     weight: 90, volume: 400, width: 100, position: 250}
  - {id: sausages, sort: sausages, category: food, on: cupboard,
     weight: 250, volume: 300, width: 60, position: 400}
  - {id: apple, sort: apple, category: fruit, on: bookcase,
     weight: 180, volume: 250, width: 76, position: 100}
  - {id: orange, sort: orange, category: fruit, on: bookcase,
     weight: 200, volume: 260, width: 80, position: 250}
  - {id: paprika, sort: paprika, category: fruit, on: bookcase,
     weight: 150, volume: 300, width: 85, position: 400}
  - {id: pringles, sort: pringles, category: snack, on: bookcase,
     weight: 190, volume: 700, width: 78, position: 550}
  - {id: crackers, sort: crackers, category: snack, on: bookcase,
     weight: 250, volume: 900, width: 55, position: 700}
  - {id: potato_chips, sort: potato_chips, category: snack, on: bookcase,
     weight: 160, volume: 1500, width: 180, position: 850}
  - {id: dish, sort: dish, category: tableware, on: storage_table,
     weight: 450, volume: 600, width: 260, position: 550}
  - {id: bowl, sort: bowl, category: tableware, on: storage_table,
     weight: 300, volume: 700, width: 160, position: 700}
  - {id: cup, sort: cup, category: tableware, on: storage_table,
     weight: 250, volume: 320, width: 86, position: 850}
