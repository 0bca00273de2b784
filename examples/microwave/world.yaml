# A button to press (issue 11): a microwave on the kitchen counter with its start button on
# top; a cup on the living-room table. The bridge builds the button as a cap that a press
# pushes down (kejia sim --fault ignore:start_button: a press that does not take once).
schema: 1
rooms: [living_room, kitchen]
doors:
  - {between: [living_room, kitchen]}
robot: {at: living_room, hands: 1}
user: {at: living_room}
furniture:
  - {id: table1, sort: table, at: living_room}
  - {id: counter1, sort: counter, at: kitchen}
objects:
  - {id: microwave1, sort: microwave, size: medium, on: counter1}
  - {id: start_button, sort: button, on: microwave1}
  - {id: cup1, sort: cup, color: white, on: table1}
