% The substrate symbolic language of a household robot: primitive actions with
% preconditions, effects and inertia (after the paper's pick_up listing, section 3.2),
% in a choice-rule encoding for incremental planning with clingo's multi-shot solving:
%   state(t): what follows from the fluents at time t (where things are, samelocation,
%             handempty, closed); grounded for t = 0 and for every step;
%   step(t):  one action at step t, its preconditions at t-1, its effects and inertia.
% World facts come from the world file (kb/world.py); goals from the task sentence.
%
% The grid of places: a room (its middle, where people `at` a room stand), a piece of
% furniture or a board's end. A place's spot is where the robot stands to reach it: its
% own, or that of what it is part of (a board's end) or beside (beside(F,G): a board
% lying on the table). Things are together (samelocation) at the same spot; rooms and
% open doors decide which spots the robot can go to.

#program base.
room_of(R,R)  :- room(R).
room_of(F,R)  :- located(F,R).
spot_of(R,R)  :- room(R).
spot_of(F,F)  :- located(F,_), not endof(F,_), not beside(F,_).
spot_of(E,S)  :- endof(E,B), spot_of(B,S).
spot_of(F,S)  :- beside(F,G), spot_of(G,S).
stand(S)      :- spot_of(_,S).

% looking/0: the task needs something seen or looked at (a guard of look/1)
looking :- topic(how_many(_,_,_)).
looking :- about_person(_,_).
looking :- sought(_).                  % sought/1: what a task finds (from its goal)
about_person(name(Q),Q)    :- topic(name(Q)), person(Q).
about_person(gesture(Q),Q) :- topic(gesture(Q)), person(Q).
about_person(pose(Q),Q)    :- topic(pose(Q)), person(Q).
about_person(gender(Q),Q)  :- topic(gender(Q)), person(Q).

% Relevance: the things a request can need to act on (relevant/1). The goal and the
% taught rules name them (relevant/1 and everything/0, offered as substrate.yaml's
% `goals:` declare); here they are closed under what can be in the way. Every shortest
% plan acts only on relevant things: an action on another thing could be left out, and
% the plan without it would be valid and shorter. So plans are the same, and a thing
% that is neither relevant nor a place to put things (fixed/1) stays where it is at
% time 0: after time 0 nothing is grounded for it (the plan's states show it where it
% was: substrate.yaml's `unmoved`), unless the plan goes to it (landmark/1: it keeps its spot).
% A new action on things is offered for relevant ones (action(A) :- relevant(O), …);
% when it moves a thing some other thing is in the way of, add that closure here.
relevant(O) :- everything, object(O).
relevant(O) :- object(O), holds(holding(O),0).            % in a hand: to free it
relevant(O) :- object(O), holds(on(O,X),0), relevant(X), object(X).  % on top: moved first
relevant(O) :- object(O), holds(in(O,X),0), relevant(X), object(X).  % inside: moves along
relevant(O) :- object(O), holds(on(O,E),0), endof(E,_).   % a board's end has room for one
relevant(O) :- object(O), holds(with(O,_),0).             % moves with someone led away
carrier(C)  :- object(C), surface(C).                     % a tray, a basket: a place too
carrier(C)  :- object(C), container(C).
% A carrier pays off only with more things to move than hands; else carrying each is
% shorter (no pick up and put down of the carrier).
relevant(C) :- carrier(C), hands(N), #count{ O : relevant(O), object(O) } > N.
fixed(X)    :- object(X), not relevant(X), not carrier(X).
landmark(F) :- fixed(F), holds(on(O,F),0), relevant(O).   % "the book on the can"
landmark(F) :- fixed(F), holds(in(O,F),0), relevant(O).
landmark(B) :- fixed(B), button(B).                       % a button to push

action(goto(S))         :- stand(S).
action(pick_up(O))      :- object(O), relevant(O).
action(put_down(O))     :- object(O), relevant(O).
action(put_on(O,S))     :- object(O), relevant(O), surface(S), O != S.
action(put_in(O,C))     :- object(O), relevant(O), container(C), O != C.
addressee(P)            :- person(P).            % someone to hand to, tell, answer
addressee(P)            :- speaker(P).
visible(X)              :- object(X).            % what looking sees: things, people
visible(X)              :- addressee(X).
action(hand_over(O,P))  :- object(O), relevant(O), addressee(P).
action(open(D))         :- door(D).
action(close(D))        :- door(D).
action(push(B))         :- button(B).
action(look(X))         :- room_of(X,_), looking.
action(tell(P,C))       :- addressee(P), topic(C).   % topic/1: what the task wants told
action(answer(P))       :- addressee(P), asked.   % asked: the task wants a question answered
action(accompany(P,S))  :- led(P), stand(S).   % led(P): a task guides or follows P, to a place

#program state(t).
time(t).
% spot(X,S,t): X is at spot S; place_of(X,R,t): X is in room R.
spot(X,S,t) :- holds(at(X,P),t), spot_of(P,S).
spot(O,S,t) :- holds(on(O,F),t), spot_of(F,S).
spot(O,S,t) :- holds(on(O,F),t), object(F), spot(F,S,t).
spot(O,S,t) :- holds(in(O,C),t), spot_of(C,S).
spot(O,S,t) :- holds(in(O,C),t), object(C), spot(C,S,t).
spot(F,S,t) :- landmark(F), spot(F,S,0), t > 0.
spot(O,S,t) :- holds(holding(O),t), spot(agent,S,t).
spot(O,S,t) :- holds(with(O,P),t), spot(P,S,t).
spot(F,S,t) :- spot_of(F,S), not room(F).
place_of(X,R,t) :- spot(X,S,t), room_of(S,R).
% samelocation, the paper's built-in identifier: at the same spot, or X in the room Y.
% Grounded for every pair only at time 0 and not when planning (what is where now, for
% questions); else only for the agent and the pairs a goal names (paired/2), so
% unrelated things cost nothing. planning/0 is the planner's and the feasibility check's.
holds(samelocation(agent,Y),t) :- spot(agent,S,t), spot(Y,S,t), Y != agent.
holds(samelocation(X,Y),t) :- paired(X,Y), spot(X,S,t), spot(Y,S,t).
holds(samelocation(X,R),t) :- paired(X,R), room(R), place_of(X,R,t).
holds(samelocation(agent,R),t) :- room(R), place_of(agent,R,t).
holds(samelocation(X,Y),t) :- t = 0, not planning, spot(X,S,t), spot(Y,S,t), X != Y.
holds(samelocation(X,Y),t) :- together, spot(X,S,t), spot(Y,S,t), X != Y.
holds(samelocation(X,R),t) :- together, room(R), place_of(X,R,t), X != R.
holds(samelocation(X,R),t) :- t = 0, not planning, room(R), place_of(X,R,t), X != R.
holds(samelocation(R,X),t) :- t = 0, not planning, room(R), place_of(X,R,t), X != R.
% delivered(O,X): O in the hands of person X, on or in the furniture X, or left in room X.
holds(delivered(O,P),t) :- holds(with(O,P),t).
holds(delivered(O,F),t) :- holds(on(O,F),t), located(F,_).
holds(delivered(O,F),t) :- holds(in(O,F),t), located(F,_).
holds(delivered(O,R),t) :- place_of(O,R,t), object(O), room(R), not holds(holding(O),t).
% the rooms the agent can go to now: its own, and those behind open doors
open_to(R,t) :- holds(at(agent,X),t), room_of(X,R).
open_to(R,t) :- open_to(Q,t), connects(D,Q,R), holds(open(D),t).
% what is at a place, for looking at it (a board's end is part of the board)
at_place(O,X,t) :- looking, holds(on(O,X),t).
at_place(O,X,t) :- looking, holds(in(O,X),t).
at_place(O,X,t) :- looking, holds(at(O,X),t), not room(X), O != agent.
at_place(O,B,t) :- looking, holds(on(O,E),t), endof(E,B).
busy(t) :- holds(holding(O),t).
holds(handempty,t) :- not busy(t).
holds(closed(D),t) :- door(D), not holds(open(D),t).

#program step(t).
1 { occurs(A,t) : action(A) } 1.

% preconditions, on the state before the step
:- occurs(goto(S),t), holds(at(agent,S),t-1).
:- occurs(goto(S),t), room_of(S,R), not open_to(R,t-1).
:- occurs(pick_up(O),t), not size(O,small).
:- occurs(pick_up(O),t), holds(holding(O),t-1).
:- occurs(pick_up(O),t), not holds(samelocation(agent,O),t-1).
:- occurs(pick_up(O),t), holds(on(P,O),t-1).
:- occurs(pick_up(O),t), hands(N), #count{ P : holds(holding(P),t-1) } >= N.
:- occurs(put_down(O),t), not holds(holding(O),t-1).
:- occurs(put_on(O,S),t), not holds(holding(O),t-1).
:- occurs(put_on(O,S),t), not holds(samelocation(agent,S),t-1).
:- occurs(put_in(O,C),t), not holds(holding(O),t-1).
:- occurs(put_in(O,C),t), not holds(samelocation(agent,C),t-1).
:- occurs(hand_over(O,P),t), not holds(holding(O),t-1).
:- occurs(hand_over(O,P),t), not holds(samelocation(agent,P),t-1).
:- occurs(open(D),t), holds(open(D),t-1).
:- occurs(open(D),t), place_of(agent,R,t-1), not connects(D,R,_), not door_of(D,_).
:- occurs(close(D),t), not holds(open(D),t-1).
:- occurs(close(D),t), place_of(agent,R,t-1), not connects(D,R,_), not door_of(D,_).
% (door_of/2: an appliance's door, opened where the appliance is: appliances.lp)
:- occurs(push(B),t), not holds(samelocation(agent,B),t-1).
% looking at a place needs the agent at its spot; at a room, anywhere in it
:- occurs(look(X),t), not room(X), spot_of(X,S), not holds(at(agent,S),t-1).
:- occurs(look(X),t), room(X), not place_of(agent,X,t-1).

% speaking needs the listener there; telling what is perceived needs the looking first
:- occurs(tell(P,C),t), not holds(samelocation(agent,P),t-1).
:- occurs(tell(P,how_many(S,R,F)),t), not holds(looked(F),t-1).
:- occurs(tell(P,C),t), about_person(C,Q), not holds(seen(Q),t-1).
% what a task finds is found before anything is done with it ("find Mary and tell her …")
:- occurs(tell(P,_),t), sought(P), not holds(seen(P),t-1).
:- occurs(answer(P),t), sought(P), not holds(seen(P),t-1).
:- occurs(accompany(P,_),t), sought(P), not holds(seen(P),t-1).
:- occurs(pick_up(O),t), sought(O), not holds(seen(O),t-1).
:- occurs(hand_over(_,P),t), sought(P), not holds(seen(P),t-1).
:- occurs(answer(P),t), not holds(samelocation(agent,P),t-1).
:- occurs(accompany(P,S),t), not holds(samelocation(agent,P),t-1).
:- occurs(accompany(P,S),t), holds(at(P,S),t-1).
:- occurs(accompany(P,S),t), room_of(S,R), not open_to(R,t-1).

% effects
holds(told(P,C),t)     :- occurs(tell(P,C),t).
holds(answered(question,P),t) :- occurs(answer(P),t).
holds(at(agent,S),t)   :- occurs(goto(S),t).
holds(at(agent,S),t)   :- occurs(accompany(P,S),t).
holds(at(P,S),t)       :- occurs(accompany(P,S),t).
holds(accompanied(P),t) :- occurs(accompany(P,_),t).
holds(holding(O),t)    :- occurs(pick_up(O),t).
holds(at(O,S),t)       :- occurs(put_down(O),t), holds(at(agent,S),t-1).
holds(on(O,S),t)       :- occurs(put_on(O,S),t).
holds(in(O,C),t)       :- occurs(put_in(O,C),t).
holds(with(O,P),t)     :- occurs(hand_over(O,P),t).
holds(open(D),t)       :- occurs(open(D),t).
holds(pushed(B),t)     :- occurs(push(B),t).
holds(looked(X),t)     :- occurs(look(X),t).
holds(seen(O),t)       :- occurs(look(X),t), not room(X), at_place(O,X,t-1).
holds(seen(O),t)       :- occurs(look(R),t), room(R), place_of(O,R,t-1), visible(O).
holds(seen(O),t)       :- occurs(look(X),t), not room(X), fixed(O), at_place(O,X,0).
holds(seen(O),t)       :- occurs(look(R),t), room(R), fixed(O), place_of(O,R,0).

% what an action ends
ends(at(agent,R),t)  :- occurs(goto(_),t), holds(at(agent,R),t-1).
ends(at(agent,R),t)  :- occurs(accompany(_,_),t), holds(at(agent,R),t-1).
ends(at(P,R),t)      :- occurs(accompany(P,_),t), holds(at(P,R),t-1).
ends(on(O,S),t)      :- occurs(pick_up(O),t), holds(on(O,S),t-1).
ends(in(O,C),t)      :- occurs(pick_up(O),t), holds(in(O,C),t-1).
ends(at(O,R),t)      :- occurs(pick_up(O),t), holds(at(O,R),t-1).
ends(with(O,P),t)    :- occurs(pick_up(O),t), holds(with(O,P),t-1).
ends(holding(O),t)   :- occurs(put_down(O),t).
ends(holding(O),t)   :- occurs(put_on(O,_),t).
ends(holding(O),t)   :- occurs(put_in(O,_),t).
ends(holding(O),t)   :- occurs(hand_over(O,_),t).
ends(open(D),t)      :- occurs(close(D),t).

% inertia: a fluent that no action ends goes on holding; a fixed thing's place is not
% carried from step to step (nothing can end it): the planner shows it where it was at
% time 0 in every state (substrate.yaml's `unmoved`).
% (A fixed/1 in a rule's body that concludes on, in, holding or with would tie fixed/1
% to relevant/1 when the grounder orders the rules: those read holds(_,0), and the
% grounder does not know t > 0.)
holds(at(X,R),t)    :- holds(at(X,R),t-1),    not ends(at(X,R),t), not fixed(X).
holds(on(O,S),t)    :- holds(on(O,S),t-1),    not ends(on(O,S),t), not fixed(O).
holds(in(O,C),t)    :- holds(in(O,C),t-1),    not ends(in(O,C),t), not fixed(O).
holds(holding(O),t) :- holds(holding(O),t-1), not ends(holding(O),t).
holds(with(O,P),t)  :- holds(with(O,P),t-1),  not ends(with(O,P),t).
holds(open(D),t)    :- holds(open(D),t-1),    not ends(open(D),t).
holds(pushed(B),t)  :- holds(pushed(B),t-1).
holds(told(P,C),t)  :- holds(told(P,C),t-1).
holds(answered(Q,P),t) :- holds(answered(Q,P),t-1).
holds(accompanied(P),t) :- holds(accompanied(P),t-1).
holds(looked(X),t)  :- holds(looked(X),t-1).
holds(seen(O),t)    :- holds(seen(O),t-1).

% Among the shortest plans, prefer putting things on surfaces to leaving them on the
% floor or in someone's hands the task did not name, going to rooms (opening a door,
% speaking to someone there) to going to a piece of furniture, and looking at a place
% to looking round a whole room ("Navigate to the sink, find the drink": go, then look
% there); low priorities, so they never make a plan longer.
#minimize { 2@1,O,t : occurs(put_down(O),t) ;
            3@1,O,P,t : occurs(hand_over(O,P),t), not recipient(P) ;
            1@0,S,t : occurs(goto(S),t), not room(S) ;
            1@-1,X,t : occurs(look(X),t), room(X) }.

#program state(t).
% An end of a board has room for one thing.
:- holds(on(O1,E),t), holds(on(O2,E),t), endof(E,_), O1 < O2.

% --- Following (GPSR "follow her", issue 9) ------------------------------------------
% The robot keeps with the person wherever they walk. Where that is nobody knows
% beforehand, so both end `away`: a spot in no room, from where the robot finds its way
% to any room ("…, follow him, and go to the kitchen"); "guide him back" (accompany)
% brings the person to a known place again. Not a place to go to: no goto(away).
#program base.
action(follow(P)) :- led(P).

#program state(t).
spot(X,away,t) :- holds(at(X,away),t).
open_to(R,t)   :- holds(at(agent,away),t), room(R).

#program step(t).
:- occurs(follow(P),t), not holds(samelocation(agent,P),t-1).
:- occurs(follow(P),t), sought(P), not holds(seen(P),t-1).
:- occurs(open(D),t), holds(at(agent,away),t-1).     % no door known to be near
:- occurs(close(D),t), holds(at(agent,away),t-1).
holds(at(agent,away),t) :- occurs(follow(P),t).
holds(at(P,away),t)     :- occurs(follow(P),t).
holds(followed(P),t)    :- occurs(follow(P),t).
ends(at(agent,S),t)     :- occurs(follow(_),t), holds(at(agent,S),t-1), S != away.
ends(at(P,S),t)         :- occurs(follow(P),t), holds(at(P,S),t-1), S != away.
holds(followed(P),t)    :- holds(followed(P),t-1).
% Leading someone is for guiding tasks: where going alone would do, go alone; where a
% room is the destination, lead them into the room, not to a piece of furniture in it.
#minimize { 1@1,P,S,t : occurs(accompany(P,S),t) ;
            1@0,P,S,t : occurs(accompany(P,S),t), not room(S) }.

% --- People by gesture, pose and gender (GPSR Categories II and III, issue 9) ---------
% A world may state them (`gesture: waving` gives waving(P) and stated(P,gesture)).
% What it does not state is unknown, and a description by it fits the person (open
% world): "a person waving" may be anyone whose gesture nobody has said; a person the
% world says is sitting is not standing. "Pointing" is any of the pointing gestures.
#program base.
waving(P)            :- person(P), not stated(P,gesture).
raising_left_arm(P)  :- person(P), not stated(P,gesture).
raising_right_arm(P) :- person(P), not stated(P,gesture).
pointing_left(P)     :- person(P), not stated(P,gesture).
pointing_right(P)    :- person(P), not stated(P,gesture).
pointing(P)          :- person(P), not stated(P,gesture).
pointing(P)          :- pointing_left(P).
pointing(P)          :- pointing_right(P).
sitting(P)           :- person(P), not stated(P,pose).
standing(P)          :- person(P), not stated(P,pose).
lying(P)             :- person(P), not stated(P,pose).
male(P)              :- person(P), not stated(P,gender).
female(P)            :- person(P), not stated(P,gender).

% Learning a person's name, gender or pose needs the robot with them: looking at the
% place they are at, from there (faced/1), not at their room from afar.
#program step(t).
holds(faced(Q),t) :- occurs(look(X),t), person(Q), holds(at(Q,X),t-1), holds(at(agent,X),t-1).
holds(faced(Q),t) :- holds(faced(Q),t-1).
:- occurs(tell(P,C),t), about_person(C,Q), not holds(faced(Q),t-1).
% Telling which thing it is ("Tell me what's the heaviest object on the bookcase") is
% telling what was seen: the thing is looked at first, at the furniture it stands on
% (ranking or counting needs a close look, as how_many does), not across the room.
#program base.
looking :- topic(O), object(O).
#program step(t).
:- occurs(tell(P,O),t), object(O), not holds(seen(O),t-1).
:- occurs(tell(P,O),t), object(O), spot(O,S,t-1), not room(S), not holds(looked(S),t-1).
:- occurs(tell(P,O),t), fixed(O), spot(O,S,0), not room(S), not holds(looked(S),t-1).

% Pouring ("Pour some cereals into the bowl"): holding what is poured, at the thing it is
% poured into; the contents go in (poured/2), what held them stays in the robot's hand.
#program base.
action(pour(O,C))      :- object(O), relevant(O), object(C), relevant(C), O != C, pouring.
#program step(t).
:- occurs(pour(O,C),t), not holds(holding(O),t-1).
:- occurs(pour(O,C),t), not holds(samelocation(agent,C),t-1).
holds(poured(O,C),t)   :- occurs(pour(O,C),t).
holds(poured(O,C),t)   :- holds(poured(O,C),t-1).

% Where the world gives positions along a piece of furniture (measure(O,position,N)),
% "the object at the left of the pringles" is decided at time 0: the next thing to its
% left on the same place. Above, under, behind are not recorded by any world.
#program state(t).
row_left(X,Y,t) :- t = 0, measure(X,position,P), measure(Y,position,Q), P < Q, X != Y,
                    spot(X,S,t), spot(Y,S,t), not room(S).
row_gap(X,Y,t) :- row_left(X,Z,t), row_left(Z,Y,t).
holds(left_of(X,Y),t)  :- row_left(X,Y,t), not row_gap(X,Y,t).
holds(right_of(Y,X),t) :- row_left(X,Y,t), not row_gap(X,Y,t).
