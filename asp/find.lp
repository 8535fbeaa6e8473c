%*
find.lp -- find a described place: walk around until the precondition holds.

Models:  "Position 2 is where the yellow and grey floors intersect", "at the chair,
         turn left" where the chair is round a corner: when the place a step's
         precondition describes is not straight ahead (infer_travel.lp covers that),
         search for it: walk hall by hall (each leg a turn onto an open path and a
         straight travel, up to three legs) to a place where it holds.  A search is
         the costliest implicit action; among places found, the nearest wins.
         The executor walks the route (a shortest one) between the two poses.
Reads:   step/2, pre/2, begin/3, ahead/4, rel/3, dirsee/4, holds/3, pose/2.
Defines: find_reach(K,Q,T,L) (pose reachable in L legs), imp(K,P,H,Q,T,find),
         penalty(K,find,3).
*%

#const find_legs = 3.

find_fails(K,Q,T) :- step(K,_), pre(K,V), pose(Q,T), not holds(V,Q,T).
find_reach(K,P,H,0) :- pre(K,_), begin(K,P,H).
find_reach(K,Q,T,L+1) :- find_reach(K,P,H,L), L < find_legs, rel(H,R,T), dirsee(P,H,R,path),
                         ahead(P,T,D,Q), D >= 1.
find_legs_to(K,Q,T,L) :- find_reach(K,Q,T,_), L = #min { L2 : find_reach(K,Q,T,L2) }.
imp(K,P,H,Q,T,find) :- begin(K,P,H), find_legs_to(K,Q,T,L), L >= 2, not find_fails(K,Q,T).
penalty(K,find,3) :- impl(K,_,_,_,_,find).
