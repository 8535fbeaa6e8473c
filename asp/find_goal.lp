%*
find_goal.lp -- a goal described, not routed: search until the description holds.

Models:  MARCO's Find, and Declare-goal with a description.  A find step carries a
         view description (until/2): "find the hall with fish on the walls", "look for
         the grassy hall" (commands), "it is at the corner of the yellow and the grass
         floors", "position 2 is at the chair", "your goal is the easel" (described
         goals, described/1: a statement of where the goal is).  The follower walks --
         a real route between two poses, which the executor replays -- to a pose where
         the description holds best (most of its parts met), the nearest such pose
         first, and ends facing the way it walked: a person takes a shortest way with
         the fewest turns and arrives facing along its last hall, not as they set out.
         When are we searching?
         - where the description already holds best where the follower stands, it
           stays (so a last sentence that only says where the follower already is
           does not move);
         - a described goal is searched for only when no later step moves: with a
           turn or travel still to come it was said in passing, and is read as a
           check of where the follower stands (as verify.lp's Verify) -- unless it
           is only a place or an object named alone (named/1: "the lamp. left."),
           a route said tersely: the way on;
         - a described goal after a route (a turn, travel or find before it): where
           the route's end meets the description -- every part holds there but those
           about the hall the follower arrived along, which any end of that route
           sees behind it -- the follower stays; where the end does not meet it, the
           costs choose between staying (a failed check, 3) and the search (2, and each
           part the best place misses), and the joint solve may mend the route
           instead, so that its end meets the description.
         A search costs a little (a plan whose earlier steps already end where the
         goal holds is better), and each part of the description the best place
         misses costs as much.
Reads:   step/2, until/2, described/1, named/1, sees/3, unsees/3 (instruction facts); pose/2,
         ahead/4, dirsee/4 (perception.lp); walk_dist/3 (routes.lp); part_holds/5
         (views.lp, shapes.lp, fuzzy.lp); main_begin/3, step_end/3, main_move/6, active/1
         (steps.lp); unmet/2 (its own).
Defines: offer_main(K,P,H,P2,H2,explicit) for find steps, travel_dist(K,D) (the walk's
         length, for prefer.lp's "shortest"), walked(K) (K's move is a walk round
         corners) and walk_turned(K) (... that does not end facing the way it last
         walked: a turn at the end, for prefer.lp), unmet(K,expect),
         penalty(K,find_goal,2), penalty(K,find_part,N), penalty(K,expect,3).
Helpers: find_view/2, find_part/2, find_parts/2, find_holds/4, find_seen/3;
         find_met(K,P,H,N)     N parts of find step K's description hold at (P,H);
         find_best(K,B)        the most parts that hold anywhere (at a pose where at
                               least one expected thing is seen);
         find_best_pose(K,Q,T) a pose where K's description holds best;
         find_search(K)        K is read as a search (a command, or a goal described
                               last); find_moves_after/1, find_moving/1, find_later/2;
         find_routed(K)        a turn, travel or find of the plan comes before K;
                               find_earlier/2;
         find_behind(K,P,H,X)  part X of K is about the hall behind (P,H);
         find_meets(K,P,H)     after a route, the route's end (P,H) meets K's description;
         find_here/3, find_goes/3, find_stays_off/1 (a search declined: stayed where
                               the description does not hold);
         find_last(K,Q,T,R)    a walk that arrives at best pose (Q,T) comes from R;
         find_turns(K,Q,T,S,H,N) a shortest walk from place S (setting off with
                               heading H) to Q arrives facing T after N turns;
         find_fewest(K,Q,S,N)  the fewest turns of a shortest walk from S to Q;
         walked_facing(K)      K's walk arrives facing the way it went.
*%

#const find_turns = 4.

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
% ... but a place or an object named alone is the way on ("the lamp. left.")
find_search(K) :- step(K,find), described(K), named(K).

% after a route: where the route's end meets the description, the goal is there.  The
% floors and pictures seen behind are those of the hall the follower arrived along:
% any end of the route sees them, so they do not say which end (and a hall said to be
% faced, "the end of the blue hall", is the one just walked)
find_earlier(s(S2,R2,I2),s(S,R,I)) :- step(s(S,R,I),find), described(s(S,R,I)),
                                      step(s(S2,R2,I2),_), S2 < S.
find_earlier(s(S,R,I2),s(S,R,I)) :- step(s(S,R,I),find), described(s(S,R,I)),
                                    step(s(S,R,I2),_), I2 < I.
find_routed(K) :- find_earlier(K2,K), active(K2), step(K2,T), find_moving(T).
find_behind(K,P,H,pos(X,R)) :- find_part(K,pos(X,R)), main_begin(K,P,H), find_routed(K),
                               dirsee(P,H,back,X).
find_meets(K,P,H) :- main_begin(K,P,H), find_routed(K),
                     find_holds(K,P,H,X) : find_part(K,X), not find_behind(K,P,H,X).

% it holds best here (or the route's end meets it): stay; a search from anywhere else
% walks to a best pose; after a route that does not meet it, staying is offered too
find_here(K,P,H) :- main_begin(K,P,H), step(K,find), find_best(K,B), find_met(K,P,H,B).
find_here(K,P,H) :- find_meets(K,P,H).
find_goes(K,P,H) :- main_begin(K,P,H), find_search(K), find_best(K,_), not find_here(K,P,H).
offer_main(K,P,H,P,H,explicit) :- step(K,find), main_begin(K,P,H), not find_goes(K,P,H).
offer_main(K,P,H,P,H,explicit) :- find_goes(K,P,H), find_routed(K).
% how far: the shortest walk to a best place (routes.lp); a place further than
% find_reach segments is not searched for
offer_main(K,P,H,Q,T,explicit) :- find_goes(K,P,H), find_best_pose(K,Q,T), walk_dist(P,Q,_).
find_stays_off(K) :- find_goes(K,P,H), main_move(K,P,H,P,H,_).
travel_dist(K,D) :- step(K,find), main_move(K,P,_,Q,_,explicit), P != Q, walk_dist(P,Q,D).

% the walk ends facing the way it last walked: a person walks a shortest way with the
% fewest turns and arrives facing along its last hall.  find_turns(K,Q,T,S,H,N): from
% place S, setting off with heading H, a shortest walk to Q arrives facing T after N
% turns on the way (built outwards from R, the place one segment before Q, each step
% one segment further from Q); up to find_turns turns are told apart
find_last(K,Q,T,R) :- find_best_pose(K,Q,T), ahead(R,T,1,Q).
find_turns(K,Q,T,R,T,0) :- find_last(K,Q,T,R).
find_turns(K,Q,T,S,H,N+1) :- find_turns(K,Q,T,X,H2,N), ahead(S,H,1,X), H != H2,
                             N < find_turns, walk_dist(X,Q,D), walk_dist(S,Q,D+1).
find_turns(K,Q,T,S,H,N) :- find_turns(K,Q,T,X,H,N), ahead(S,H,1,X), walk_dist(X,Q,D),
                           walk_dist(S,Q,D+1).
find_fewest(K,Q,S,N) :- find_turns(K,Q,_,S,_,_), N = #min { N2 : find_turns(K,Q,_,S,_,N2) }.
walked(K) :- main_move(K,P,_,Q,_,explicit), step(K,find), P != Q.
walked_facing(K) :- walked(K), main_move(K,P,_,Q,T,_), find_turns(K,Q,T,P,_,N),
                    find_fewest(K,Q,P,N).
walk_turned(K) :- walked(K), not walked_facing(K).

penalty(K,find_goal,2) :- step(K,find), main_move(K,P,H,Q,T,explicit), (P,H) != (Q,T).
penalty(K,find_part,N-B) :- step(K,find), active(K), find_parts(K,N), find_best(K,B), N > B,
                            not find_stays_off(K).
% a search declined after a route: the description fails where the follower stays
penalty(K,expect,3) :- find_stays_off(K).
% where the description does not fully hold at the end of the step (nothing at all
% was seen anywhere, or the step was a check in passing)
unmet(K,expect) :- step(K,find), step_end(K,P,H), find_parts(K,N), not find_met(K,P,H,N).
penalty(K,expect,3) :- step(K,find), unmet(K,expect), not find_search(K).
penalty(K,expect,3) :- step(K,find), unmet(K,expect), not find_best(K,_).
