# The dimensions and layout rules of the pybullet scene (sim_bridge/): every number the
# scene uses is here, none in code. Lengths in metres, masses in kg, colours RGBA 0..1.
# A world file (schema 1) says what is where; this file says how big things are and how
# rooms, furniture, people and things are laid out from it. Keys are checked.
sim: 1
substrate: household     # the substrate whose actions the scene simulates (also: rule folders skip this file)

physics:                  # fixed step and solver iterations: runs are deterministic
  time_step: 0.004166667  # 1/240 s
  solver_iterations: 50
  gravity: -9.81
  rest_speed: 0.005       # m/s (and rad/s): below this every body counts as at rest
  rest_steps: 24          # ... for this many steps in a row
  settle_max_steps: 1440  # 6 s of simulated time at most, then the state is read as it is

room:
  size: 5.0               # a room is a square on a grid; a door joins rooms on neighbouring cells
  wall_height: 1.0
  wall_thickness: 0.1
  slots: [0.25, 0.75]     # furniture stands along each wall at these fractions of its length
  slot_depth_gap: 0.05    # between a piece of furniture and its wall

door:
  width: 1.0              # the passage in the wall
  thickness: 0.05
  height: 0.95

robot:
  radius: 0.25            # the base, a cylinder
  height: 1.2
  reach: 1.2              # from the base's axis to what a hand can take or put (m, in the plane)
  reach_low: 0.0          # a hand reaches heights from here ...
  reach_high: 1.5         # ... to here
  max_grasp: 0.14         # the widest thing a hand closes on (its smaller horizontal side)
  stand_gap: 0.15         # between the base and the furniture it stands at
  carry_height: 1.35      # above every top and what stands on it: carried things pass over them
  carry_offsets: [[0.4, 0.15], [0.4, -0.15]]  # forward, left of the base axis, per hand
  move_step: 0.1          # a goto moves the base by at most this much per check
  lift: 0.1               # a pick_up lifts the thing this high before carrying it
  place_clearance: 0.01   # a thing is released this far above where it will rest
  grasp_force: 200        # the fixed constraint's maximum force (N)
  held_tolerance: 0.05    # a thing farther than this from its hand has slipped

person:
  radius: 0.2
  height: 1.7
  beside: 0.7             # a person at a piece of furniture stands this far beside its stand point
  spacing: 0.6            # people at the same place stand this far apart
  hand: [0.3, 0.0, 1.0]   # forward, left, up: where a handed-over thing is held
  hand_spacing: 0.12      # a second thing handed over is held this far beside the first
  in_room_offset: [0.8, 0.0]  # a person at a room stands this far from its middle

observe:                  # reading the symbolic state back from geometry
  at_tolerance: 0.3       # the robot or a person this near a place's stand point is at it
  floor_near: 1.2         # a thing on the floor this near a stand point is at that place
  floor_height: 0.02      # a thing whose bottom is this low is on the floor
  contact_margin: 0.01    # a thing touching a body from above rests on it
  observed: [at, on, in, holding, with, open, pushed, fallen, displays]   # the fluents compared
  predicted_as: {falling: fallen}   # a taught fluent the observation calls by its name

board:                    # a furniture with ends: a plank lying on the furniture it is at
  length: 0.8
  width: 0.16
  thickness: 0.02
  mass: 0.3
  overhang: 0.35          # how far the sticking-out end reaches past its host's edge
  end_length: 0.2         # each end is a region of this length at an end of the plank
  inset: 0.02             # between the plank and its host's front edge (the robot's side)
  friction: 0.8
  color: [0.6, 0.4, 0.2, 1]

furniture:                # by sort; default for any other sort: [width, depth, height]
  default: {size: [0.8, 0.6, 0.75]}
  table: {size: [1.2, 0.8, 0.75]}
  dining_table: {size: [1.4, 0.9, 0.75]}
  bookcase: {size: [0.9, 0.4, 1.0]}
  shelf: {size: [0.9, 0.4, 1.0]}
  counter: {size: [1.2, 0.6, 0.9]}
  sink: {size: [0.8, 0.6, 0.9]}
  cupboard: {size: [0.9, 0.5, 0.9]}
  fridge: {size: [0.7, 0.7, 1.2]}
  couch: {size: [1.4, 0.8, 0.45]}
  bed: {size: [1.4, 2.0, 0.5]}
  dishwasher: {size: [0.6, 0.6, 0.85]}
  beacon: {size: [0.3, 0.3, 0.05]}   # surface: false with no size of its own (exit, entrance)
  container_wall: 0.02    # an open box's wall and floor
  friction: 0.8
  color: [0.75, 0.7, 0.6, 1]
  beacons: [exit, entrance]          # sorts laid flat on the floor as markers

