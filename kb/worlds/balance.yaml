# The paper's causal-knowledge case study (section 6): a board lies across the edge
# of a stand; a red can stands on its sticking-out end, a green can on the other end
# as a counterweight. The task: put the green can on the table.
schema: 1
rooms: [living_room]
robot: {at: table1, hands: 1}      # at the table, the board within reach
user: {at: living_room}
furniture:
  - {id: table1, sort: table, at: living_room}
  - id: board1
    sort: board
    at: table1                 # lying on the table: reached from the table's place
    ends: [{id: end1, sticking_out: true}, {id: end2}]
objects:
  - {id: red_can, sort: can, color: red, on: end1}
  - {id: green_can, sort: can, color: green, on: end2}
