# An electric kettle (issue 12, the second appliance): in the kitchen a kettle stands on
# the counter — a container with a lid (its door: door_of) and a switch (control_of) —
# with a jug of water beside it; the user waits in the living room. What the switch does
# is not in this file: the robot learns it by reading manual.txt (dialogue.yaml).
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
  - {id: kettle1, sort: kettle, size: medium, on: counter1, container: true}
  - {id: kettle_lid, sort: door, size: large, on: kettle1}
  - {id: kettle_switch, sort: switch, size: large, on: kettle1}
  - {id: water1, sort: water, on: counter1}
facts: |
  door_of(kettle_lid,kettle1).
  control_of(kettle_switch,kettle1).
