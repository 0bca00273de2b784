# Breakfast with the microwave oven of the KeJia paper's last case study (issue 12). In the
# kitchen a microwave stands on the counter: a container with a door of its own, its
# "Start/Re-heat" and "Pause/Cancel" buttons and its display on top; milk and bread stand
# beside it. The user waits in the living room.
# What the buttons do is not in this file: it is taught in sentences (dialogue.yaml).
# The parts are named in `facts:` (rules/substrate/household/appliances.lp): door_of(D,M),
# the door of M; control_of(B,M), a control of M pressed as a button is; shows(D,S,F), the
# display D shows S while F holds (the planner predicts displays(D,S) from F; in kejia sim
# the display is lit from the simulated oven's own state and read back by its colour).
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
  - {id: microwave1, sort: microwave, size: medium, on: counter1, container: true}
  - {id: microwave_door, sort: door, size: large, on: microwave1}
  - {id: start_reheat_button, sort: start_button, size: large, on: microwave1}
  - {id: pause_cancel_button, sort: pause_button, size: large, on: microwave1}
  - {id: display1, sort: display, size: large, on: microwave1}
  # milk and bread are food: a rule taught for food applies to them
  - {id: milk1, sort: milk, category: food, on: counter1}
  - {id: bread1, sort: bread, category: food, on: counter1}
facts: |
  door_of(microwave_door,microwave1).
  control_of(start_reheat_button,microwave1).
  control_of(pause_cancel_button,microwave1).
  shows(display1,heating,heating(microwave1)).
