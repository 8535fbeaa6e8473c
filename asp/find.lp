%*
find.lp -- find a described place: walk around until the precondition holds.

Models:  "Position 2 is where the yellow and grey floors intersect", "at the chair,
         turn left" where the chair is round a corner: when the place a step's
         precondition describes is not straight ahead (infer_travel.lp covers that),
         search for it: walk hall by hall (each leg a turn onto an open path and a
         straight travel, up to three legs) to a place where it holds.  A search is
         the costliest implicit action.  It goes to the nearest poses where the
         precondition holds (the fewest legs, two or three), as a person takes the
         first match found; the steps that follow choose among those equally near
         (and the canonical order among those that fit equally well).  A travel's
         goal searched for goes to the nearest too (below).
         The executor walks the route (a shortest one) between the two poses.
         The same search serves a travel whose goal is not in sight where it
         starts ("go to the sofa" with no sofa down any hall from here): MARCO
         moves through the environment until it sees a match.  The follower then
         walks to a place one segment before the goal, facing it, and the travel
         itself takes the last segment, so its other conditions still apply.  A
         travel down a described hall that no heading here faces ("go down the blue
         hall" with no blue hall in sight) searches for such a hall and turns onto
         it (MARCO's Travel to a distant path, then Turn onto it).
         How many legs lie between two places is a fact of the map (routes.lp).
Reads:   step/2, pre/2, until/2, count/2, past/2, path/2, direction/2 (instruction
         facts); pose/2, ahead/4 (perception.lp); legs_to/4, legs_near/3 (routes.lp);
         holds/3 (views.lp); begin/3, implicit_move/6 (steps.lp).
Defines: offer_implicit(K,P,H,Q,T,find), penalty(K,find,2|3|4).
Helpers: pre_target(K,Q,T) (a pose where the precondition of K holds), find_fails/3;
         pre_reach(K,P,L) (such a pose is L >= 2 legs from place P), pre_legs(K,P,L)
         (the fewest such legs);
         goal_target(K,Q,T) (a pose one segment before a travel's goal, facing it, or
         facing the hall it names); goal_view(K,V) (the goal of a travel that may be
         searched for); path_view(K,V) (the hall of a travel without a goal, searched
         for alike); goal_in_sight(K,P) (seen from place P: here or down a hall);
         goal_search(K) (a travel that may search); goal_reach(K,P,L) (a target L
         legs from place P); goal_legs(K,P,L) (the fewest legs to a target from P).
*%

find_fails(K,Q,T) :- step(K,_), pre(K,V), pose(Q,T), not holds(V,Q,T).
pre_target(K,Q,T) :- pre(K,_), pose(Q,T), not find_fails(K,Q,T).

% a travel to a goal (one until-view, not counted, no landmark to pass, no direction
% given): where the goal's place is in sight -- here, or down a hall from here in any
% heading (seen from any side: what lies to its sides shows only on arrival) -- the
% travel reaches it itself; elsewhere the search leads to a pose one segment before
% the goal, facing it
goal_view(K,V) :- step(K,travel), until(K,V), not pre(K,_), not count(K,_),
                  not past(K,_), not direction(K,_).
goal_in_sight(K,P) :- goal_view(K,V), holds(V,P,_).
goal_in_sight(K,P) :- goal_view(K,V), ahead(P,_,D,R), D >= 1, holds(V,R,_).
goal_target(K,Q,T) :- goal_view(K,V), ahead(Q,T,1,R), holds(V,R,T).
% ... and a travel down a described hall with no goal ("go down the blue hall") where
% no heading here faces such a hall: the search leads to a pose facing one
path_view(K,V) :- step(K,travel), path(K,V), not until(K,_), not pre(K,_),
                  not count(K,_), not direction(K,_).
goal_in_sight(K,P) :- path_view(K,V), holds(V,P,_).
goal_target(K,Q,T) :- path_view(K,V), holds(V,Q,T).

% how many legs away a pose or a place is (routes.lp), asked only from where a step
% may begin; one leg to a precondition is a travel straight ahead (infer_travel.lp),
% so the search goes to the nearest poses two or more legs away
pre_reach(K,P,L) :- pre(K,_), pre_target(K,Q,T), legs_to(P,Q,T,L), L >= 2.
pre_legs(K,P,L) :- pre_reach(K,P,_), L = #min { L2 : pre_reach(K,P,L2) }.
offer_implicit(K,P,H,Q,T,find) :- begin(K,P,H), pre_legs(K,P,L), pre_target(K,Q,T),
                                  legs_to(P,Q,T,L).
% a travel's goal or hall out of sight: the search goes to the nearest pose before the
% goal or facing the hall (the fewest legs; one leg ends with a turn there), as a
% person takes the first match found (before a travel's goal the follower turns to
% face it, arriving from any side)
goal_search(K) :- goal_view(K,_).
goal_search(K) :- path_view(K,_).
goal_reach(K,P,L) :- goal_search(K), goal_target(K,Q,_), legs_near(P,Q,L).
goal_legs(K,P,L) :- goal_reach(K,P,_), L = #min { L2 : goal_reach(K,P,L2) }.
offer_implicit(K,P,H,Q,T,find) :- begin(K,P,H), goal_legs(K,P,L), not goal_in_sight(K,P),
                                  goal_target(K,Q,T), legs_near(P,Q,L).
% a goal searched for costs more than a condition of the text left unmet (3): the
% text's own route comes first; a hall searched for less than travelling one that
% is not the hall described
penalty(K,find,3) :- implicit_move(K,_,_,_,_,find), pre(K,_).
penalty(K,find,4) :- implicit_move(K,_,_,_,_,find), goal_view(K,_).
penalty(K,find,2) :- implicit_move(K,_,_,_,_,find), path_view(K,_).
