%*
infer_travel.lp -- implicit Travel before a step.

Models:  "At the corner, turn left" needs a Travel to the corner first: travel ahead
         to the first place (or, for "at the second intersection", the N-th place)
         where the step's precondition holds; if it lies down another path, turn to
         that path first (costlier).  "Turn left" where the left is a wall
         means the turn comes further on: travel to the next place where that side
         opens (the travel between two consecutive turns, or after a travel whose end
         the text left open).
Reads:   step/2, pre/2, count/2, direction/2 (instruction facts); pose/2, ahead/4,
         rel/3, dirsee/4 (perception.lp); holds/3 (views.lp); begin/3, implicit_move/6,
         active/1 (steps.lp).
Defines: offer_implicit(K,P,H,Q,T,implicit_travel), penalty(K,implicit_travel,1|2),
         unmet(K,pre) (a counted place, N >= 2, is not where the step begins).
Helpers: pre_count/2, pre_count_given/1, pre_fails/3, pre_match/4, pre_rank/5,
         pre_match_turned/5, pre_rank_turned/6; side_open(K,Q,H) (at (Q,H) the side K
         turns to opens), side_open_before/4.
*%

pre_count(K,N) :- step(K,turn), pre(K,_), count(K,N).
pre_count(K,1) :- pre(K,_), not pre_count_given(K).
pre_count_given(K) :- step(K,turn), count(K,_).

pre_fails(K,Q,H) :- pre(K,V), pose(Q,H), not holds(V,Q,H).
pre_match(K,P,H,D) :- begin(K,P,H), pre(K,_), ahead(P,H,D,Q), D >= 1, not pre_fails(K,Q,H).
pre_rank(K,P,H,D,N) :- pre_match(K,P,H,D), N = #count { D2 : pre_match(K,P,H,D2), D2 <= D }.
offer_implicit(K,P,H,Q,H,implicit_travel) :- pre_rank(K,P,H,D,N), pre_count(K,N), ahead(P,H,D,Q).
% ... or down another path, turning to it first, when the place lies elsewhere
pre_match_turned(K,P,H,T,D) :- begin(K,P,H), pre(K,_), rel(H,R,T), R != front,
                               dirsee(P,H,R,path), ahead(P,T,D,Q), D >= 1, not pre_fails(K,Q,T).
pre_rank_turned(K,P,H,T,D,N) :- pre_match_turned(K,P,H,T,D),
                                N = #count { D2 : pre_match_turned(K,P,H,T,D2), D2 <= D }.
offer_implicit(K,P,H,Q,T,implicit_travel) :- pre_rank_turned(K,P,H,T,D,N), pre_count(K,N),
                                             ahead(P,T,D,Q).

side_open(K,Q,H) :- step(K,turn), direction(K,R), R != around, dirsee(Q,H,R,path).
offer_implicit(K,P,H,Q,H,implicit_travel) :- step(K,turn), direction(K,R), R != around,
                                             not pre(K,_), begin(K,P,H), not side_open(K,P,H),
                                             ahead(P,H,D,Q), D >= 1, side_open(K,Q,H),
                                             not side_open_before(K,P,H,D).
side_open_before(K,P,H,D) :- begin(K,P,H), ahead(P,H,D,_), side_open(K,Q,H), ahead(P,H,D2,Q),
                             D2 >= 1, D2 < D.

% "turn left at the second intersection": the place stood at is at most the first, so a
% turn made where it begins misses the count (the precondition is not met there)
unmet(K,pre) :- pre_count(K,N), N >= 2, active(K), implicit_move(K,P,H,P,H,none).

penalty(K,implicit_travel,1) :- implicit_move(K,_,H,_,H,implicit_travel).
penalty(K,implicit_travel,2) :- implicit_move(K,_,H,_,T,implicit_travel), T != H.
