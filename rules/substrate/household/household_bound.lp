% The gotos every plan makes, for the lower bound on the plan length (planner/lower_bound.py).
% h+ (the delete relaxation's fewest actions) makes gotos free: the relaxed model
% reaches every spot of a room it reaches. The gotos are no action h+ counts, so h+ plus
% a lower bound on a plan's gotos is still never above the optimum. kejia_use(A) is an
% action of the relaxed plan (minimised with these gotos); each spot S gets the most of:
% - need: a put on a piece of furniture needs the robot at its spot, and so does the
%   first pick up of a thing standing on a piece of furniture (nothing moves it before
%   it is picked up): one goto into each such spot but the start;
% - in: things carried to S from elsewhere arrive in the robot's hands, N at most a
%   goto into S (N hands);
% - out: things first picked up at S leave in its hands; in one stay there it picks up
%   at most N more than it puts down (counting every put at S and every put down or
%   hand over anywhere): so many stays, less the first one at the start. A plan that
%   repeats a put to pick more pays a step for each repeat, as much as the stay it saves.
% `in` and `out` hold without carriers (a basket holds more than the hands) and without
% people led (accompanying moves the robot without a goto).
% kejia_level(L), given by the caller: 2 counts need, in and out; 1 need and in; 0 need
% (each proven optimum is a bound; a higher level is tried first, on a budget).
% kejia_one_spot(F,S): furniture F, reached from the one spot S.
#program base.
kejia_one_spot(F,S) :- located(F,_), not object(F), spot_of(F,S), #count{ T : spot_of(F,T) } = 1.
kejia_start(S) :- holds(at(agent,X),0), spot_of(X,S).
kejia_from(O,S) :- object(O), holds(on(O,F),0), kejia_one_spot(F,S).
kejia_from(O,S) :- object(O), holds(in(O,F),0), kejia_one_spot(F,S).
kejia_put(O,P,S) :- action(put_on(O,P)), kejia_one_spot(P,S).
kejia_put(O,P,S) :- action(put_in(O,P)), kejia_one_spot(P,S).
kejia_used_put(O,P,S) :- kejia_put(O,P,S), kejia_use(put_on(O,P)).
kejia_used_put(O,P,S) :- kejia_put(O,P,S), kejia_use(put_in(O,P)).
kejia_spot(S) :- kejia_one_spot(_,S).

kejia_need(S) :- kejia_used_put(_,_,S), not kejia_start(S).
kejia_need(S) :- kejia_use(pick_up(O)), kejia_from(O,S), not kejia_start(S).

kejia_capacity :- hands(_), not kejia_carried, not kejia_led, kejia_level(L), L >= 1.
kejia_out :- kejia_capacity, kejia_level(2).
kejia_carried :- carrier(C), relevant(C).
kejia_led :- led(_).
kejia_in(S,K) :- kejia_capacity, kejia_spot(S),
                 K = #count{ O : kejia_used_put(O,_,S), kejia_from(O,A), A != S }.
kejia_picked(S,K) :- kejia_out, kejia_spot(S),
                     K = #count{ O : kejia_use(pick_up(O)), kejia_from(O,S) }.
kejia_freed(S,K) :- kejia_out, kejia_spot(S),
                    K = #count{ at(O,P) : kejia_used_put(O,P,S) ;
                                down(O) : kejia_use(put_down(O)) ;
                                over(O,P) : kejia_use(hand_over(O,P)) }.
kejia_stays(S,(I+N-1)/N) :- kejia_in(S,I), hands(N), N > 0.
kejia_stays(S,(P-F+N-1)/N - 1) :- kejia_picked(S,P), kejia_freed(S,F), P > F, hands(N),
                                  N > 0, kejia_start(S).
kejia_stays(S,(P-F+N-1)/N) :- kejia_picked(S,P), kejia_freed(S,F), P > F, hands(N),
                              N > 0, not kejia_start(S).
kejia_stays(S,1) :- kejia_need(S).
kejia_gotos(S,G) :- kejia_spot(S), G = #max{ K : kejia_stays(S,K) }, G > 0.
#minimize { G,goto(S) : kejia_gotos(S,G) }.
