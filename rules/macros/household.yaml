# Written macro-actions of the household robot (the paper's relevant-object macros), in
# the HTN vocabulary of MACROS_SCHEMA.md: a task, its methods, each an ordered list of
# primitive subtasks of rules/substrate/household with where it applies (`where`), what
# must hold before (`pre`), what it achieves (`effects`) and what stops holding (`deletes`).
# The hierarchical planner (planner/hierarchical.py) plans with these and the primitives,
# then refines each macro step into its subtasks (README: "Macros and hierarchical
# planning"). Besides static predicates and holds(F), `where` reads:
#   - wanted(F): F is a fluent the task's goal names (or one that makes such a fluent
#     hold: on(O,P) for delivered(O,P)); it keeps the macros to what the goal is about;
#   - the substrate's state predicates in the state before (open_to(R): the robot can go
#     to room R now), written without their time argument.
macros: 1
substrate: household
# Beside the macros, the macro level plans with these primitives (optional key; default:
# every action of the substrate). What the tasks below do not cover is planned flat.
primitives:
  - goto
  - open
  - close
  - pick_up
  - put_down
  - hand_over
tasks:
  - task: fetch
    parameters: [O, P]
    description: take O from where it is to the surface P and put it there
    origin: written
    methods:
      - method: from_surface
        where:
          - wanted(on(O,P))
          - surface(P)
          - size(O,small)
          - holds(on(O,X))
          - spot_of(X,S)
          - spot_of(P,Q)
          - room_of(S,R1)
          - room_of(Q,R2)
          - open_to(R1)
          - open_to(R2)
          - holds(at(agent,A))
        pre:
          - handempty
          - not on(O,P)
        subtasks:
          - goto(S)
          - pick_up(O)
          - goto(Q)
          - put_on(O,P)
        effects:
          - on(O,P)
          - at(agent,Q)
        deletes:
          - on(O,X)
          - at(agent,A)
      - method: from_container
        where:
          - wanted(on(O,P))
          - surface(P)
          - size(O,small)
          - holds(in(O,X))
          - spot_of(X,S)
          - spot_of(P,Q)
          - room_of(S,R1)
          - room_of(Q,R2)
          - open_to(R1)
          - open_to(R2)
          - holds(at(agent,A))
        pre:
          - handempty
        subtasks:
          - goto(S)
          - pick_up(O)
          - goto(Q)
          - put_on(O,P)
        effects:
          - on(O,P)
          - at(agent,Q)
        deletes:
          - in(O,X)
          - at(agent,A)

  - task: stow
    parameters: [O, C]
    description: take O from where it is and put it into the container C
    origin: written
    methods:
      - method: from_surface
        where:
          - wanted(in(O,C))
          - container(C)
          - size(O,small)
          - holds(on(O,X))
          - spot_of(X,S)
          - spot_of(C,Q)
          - room_of(S,R1)
          - room_of(Q,R2)
          - open_to(R1)
          - open_to(R2)
          - holds(at(agent,A))
        pre:
          - handempty
        subtasks:
          - goto(S)
          - pick_up(O)
          - goto(Q)
          - put_in(O,C)
        effects:
          - in(O,C)
          - at(agent,Q)
        deletes:
          - on(O,X)
          - at(agent,A)

  - task: carry_two
    parameters: [O1, P1, O2, P2]
    description: with two hands, take O1 and O2 in one trip, O1 to P1 and O2 to P2
    origin: written
    methods:
      - method: two_hands
        where:
          - hands(N)
          - N >= 2
          - wanted(on(O1,P1))
          - wanted(on(O2,P2))
          - O1 < O2
          - size(O1,small)
          - size(O2,small)
          - holds(on(O1,X1))
          - holds(on(O2,X2))
          - spot_of(X1,S1)
          - spot_of(X2,S2)
          - spot_of(P1,Q1)
          - spot_of(P2,Q2)
          - room_of(S1,R1)
          - room_of(S2,R2)
          - room_of(Q1,R3)
          - room_of(Q2,R4)
          - open_to(R1)
          - open_to(R2)
          - open_to(R3)
          - open_to(R4)
          - holds(at(agent,A))
        pre:
          - handempty
          - not on(O1,P1)
          - not on(O2,P2)
        subtasks:
          - goto(S1)
          - pick_up(O1)
          - goto(S2)
          - pick_up(O2)
          - goto(Q1)
          - put_on(O1,P1)
          - goto(Q2)
          - put_on(O2,P2)
        effects:
          - on(O1,P1)
          - on(O2,P2)
          - at(agent,Q2)
        deletes:
          - on(O1,X1)
          - on(O2,X2)
          - at(agent,A)

  - task: open_door
    parameters: [D]
    description: go to a room the door D leads out of and open D
    origin: written
    methods:
      - method: from_side
        where:
          - connects(D,R,_)
          - open_to(R)
          - holds(at(agent,A))
        pre:
          - closed(D)
        subtasks:
          - goto(R)
          - open(D)
        effects:
          - open(D)
          - at(agent,R)
        deletes:
          - at(agent,A)

  - task: go_through
    parameters: [D, R]
    description: open the door D from where the robot is and go into the room R behind it
    origin: written
    methods:
      - method: open_and_go
        where:
          - connects(D,Q,R)
          - holds(at(agent,A))
          - room_of(A,Q)
        pre:
          - closed(D)
        subtasks:
          - open(D)
          - goto(R)
        effects:
          - open(D)
          - at(agent,R)
        deletes:
          - at(agent,A)
