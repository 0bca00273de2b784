# The household substrate's actions as STRIPS, for `kejia macros learn`
# (planner/learn_model.py): the substrate's action model is household.pddl, read with
# unified-planning; this file says how its words are the substrate's words.
#   domain:     the PDDL domain, in the substrate's folder.
#   routes:     what stands for the domain's ";; ROUTES" marker: household.lp's goto as one
#               action (the export writes one per route of a world, its doors as
#               preconditions; a macro learned here leaves the doors to the planner).
#   predicates: PDDL predicate: {fluent: T} a fluent of the substrate (holds(T) in a
#               state), {static: T} a fact of the world, or {} nothing the substrate says
#               ($1, $2: the predicate's arguments).
#   actions:    substrate action: the PDDL actions it is, each with the PDDL parameters
#               that are the substrate action's arguments, in order; the others are bound
#               by the state it is done in (pick_up(O) is pick_up_on when O is on a place).
learning: 1
substrate: household
domain: household.pddl
routes: |
  (:action goto
    :parameters (?from - place ?to - place)
    :precondition (and (at-agent ?from) (not (= ?from ?to)))
    :effect (and (not (at-agent ?from)) (at-agent ?to)))
predicates:
  at-agent: {fluent: "at(agent,$1)"}
  in-room: {static: "room_of($1,$2)"}
  spot: {static: "spot_of($1,$2)"}
  connects: {static: "connects($1,$2,_)"}
  door-open: {fluent: "open($1)"}
  surface: {static: "surface($1)"}
  container: {static: "container($1)"}
  small: {static: "size($1,small)"}
  "on": {fluent: "on($1,$2)"}
  in: {fluent: "in($1,$2)"}
  at: {fluent: "at($1,$2)"}
  free: {fluent: handempty}          # derived: one free hand of one is no hand busy
  held: {fluent: "holding($1)"}
  in-hand: {fluent: "holding($1)"}
  person-at: {fluent: "at($1,$2)"}
  with: {fluent: "with($1,$2)"}
actions:
  goto: [{pddl: goto, arguments: [to]}]
  pick_up:
    - {pddl: pick_up_on, arguments: [o]}
    - {pddl: pick_up_in, arguments: [o]}
    - {pddl: pick_up_at, arguments: [o]}
  put_on: [{pddl: put_on, arguments: [o, p]}]
  put_in: [{pddl: put_in, arguments: [o, p]}]
  put_down: [{pddl: put_down, arguments: [o]}]
  hand_over: [{pddl: hand_over, arguments: [o, p]}]
  open: [{pddl: open, arguments: [d]}]
  close: [{pddl: close, arguments: [d]}]
