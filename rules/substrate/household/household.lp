% The substrate symbolic language of a household robot: primitive actions with
% preconditions, effects and inertia (after the paper's pick_up listing, section 3.2),
% in a choice-rule encoding for incremental planning with clingo's multi-shot solving:
%   state(t): what follows from the fluents at time t (where things are, samelocation,
%             handempty, closed); grounded for t = 0 and for every step;
%   step(t):  one action at step t, its preconditions at t-1, its effects and inertia.
% World facts come from the world file (kb/world.py); goals from the task sentence.

#program base.
action(goto(R))         :- room(R).
action(pick_up(O))      :- object(O).
action(put_down(O))     :- object(O).
action(put_on(O,S))     :- object(O), surface(S), O != S.
action(put_in(O,C))     :- object(O), container(C), O != C.
addressee(P)            :- person(P).            % someone to hand to, tell, answer
addressee(P)            :- speaker(P).
action(hand_over(O,P))  :- object(O), addressee(P).
action(open(D))         :- door(D).
action(close(D))        :- door(D).
action(push(B))         :- button(B).
action(tell(P,C))       :- addressee(P), topic(C).   % topic/1: what the task wants told
action(answer(P))       :- addressee(P), asked.   % asked: the task wants a question answered
action(accompany(P,R))  :- person(P), room(R), led.  % led: a task guides or follows

#program state(t).
time(t).
place_of(X,R,t) :- holds(at(X,R),t).
place_of(O,R,t) :- holds(on(O,S),t), located(S,R).
place_of(O,R,t) :- holds(on(O,S),t), object(S), place_of(S,R,t).
place_of(O,R,t) :- holds(in(O,C),t), located(C,R).
place_of(O,R,t) :- holds(in(O,C),t), object(C), place_of(C,R,t).
place_of(O,R,t) :- holds(holding(O),t), holds(at(agent,R),t).
place_of(O,R,t) :- holds(with(O,P),t), holds(at(P,R),t).
place_of(F,R,t) :- located(F,R).
place_of(R,R,t) :- room(R).
% samelocation: the paper's built-in identifier, here on the grid of rooms.
holds(samelocation(X,Y),t) :- place_of(X,R,t), place_of(Y,R,t).
busy(t) :- holds(holding(O),t).
holds(handempty,t) :- not busy(t).
holds(closed(D),t) :- door(D), not holds(open(D),t).

#program step(t).
1 { occurs(A,t) : action(A) } 1.

% preconditions, on the state before the step
:- occurs(goto(R),t), holds(at(agent,R),t-1).
:- occurs(goto(R),t), holds(at(agent,Q),t-1), not open_way(Q,R,t-1).
open_way(Q,R,t-1) :- connects(D,Q,R), holds(open(D),t-1).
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
:- occurs(open(D),t), holds(at(agent,R),t-1), not connects(D,R,_).
:- occurs(close(D),t), not holds(open(D),t-1).
:- occurs(close(D),t), holds(at(agent,R),t-1), not connects(D,R,_).
:- occurs(push(B),t), not holds(samelocation(agent,B),t-1).

:- occurs(tell(P,C),t), not holds(samelocation(agent,P),t-1).
:- occurs(answer(P),t), not holds(samelocation(agent,P),t-1).
:- occurs(accompany(P,R),t), not holds(samelocation(agent,P),t-1).
:- occurs(accompany(P,R),t), holds(at(P,R),t-1).
:- occurs(accompany(P,R),t), holds(at(agent,Q),t-1), not open_way(Q,R,t-1).

% effects
holds(told(P,C),t)     :- occurs(tell(P,C),t).
holds(answered(question,P),t) :- occurs(answer(P),t).
holds(at(agent,R),t)   :- occurs(goto(R),t).
holds(at(agent,R),t)   :- occurs(accompany(P,R),t).
holds(at(P,R),t)       :- occurs(accompany(P,R),t).
holds(accompanied(P),t) :- occurs(accompany(P,_),t).
holds(holding(O),t)    :- occurs(pick_up(O),t).
holds(at(O,R),t)       :- occurs(put_down(O),t), holds(at(agent,R),t-1).
holds(on(O,S),t)       :- occurs(put_on(O,S),t).
holds(in(O,C),t)       :- occurs(put_in(O,C),t).
holds(with(O,P),t)     :- occurs(hand_over(O,P),t).
holds(open(D),t)       :- occurs(open(D),t).
holds(pushed(B),t)     :- occurs(push(B),t).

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

% inertia: a fluent that no action ends goes on holding
holds(at(X,R),t)    :- holds(at(X,R),t-1),    not ends(at(X,R),t).
holds(on(O,S),t)    :- holds(on(O,S),t-1),    not ends(on(O,S),t).
holds(in(O,C),t)    :- holds(in(O,C),t-1),    not ends(in(O,C),t).
holds(holding(O),t) :- holds(holding(O),t-1), not ends(holding(O),t).
holds(with(O,P),t)  :- holds(with(O,P),t-1),  not ends(with(O,P),t).
holds(open(D),t)    :- holds(open(D),t-1),    not ends(open(D),t).
holds(pushed(B),t)  :- holds(pushed(B),t-1).
holds(told(P,C),t)  :- holds(told(P,C),t-1).
holds(answered(Q,P),t) :- holds(answered(Q,P),t-1).
holds(accompanied(P),t) :- holds(accompanied(P),t-1).

% Among the shortest plans, prefer putting things on surfaces, then handing them to
% whom the task brings them (recipient/1, from the goal), then leaving them on the floor,
% and last handing them to someone else (the paper: give = "put down … at the location
% or hand it over"); a low priority, so it never makes a plan longer.
#minimize { 2@1,O,t : occurs(put_down(O),t) ;
            1@1,O,P,t : occurs(hand_over(O,P),t), recipient(P) ;
            3@1,O,P,t : occurs(hand_over(O,P),t), not recipient(P) }.

#program state(t).
% An end of a board has room for one thing.
:- holds(on(O1,E),t), holds(on(O2,E),t), endof(E,_), O1 < O2.
