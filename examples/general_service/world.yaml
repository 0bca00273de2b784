# The paper's general-purpose-service case study (section 6): an underspecified
# request ("Bring me the can." with a red and a green can) and an unachievable one
# ("Give Jim the fridge.").
schema: 1
rooms: [living_room, kitchen]
doors:
  - {between: [living_room, kitchen]}
robot: {at: living_room, hands: 2}
user: {at: living_room}
people: [{id: jim, at: living_room}]
furniture:
  - {id: counter1, sort: counter, at: kitchen}
objects:
  - {id: can1, sort: can, color: red, size: small, on: counter1}
  - {id: can2, sort: can, color: green, size: small, on: counter1}
  - {id: fridge1, sort: fridge, size: large, at: kitchen}
