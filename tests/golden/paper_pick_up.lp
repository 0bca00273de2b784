% The paper's description of the primitive action pick_up (KeJia 2011, section 3.2),
% as printed, with classical negation (-) and lasttime. A reference golden: the planner
% uses the choice-rule encoding of rules/substrate/household.lp instead.
% As printed it has no domain predicates, so A and T are unsafe and clingo refuses it;
% tests/test_paper_pick_up.py checks that, and runs it with object(A) and time(T) added.
occurs(pick_up(A),T) :- not -occurs(pick_up(A),T).
-occurs(pick_up(A),T) :- not occurs(pick_up(A),T).
-occurs(pick_up(A),T) :- not holds(samelocation(agent,A),T).
-occurs(pick_up(A),T) :- not holds(handempty,T).
holds(holding(A),T+1) :- occurs(pick_up(A),T), size(A,small), T < lasttime.
-holds(handempty,T) :- holds(holding(A),T).
holds(holding(A),T+1) :- holds(holding(A),T), not -holds(holding(A),T+1), T < lasttime.
-holds(holding(A),T+1) :- -holds(holding(A),T), not holds(holding(A),T+1), T < lasttime.
holds(handempty,T+1) :- holds(handempty,T), not -holds(handempty,T+1), T < lasttime.
-holds(handempty,T+1) :- -holds(handempty,T), not holds(handempty,T+1), T < lasttime.
