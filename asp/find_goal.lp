%*
find_goal.lp -- a goal described, not routed: search until the description holds.

Models:  MARCO's Find, and Declare-goal with a description.  A find step carries a
         view description (until/2): "find the hall with fish on the walls", "look for
         the grassy hall" (commands), "it is at the corner of the yellow and the grass
         floors", "position 5 is at the end of the brick hall" (described goals,
         described/1: a statement of where the goal is).  The follower walks -- a real
         route between two poses, which the executor replays -- to a pose where the
         description holds best (most of its parts met), the nearest such pose first.
         When are we searching?
         - where the description already holds best where the follower stands, it
           stays (so a last sentence that only says where the follower already is
           does not move);
         - a described goal is searched for only when no later step moves: with a
           turn or travel still to come it was said in passing, and is read as a
           check of where the follower stands (as verify.lp's Verify).
         A search costs a little (a plan whose earlier steps already end where the
         goal holds is better), and each part of the description the best place
         misses costs as much.
Reads:   step/2, until/2, described/1, sees/3, unsees/3 (instruction facts); pose/2
         (perception.lp); walk_dist/3 (routes.lp); part_holds/5 (views.lp, shapes.lp, fuzzy.lp);
         main_begin/3, step_end/3, main_move/6, active/1 (steps.lp); unmet/2 (its own).
Defines: offer_main(K,P,H,P2,H2,explicit) for find steps, travel_dist(K,D) (the walk's
         length, for prefer.lp's "shortest"), unmet(K,expect),
         penalty(K,find_goal,2), penalty(K,find_part,N), penalty(K,expect,3).
Helpers: find_view/2, find_part/2, find_parts/2, find_holds/4, find_seen/3;
         find_met(K,P,H,N)     N parts of find step K's description hold at (P,H);
         find_best(K,B)        the most parts that hold anywhere (at a pose where at
                               least one expected thing is seen);
         find_best_pose(K,Q,T) a pose where K's description holds best;
         find_search(K)        K is read as a search (a command, or a goal described
                               last); find_moves_after/1, find_moving/1, find_later/2;
         find_here/3, find_goes/3.
*%

find_view(K,V) :- step(K,find), until(K,V).

% the parts of the description, and which of them hold at each pose
find_part(K,pos(X,R)) :- find_view(K,V), sees(V,X,R).
find_part(K,neg(X,R)) :- find_view(K,V), unsees(V,X,R).
find_parts(K,N) :- find_view(K,_), N = #count { X : find_part(K,X) }.
find_holds(K,P,H,pos(X,R)) :- find_view(K,V), sees(V,X,R), part_holds(V,X,R,P,H).
find_holds(K,P,H,neg(X,R)) :- find_view(K,V), unsees(V,X,R), pose(P,H), not part_holds(V,X,R,P,H).
% a pose is a candidate only where something expected is actually seen
find_seen(K,P,H) :- find_holds(K,P,H,pos(_,_)).
find_met(K,P,H,N) :- find_seen(K,P,H), N = #count { X : find_holds(K,P,H,X) }.
find_best(K,B) :- find_view(K,_), B = #max { N : find_met(K,_,_,N) }, B > 0.
find_best_pose(K,Q,T) :- find_best(K,B), find_met(K,Q,T,B).

% a described goal with a move still to come was said in passing
find_moves_after(K) :- step(K,find), described(K), step(K2,T), active(K2),
                       find_later(K,K2), find_moving(T).
find_moving(travel;turn;find).
find_later(s(S,R,I),s(S2,R2,I2)) :- step(s(S,R,I),find), step(s(S2,R2,I2),_), S2 > S.
find_later(s(S,R,I),s(S,R,I2)) :- step(s(S,R,I),find), step(s(S,R,I2),_), I2 > I.
find_search(K) :- step(K,find), not described(K).
find_search(K) :- step(K,find), described(K), not find_moves_after(K).

% it holds best here: stay; a search from anywhere else walks to a best pose
find_here(K,P,H) :- main_begin(K,P,H), step(K,find), find_best(K,B), find_met(K,P,H,B).
find_goes(K,P,H) :- main_begin(K,P,H), find_search(K), find_best(K,_), not find_here(K,P,H).
offer_main(K,P,H,P,H,explicit) :- step(K,find), main_begin(K,P,H), not find_goes(K,P,H).
% how far: the shortest walk to a best place (routes.lp); a place further than
% find_reach segments is not searched for
offer_main(K,P,H,Q,T,explicit) :- find_goes(K,P,H), find_best_pose(K,Q,T), walk_dist(P,Q,_).
travel_dist(K,D) :- step(K,find), main_move(K,P,_,Q,_,explicit), P != Q, walk_dist(P,Q,D).

penalty(K,find_goal,2) :- step(K,find), main_move(K,P,H,Q,T,explicit), (P,H) != (Q,T).
penalty(K,find_part,N-B) :- step(K,find), active(K), find_parts(K,N), find_best(K,B), N > B.
% where the description does not fully hold at the end of the step (nothing at all
% was seen anywhere, or the step was a check in passing)
unmet(K,expect) :- step(K,find), step_end(K,P,H), find_parts(K,N), not find_met(K,P,H,N).
penalty(K,expect,3) :- step(K,find), unmet(K,expect), not find_search(K).
penalty(K,expect,3) :- step(K,find), unmet(K,expect), not find_best(K,_).