things:                   # by size (the world's size:), [width, depth, height]; mass
  small: {size: [0.066, 0.066, 0.12], mass: 0.3}
  medium: {size: [0.3, 0.3, 0.3], mass: 2.0}
  large: {size: [0.6, 0.6, 1.2], mass: 40.0}
  container: {size: [0.2, 0.14, 0.1], mass: 0.3}   # a small thing with container: true (a basket)
  container_wall: 0.005
  friction: 0.8
  spacing: 0.04           # between things put on the same surface

colors:
  default: [0.5, 0.5, 0.5, 1]
  red: [0.85, 0.1, 0.1, 1]
  green: [0.1, 0.7, 0.2, 1]
  blue: [0.1, 0.3, 0.85, 1]
  yellow: [0.95, 0.85, 0.1, 1]
  white: [0.95, 0.95, 0.95, 1]
  black: [0.1, 0.1, 0.1, 1]
  orange: [1.0, 0.55, 0.0, 1]
  brown: [0.5, 0.3, 0.1, 1]
  purple: [0.5, 0.2, 0.6, 1]
  pink: [1.0, 0.6, 0.75, 1]
  grey: [0.5, 0.5, 0.5, 1]
  gray: [0.5, 0.5, 0.5, 1]
  wall: [0.9, 0.9, 0.85, 1]
  door: [0.55, 0.35, 0.2, 1]
  robot: [0.2, 0.2, 0.25, 1]
  person: [0.9, 0.75, 0.6, 1]

button:                   # objects of these sorts are buttons: fixed caps that can be pressed
  sorts: [button]
  size: [0.06, 0.06, 0.03]  # the cap, [width, depth, height]
  travel: 0.015           # the cap stands this far above its support; a press closes the gap
                          # and it stays down (pushed)
  color: [0.85, 0.1, 0.1, 1]

appliance:                # a container with a door of its own (door_of(D,M) in the world's facts)
  door_thickness: 0.01    # its door: a slab across the open top, hinged at the back edge;
                          # open, it stands upright behind the back wall
  door_gap: 0.001         # between the appliance and its door or a part against its front
  display_size: [0.08, 0.01, 0.05]  # a display (a part neither door nor control), [width, depth, height]
  display_color: [0.1, 0.1, 0.1, 1]  # dark: it shows nothing
  # The simulated appliance's own state machine. Its state is a set of fluents of it
  # (heating(M)); a press of one of its controls changes it, by the control's sort (the
  # world's `sort:`): `starts` or `stops` a state, `when_closed`: only while its door is
  # closed. Opening its door ends the states of `door_stops`. What a display shows comes
  # from the world's facts shows(D,S,F): display D shows S while the state F holds, lit in
  # the colour of S below; the observation reads that colour back as displays(D,S).
  controls:
    start_button: {starts: heating, when_closed: true}
    pause_button: {stops: heating}
  door_stops: [heating]
  display_colors:
    heating: [0.15, 0.9, 0.3, 1]
  panel_height: 0.5       # controls and displays stand in a row against the front (the robot's
                          # side), at this fraction of its height

camera:                   # kejia sim --snapshots DIR: a PNG after each step (TinyRenderer)
  width: 480              # pixels
  height: 360
  fov: 50                 # vertical field of view, degrees
  near: 0.05
  far: 30.0
  look_ahead: 0.6         # the point looked at: this far ahead of the robot's base ...
  look_height: 0.4        # ... at this height
  distance: 2.7           # the camera this far from that point ...
  yaw: -125               # ... turned this many degrees from the robot's heading ...
  pitch: -55              # ... and looking down this many degrees
  light: [1.0, 1.0, 3.0]  # the direction the light comes from
  shadows: true

monitor:                  # execution monitoring (sim_bridge/monitor.py)
  # what a failed step teaches the replanning, as a sentence: {0} is the action's first
  # argument in words (its id with spaces). A door that did not open is not opened again.
  learned:
    open: "Do not open the {0}."
