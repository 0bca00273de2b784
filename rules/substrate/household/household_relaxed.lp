% The delete relaxation of household.lp: what could ever become true if no effect
% were ever undone (reach/1). Used only to prove a task impossible: when the goal is
% out of reach even here, no plan of any length exists. Preconditions that are
% constraints in household.lp are positive conditions here; constraints on states
% (norms such as "Nothing may fall.") are left out, which keeps the proof sound.
% forbidden/1 holds the actions a prohibition rules out at every step.
% Places are read on the grid of rooms (rplace/2: X could ever be in room R): a spot
% the robot can reach in a room, it can reach anywhere in it, so this over-approximates
% samelocation, and what is out of reach here is out of reach on the grid of places.

#program base.
reach(F) :- holds(F,0).
rplace(X,R) :- reach(at(X,P)), room_of(P,R), not fixed(X).
% A fixed thing (household.lp) stays where it is: nothing of it is reached but that
% (and its room, when the plan goes to it: a landmark).
rplace(O,R) :- reach(on(O,S)), located(S,R), not fixed(O).
rplace(O,R) :- reach(on(O,S)), object(S), rplace(S,R), not fixed(O).
rplace(O,R) :- reach(in(O,C)), located(C,R), not fixed(O).
rplace(O,R) :- reach(in(O,C)), object(C), rplace(C,R), not fixed(O).
rplace(O,R) :- landmark(O), place_of(O,R,0).
rplace(O,R) :- reach(holding(O)), rplace(agent,R).
rplace(O,R) :- reach(with(O,P)), rplace(P,R).
rplace(F,R) :- located(F,R).
rplace(R,R) :- room(R).
reach(samelocation(agent,Y)) :- rplace(agent,R), rplace(Y,R), Y != agent.
reach(samelocation(X,Y)) :- paired(X,Y), rplace(X,R), rplace(Y,R).
reach(samelocation(X,Y)) :- together, rplace(X,R), rplace(Y,R).
reach(handempty).
reach(closed(D)) :- door(D).

rplace(agent,R)     :- rplace(agent,Q), connects(D,Q,R), reach(open(D)).
reach(at(agent,S))  :- stand(S), room_of(S,R), rplace(agent,R).
reach(open(D))      :- door(D), rplace(agent,R), connects(D,R,_), not forbidden(open(D)).
reach(open(D))      :- door_of(D,M), reach(samelocation(agent,M)), not forbidden(open(D)).
reach(holding(O))   :- object(O), relevant(O), size(O,small), reach(samelocation(agent,O)),
                       not forbidden(pick_up(O)).      % relevant/1: household.lp
reach(at(O,S))      :- reach(holding(O)), reach(at(agent,S)), not forbidden(put_down(O)).
reach(on(O,S))      :- reach(holding(O)), surface(S), O != S, reach(samelocation(agent,S)),
                       not forbidden(put_on(O,S)).
reach(in(O,C))      :- reach(holding(O)), container(C), O != C, reach(samelocation(agent,C)),
                       not forbidden(put_in(O,C)).
reach(with(O,P))    :- reach(holding(O)), addressee(P), reach(samelocation(agent,P)),
                       not forbidden(hand_over(O,P)).
reach(delivered(O,P)) :- reach(with(O,P)).
reach(delivered(O,F)) :- reach(on(O,F)), located(F,_), not fixed(O).
reach(delivered(O,F)) :- reach(in(O,F)), located(F,_), not fixed(O).
reach(delivered(O,R)) :- rplace(O,R), object(O), room(R).
reach(pushed(B))    :- button(B), reach(samelocation(agent,B)), not forbidden(push(B)).
reach(pushed(B))    :- control_of(B,_), reach(samelocation(agent,B)), not forbidden(push(B)).
reach(looked(X))    :- looking, room_of(X,R), rplace(agent,R), not forbidden(look(X)).
reach(seen(O))      :- reach(looked(X)), room_of(X,R), rplace(O,R), O != agent.
reach(told(P,C))    :- addressee(P), topic(C), reach(samelocation(agent,P)),
                       not forbidden(tell(P,C)).
reach(answered(question,P)) :- asked, addressee(P), reach(samelocation(agent,P)),
                       not forbidden(answer(P)).
reach(at(P,S))      :- led(P), reach(samelocation(agent,P)), stand(S), room_of(S,R),
                       rplace(agent,R), not forbidden(accompany(P,S)).
reach(accompanied(P)) :- led(P), reach(samelocation(agent,P)).
reach(followed(P))  :- led(P), reach(samelocation(agent,P)), not forbidden(follow(P)).
% pouring (household.lp's pour block): holding it, where the receiving thing is
reach(poured(O,C))  :- pouring, reach(holding(O)), object(C), O != C,
                       reach(samelocation(agent,C)), not forbidden(pour(O,C)).
