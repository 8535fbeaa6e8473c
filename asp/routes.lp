%*
routes.lp -- how far one place is from another: in straight legs and in segments.

Models:  what the searches (find.lp, find_goal.lp) ask about the map alone.  They used
         to work it out again for every step of every text, from every pose where the
         described place holds, which was most of a paragraph's grounding; the map
         does not change, so it is worked out once here.
         A leg is a turn onto an open path and a travel straight down it, any
         number of segments (what the follower sees down a corridor, ahead/4).
Reads:   place/1 (map facts); ahead/4 (perception.lp).
Defines: legs_to(R,Q,T,L)  from place R the pose (Q,T) is reached in L legs at the
                           fewest (1 .. find_legs), the last one travelling along T;
         legs_near(R,Q,L)  from place R place Q is reached in L legs at the fewest
                           (1 .. find_legs), arriving along any heading;
         walk_dist(R,Q,D)  the shortest walk from place R to place Q is D segments
                           (0 .. find_reach; a place further away has none).
Helpers: leg(R,S) (place S lies straight down a corridor from place R);
         legs_to_any/4, legs_near_any/3, walk_any/3 (every number of legs or segments
         a route may take: only the steps towards the above).
Static:  grounded once per map; a grounding receives only the static atoms its rules
         read (marco_asp/solving/grounding.py, static_parts), so the helpers above cost
         nothing per text.
*%

#const find_legs = 3.
#const find_reach = 16.

leg(R,S) :- ahead(R,_,N,S), N >= 1.

legs_to_any(R,Q,T,1) :- ahead(R,T,N,Q), N >= 1.
legs_to_any(R,Q,T,L+1) :- legs_to_any(S,Q,T,L), L < find_legs, leg(R,S).
legs_to(R,Q,T,L) :- legs_to_any(R,Q,T,_), L = #min { L2 : legs_to_any(R,Q,T,L2) }.

legs_near_any(R,Q,1) :- leg(R,Q).
legs_near_any(R,Q,L+1) :- legs_near_any(S,Q,L), L < find_legs, leg(R,S).
legs_near(R,Q,L) :- legs_near_any(R,Q,_), L = #min { L2 : legs_near_any(R,Q,L2) }.

walk_any(Q,Q,0) :- place(Q).
walk_any(R,Q,D+1) :- walk_any(S,Q,D), D < find_reach, ahead(R,_,1,S).
walk_dist(R,Q,D) :- walk_any(R,Q,_), D = #min { D2 : walk_any(R,Q,D2) }.
