# The paper's complex-task case study (section 6): you and your friend sit in the
# living room; two cans of beer are on the table in the dining room.
schema: 1
rooms: [living_room, dining_room, kitchen]
doors:
  - {between: [living_room, dining_room]}
  - {id: kitchen_door, between: [dining_room, kitchen], closed: true}
robot: {at: living_room, hands: 2}
user: {at: living_room}
people: [{id: jim, at: living_room}]
furniture:
  - {id: table1, sort: table, at: dining_room}
objects:
  - {id: beer1, sort: beer, size: small, on: table1}
  - {id: beer2, sort: beer, size: small, on: table1}
  - {id: fridge1, sort: fridge, size: large, at: kitchen}
