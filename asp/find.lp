%*
find.lp -- find a described place: walk around until the precondition holds.

Models:  "Position 2 is where the yellow and grey floors intersect", "at the chair,
         turn left" where the chair is round a corner: when the place a step's
         precondition describes is not straight ahead (infer_travel.lp covers that),
         search for it: walk hall by hall (each leg a turn onto an open path and a
         straight travel, up to three legs) to a place where it holds.  A search is
         the costliest implicit action.  Every pose where the precondition holds,
         two or three legs away, is offered at one cost: the steps that follow
         choose among them (and clingo among those that fit equally well); a
         travel's goal searched for goes to the nearest (below).
         The executor walks the route (a shortest one) between the two poses.
         The same search serves a travel whose goal is not in sight where it
         starts ("go to the sofa" with no sofa down any hall from here): MARCO
         moves through the environment until it sees a match.  The follower then
         walks to a place one segment before the goal, facing it, and the travel
         itself takes the last segment, so its other conditions still apply.  A
         travel down a described hall that no heading here faces ("go down the blue
         hall" with no blue hall in sight) searches for such a hall and turns onto
         it (MARCO's Travel to a distant path, then Turn onto it).
Reads:   step/2, pre/2, until/2, count/2, past/2, path/2, direction/2 (instruction
         facts); heading/1 (map facts); pose/2, ahead/4 (perception.lp); holds/3
         (views.lp); begin/3, implicit_move/6 (steps.lp).
Defines: offer_implicit(K,P,H,Q,T,find), penalty(K,find,2|3|4).
Helpers: pre_target(K,Q,T) (a pose where the precondition of K holds), find_fails/3;
         goal_target(K,Q,T) (a pose one segment before a travel's goal, facing it, or
         facing the hall it names); goal_view(K,V) (the goal of a travel that may be
         searched for); path_view(K,V) (the hall of a travel without a goal, searched
         for alike); goal_in_sight(K,P) (seen from place P: here or down a hall);
         goal_search(K) (a travel that may search); find_back(K,R,Q,T,L) (a target L
         legs from place R); find_legs_to/6; goal_legs(K,P,H,L) (the fewest legs to a
         target from where K begins).
*%

#const find_legs = 3.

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

% Searched backwards from the few poses that fit (this grounds far less than a search
% forwards from every pose a step may begin at): from place R the target pose is L
% legs away when a travel down some heading leads to a place L-1 legs away.  Turning
% at R onto that heading is always possible, so the heading at R does not matter.
find_back(K,R,Q,T,1) :- pre_target(K,Q,T), ahead(R,T,N,Q), N >= 1.
% (before a travel's goal the follower turns to face it, arriving from any side)
find_back(K,R,Q,T,1) :- goal_target(K,Q,T), heading(T1), ahead(R,T1,N,Q), N >= 1.
find_back(K,R,Q,T,L+1) :- find_back(K,S,Q,T,L), L < find_legs, heading(T1),
                          ahead(R,T1,N,S), N >= 1.
find_legs_to(K,P,H,Q,T,L) :- begin(K,P,H), find_back(K,P,Q,T,_),
                             L = #min { L2 : find_back(K,P,Q,T,L2) }.

% one leg to a precondition is a travel straight ahead (infer_travel.lp)
offer_implicit(K,P,H,Q,T,find) :- find_legs_to(K,P,H,Q,T,L), pre(K,_), L >= 2.
% a travel's goal or hall out of sight: the search goes to the nearest pose before the
% goal or facing the hall (the fewest legs; one leg ends with a turn there), as a
% person takes the first match found
goal_search(K) :- goal_view(K,_).
goal_search(K) :- path_view(K,_).
goal_legs(K,P,H,L) :- begin(K,P,H), goal_search(K), find_legs_to(K,P,H,_,_,_),
                      L = #min { L2 : find_legs_to(K,P,H,_,_,L2) }.
offer_implicit(K,P,H,Q,T,find) :- goal_legs(K,P,H,L), find_legs_to(K,P,H,Q,T,L),
                                  not goal_in_sight(K,P).
% a goal searched for costs more than a condition of the text left unmet (3): the
% text's own route comes first; a hall searched for less than travelling one that
% is not the hall described
penalty(K,find,3) :- implicit_move(K,_,_,_,_,find), pre(K,_).
penalty(K,find,4) :- implicit_move(K,_,_,_,_,find), goal_view(K,_).
penalty(K,find,2) :- implicit_move(K,_,_,_,_,find), path_view(K,_).
