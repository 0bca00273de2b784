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
  - pick_up
  - put_down
  - hand_over
# A goto of a macro opens the closed doors on its way (planner/hier_routes.py): the
# routes between rooms are computed over the door graph, connects(D,R1,R2), before
# planning; each closed door costs its opening, from a room it joins (room_of(S,R): the
# room of a spot), and a goto into that room unless the robot is in it already.
routes:
  connects: connects
  room_of: room_of
  open: open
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
          - holds(at(agent,A))
        pre:
          - handempty
          - not on(O,P)
          - not on(_,O)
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
      # a thing lying on another thing (a magazine on a book): lifted off where the
      # thing below stands; nothing may lie on O itself (pick_up forbids it)
      - method: from_thing
        where:
          - wanted(on(O,P))
          - surface(P)
          - size(O,small)
          - holds(on(O,X))
          - object(X)
          - holds(on(X,Y))
          - spot_of(Y,S)
          - spot_of(P,Q)
          - holds(at(agent,A))
        pre:
          - handempty
          - not on(O,P)
          - not on(_,O)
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
          - holds(at(agent,A))
        pre:
          - handempty
          - not on(O1,P1)
          - not on(O2,P2)
          - not on(_,O1)
          - not on(_,O2)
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
      # the same trip in the other orders (which thing is picked up, which put down
      # first): the macro level plans with the first of them, the order of the steps is
      # chosen afterwards among all four (planner/hier_order.py)
      - method: two_hands_last_first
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
          - holds(at(agent,A))
        pre:
          - handempty
          - not on(O1,P1)
          - not on(O2,P2)
          - not on(_,O1)
          - not on(_,O2)
        subtasks:
          - goto(S1)
          - pick_up(O1)
          - goto(S2)
          - pick_up(O2)
          - goto(Q2)
          - put_on(O2,P2)
          - goto(Q1)
          - put_on(O1,P1)
        effects:
          - on(O1,P1)
          - on(O2,P2)
          - at(agent,Q1)
        deletes:
          - on(O1,X1)
          - on(O2,X2)
          - at(agent,A)
      - method: two_hands_second_first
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
          - holds(at(agent,A))
        pre:
          - handempty
          - not on(O1,P1)
          - not on(O2,P2)
          - not on(_,O1)
          - not on(_,O2)
        subtasks:
          - goto(S2)
          - pick_up(O2)
          - goto(S1)
          - pick_up(O1)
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
      - method: two_hands_second_last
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
          - holds(at(agent,A))
        pre:
          - handempty
          - not on(O1,P1)
          - not on(O2,P2)
          - not on(_,O1)
          - not on(_,O2)
        subtasks:
          - goto(S2)
          - pick_up(O2)
          - goto(S1)
          - pick_up(O1)
          - goto(Q2)
          - put_on(O2,P2)
          - goto(Q1)
          - put_on(O1,P1)
        effects:
          - on(O1,P1)
          - on(O2,P2)
          - at(agent,Q1)
        deletes:
          - on(O1,X1)
          - on(O2,X2)
          - at(agent,A)

