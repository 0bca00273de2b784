% Appliances (issue 12): a container with a door of its own and controls to press, as
% the KeJia paper's microwave oven. What the controls do is not written here: it is
% taught in sentences ("If you press the start button when the door of the microwave is
% closed, the microwave will heat.", rules/transform/actions.yaml), and a fluent those
% sentences introduce brings its own frame axiom.
%
% The world names the parts (its `facts:`): door_of(D,M), the door D of M (a thing of
% sort door on M); control_of(B,M), a control B on M that is pressed as a button is.
% The door of an appliance is opened and closed where the appliance is, not between
% rooms (household.lp's room doors); what is in it goes in and comes out only while
% its door is open.
%
% A display shows what its appliance is doing (issue 12): shows(D,S,F) in the world's
% facts, the display D shows S while the fluent F holds (F a state taught sentences
% introduce, heating(M)); displays(D,S) is how the robot observes that state.

#program base.
action(push(B)) :- control_of(B,_), not button(B).
landmark(B)     :- fixed(B), control_of(B,_).       % a control to press stays where it is
landmark(D)     :- fixed(D), door_of(D,_).

#program step(t).
:- occurs(open(D),t),  door_of(D,M), not holds(samelocation(agent,M),t-1).
:- occurs(close(D),t), door_of(D,M), not holds(samelocation(agent,M),t-1).
:- occurs(push(B),t),  control_of(B,_), not holds(samelocation(agent,B),t-1).
:- occurs(put_in(O,M),t), door_of(D,M), not holds(open(D),t-1).
:- occurs(pick_up(O),t),  holds(in(O,M),t-1), door_of(D,M), not holds(open(D),t-1).

% Waiting (issue 12): a taught state that starts a step after its conditions ("Food in the
% microwave becomes hot while the microwave is heating": hot one step after heating
% starts) may need a step in which the robot does nothing. The planner says `delayed.`
% when a taught rule is of that kind (planner/compose.py); only then is waiting offered,
% and among plans of the same length one that waits is preferred to one that fills the
% step with another action (a walk somewhere, a button pressed for nothing).
#program base.
action(wait) :- delayed.

#program step(t).
#minimize { 1@-2,A,t : occurs(A,t), A != wait, delayed }.

#program state(t).
holds(displays(D,S),t) :- shows(D,S,F), holds(F,t).
