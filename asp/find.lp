%*
find.lp -- find a described place: walk around until the precondition holds.

Models:  "Position 2 is where the yellow and grey floors intersect", "at the chair,
         turn left" where the chair is round a corner: when the place a step's
         precondition describes is not straight ahead (infer_travel.lp covers that),
         search for it: walk hall by hall (each leg a turn onto an open path and a
         straight travel, up to three legs) to a place where it holds.  A search is
         the costliest implicit action; among places found, the nearest wins.
         The executor walks the route (a shortest one) between the two poses.
Reads:   step/2, pre/2, begin/3, ahead/4, heading/1, holds/3, pose/2.
Defines: find_target(K,Q,T), find_back(K,R,Q,T,L) (target L legs from place R),
         imp(K,P,H,Q,T,find), penalty(K,find,3).
*%

#const find_legs = 3.

find_fails(K,Q,T) :- step(K,_), pre(K,V), pose(Q,T), not holds(V,Q,T).
find_target(K,Q,T) :- pre(K,_), pose(Q,T), not find_fails(K,Q,T).

% Searched backwards from the few poses that fit (this grounds far less than a search
% forwards from every pose a step may begin at): from place R the target pose is L
% legs away when a travel down some heading leads to a place L-1 legs away.  Turning
% at R onto that heading is always possible, so the heading at R does not matter.
find_back(K,R,Q,T,1) :- find_target(K,Q,T), ahead(R,T,N,Q), N >= 1.
find_back(K,R,Q,T,L+1) :- find_back(K,S,Q,T,L), L < find_legs, heading(T1),
                          ahead(R,T1,N,S), N >= 1.
find_legs_to(K,P,H,Q,T,L) :- begin(K,P,H), find_back(K,P,Q,T,_),
                             L = #min { L2 : find_back(K,P,Q,T,L2) }.

imp(K,P,H,Q,T,find) :- find_legs_to(K,P,H,Q,T,L), L >= 2.
penalty(K,find,3) :- impl(K,_,_,_,_,find).
