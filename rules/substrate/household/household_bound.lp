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
% Each count of stays at S is written as kejia_stays(S,1), ..., kejia_stays(S,K), each a
% weight constraint on the relaxed plan's actions (ceil(C/N) >= K exactly when
% C >= (K-1)*N+1; the start's first stay is free): the most of the counts at S is the
% number of K with kejia_stays(S,K), and that is minimised. (A #count assigned to each
% possible value, and a #max of them, grounded twice the rules: half the bound's time.)
kejia_in_most(S,M) :- kejia_capacity, kejia_spot(S),
                      M = #count{ O : kejia_put(O,_,S), kejia_from(O,A), A != S }, M > 0.
kejia_stays(S,K) :- kejia_in_most(S,M), hands(N), N > 0, K = 1..(M+N-1)/N,
                    #count{ O : kejia_used_put(O,_,S), kejia_from(O,A), A != S } >= (K-1)*N+1.
kejia_out_most(S,M) :- kejia_out, kejia_spot(S),
                       M = #count{ O : action(pick_up(O)), kejia_from(O,S) }, M > 0.
kejia_first(S,0) :- kejia_spot(S), not kejia_start(S).
kejia_first(S,1) :- kejia_start(S).
kejia_stays(S,K) :- kejia_out_most(S,M), kejia_first(S,D), hands(N), N > 0,
                    K = 1..(M+N-1)/N,
                    #sum{ 1,pick,O : kejia_use(pick_up(O)), kejia_from(O,S) ;
                          -1,at,O,P : kejia_used_put(O,P,S) ;
                          -1,down,O : kejia_use(put_down(O)) ;
                          -1,over,O,P : kejia_use(hand_over(O,P)) } >= (K+D-1)*N+1.
kejia_stays(S,1) :- kejia_need(S).
#minimize { 1,goto(S),K : kejia_stays(S,K) }.
