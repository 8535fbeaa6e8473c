%*
cas_travel.lp -- the explicit Travel: move straight down the corridor being faced.

Models:  travel forward (or back: turn around first) and stop where the
         instruction says: at the N-th place where the until-view holds (counted
         from the next place; counting the current place too is a costlier
         reading), after N segments ("twice", "two blocks"), just past a landmark,
         or -- with no termination -- where the next step's precondition first
         holds (look-ahead), at the end of the described path (its floor changes or
         the hall ends), one segment, or the end of the hall.  Travel
         never leaves the corridor the follower sees (ahead/4).
Reads:   step/2, direction/2, count/2, until/2, path/2, past/2, pre/2, toward/2,
         expect/2 (instruction facts); heading/1, rotate/3 (map facts); pose/2,
         ahead/4, pk/3 (perception.lp); holds/3 (views.lp); step_count/2, follows/2,
         active/1, main_begin/3, main_move/6 (steps.lp).
Defines: travel_heading(K,H,T)  travel K begun facing H goes along heading T (T = H, or
                                behind for "go back");
         offer_main(K,P,H,Q,T,explicit) for travel steps; travel_dist(K,D) (segments
         travelled); penalty(K,stop,C).
Helpers: travel_start(K,P,T)  where travel K may start: its main phase's place and
                              travel heading;
         stop(K,P,T,D,C)      stopping D segments ahead of P along T costs C;
         best_stop/5          the cheapest of those stops (cheaper_stop/5: there is a
                              cheaper one);
         has_until/1, has_count/1, has_past/1, open_ended/1; until_fails/3,
         until_match/4, until_rank/5, until_match_past/4, until_rank_past/5;
         past_fails/3, past_match/4, past_match_before/4, first_past/4; path_breaks/4,
         path_breaks_before/4, run_end/4; next_cond/3, has_next_cond/2,
         next_pre_fails/4, next_pre_at/4, next_pre_before/4; names_path/1,
         followed_by_move/1.
*%

travel_heading(K,H,H)  :- step(K,travel), heading(H), not direction(K,back).
travel_heading(K,H,H2) :- step(K,travel), direction(K,back), rotate(H,around,H2).

% where travel K may start: (P,T) = where its main phase begins, along its travel heading
% (a grounding guard)
travel_start(K,P,T) :- main_begin(K,P,H), travel_heading(K,H,T).

has_until(K) :- step(K,travel), until(K,_).
has_count(K) :- step(K,travel), count(K,_).
has_past(K)  :- step(K,travel), past(K,_).

% -- until a view: the N-th match, counted from the next place -------------------
until_fails(K,Q,T) :- step(K,travel), until(K,V), pose(Q,T), not holds(V,Q,T).
until_match(K,P,T,D) :- travel_start(K,P,T), has_until(K), ahead(P,T,D,Q), D >= 1,
                        not until_fails(K,Q,T).
until_rank(K,P,T,D,N) :- until_match(K,P,T,D), N = #count { D2 : until_match(K,P,T,D2), D2 <= D }.
stop(K,P,T,D,0) :- until_rank(K,P,T,D,N), step_count(K,N).
% ... or counting the place where the follower stands as the first
stop(K,P,T,D,1) :- travel_start(K,P,T), has_until(K), step_count(K,N), N > 1,
                   not until_fails(K,P,T), until_rank(K,P,T,D,N-1).

% ... and with a landmark to pass ("past the lamp to the intersection"): the N-th
% match after the first place where the landmark is seen
until_match_past(K,P,T,D) :- until_match(K,P,T,D), has_past(K), first_past(K,P,T,D0), D > D0.
until_rank_past(K,P,T,D,N) :- until_match_past(K,P,T,D),
                              N = #count { D2 : until_match_past(K,P,T,D2), D2 <= D }.
stop(K,P,T,D,0) :- until_rank_past(K,P,T,D,N), step_count(K,N).

% -- a counted distance in segments ----------------------------------------------
stop(K,P,T,N,0) :- has_count(K), not has_until(K), count(K,N),
                   ahead(P,T,N,_), travel_start(K,P,T).
% ... or counted from a landmark to pass ("one block past the lamp": the lamp, then
% one block more), the other reading of a count with "past"
stop(K,P,T,D0+N,1) :- has_count(K), has_past(K), not has_until(K), count(K,N),
                      first_past(K,P,T,D0), ahead(P,T,D0+N,_).

% -- past a landmark: stop at the next place after it (further on costs more) ----
past_fails(K,Q,T) :- step(K,travel), past(K,V), pose(Q,T), not holds(V,Q,T).
past_match(K,P,T,D) :- travel_start(K,P,T), has_past(K), ahead(P,T,D,Q), not past_fails(K,Q,T).
first_past(K,P,T,D) :- past_match(K,P,T,D), not past_match_before(K,P,T,D).
past_match_before(K,P,T,D) :- past_match(K,P,T,D), past_match(K,P,T,D2), D2 < D.
stop(K,P,T,D+1,0) :- has_past(K), not has_until(K), not has_count(K), first_past(K,P,T,D),
                     ahead(P,T,D+1,_).
stop(K,P,T,D,2)   :- has_past(K), not has_until(K), not has_count(K), first_past(K,P,T,D0),
                     ahead(P,T,D,_), D > D0+1.

% -- no termination: the end of the described path, one segment, or the hall's end
open_ended(K) :- step(K,travel), not has_until(K), not has_count(K), not has_past(K).
path_breaks(K,P,T,D) :- travel_start(K,P,T), open_ended(K), path(K,V), ahead(P,T,D,Q),
                        not holds(V,Q,T).
run_end(K,P,T,D) :- path_breaks(K,P,T,D), D >= 1,
                    not path_breaks_before(K,P,T,D).
path_breaks_before(K,P,T,D) :- path_breaks(K,P,T,D), path_breaks(K,P,T,D2), D2 < D, D2 >= 1.
stop(K,P,T,D,0) :- run_end(K,P,T,D).
% look ahead: an open travel ends where the next step's precondition first holds
% ("go down the hall. at the chair, turn left"; "... the first intersection is 7")
% or where what the next sentence says you should see first holds ("walk on. you
% should see a chair in front of you")
next_cond(K,K2,V) :- open_ended(K), follows(K,K2), pre(K2,V).
next_cond(K,K2,V) :- open_ended(K), follows(K,K2), step(K2,verify), expect(K2,V).
has_next_cond(K,K2) :- next_cond(K,K2,_).
next_pre_fails(K,K2,Q,T) :- next_cond(K,K2,V), pose(Q,T), not holds(V,Q,T).
next_pre_at(K,P,T,D) :- travel_start(K,P,T), has_next_cond(K,K2), active(K2),
                        ahead(P,T,D,Q), D >= 1, not next_pre_fails(K,K2,Q,T).
stop(K,P,T,D,0) :- next_pre_at(K,P,T,D), not next_pre_before(K,P,T,D).
next_pre_before(K,P,T,D) :- next_pre_at(K,P,T,D), next_pre_at(K,P,T,D2), D2 < D.
stop(K,P,T,D,1) :- travel_start(K,P,T), open_ended(K), ahead(P,T,D,Q), D >= 1, pk(Q,T,end).
stop(K,P,T,1,1) :- travel_start(K,P,T), open_ended(K), ahead(P,T,1,_).
stop(K,P,T,D,2) :- travel_start(K,P,T), open_ended(K), ahead(P,T,D,_), D >= 1.

% an open travel that names only its path, followed by another move, may just
% orient onto the path: the step that follows says how far ("take the blue path.
% go forward two segments")
names_path(K) :- path(K,_).
names_path(K) :- toward(K,_).
followed_by_move(K) :- open_ended(K), names_path(K), follows(K,K2), active(K2), step(K2,travel).
followed_by_move(K) :- open_ended(K), names_path(K), follows(K,K2), active(K2), step(K2,turn).
stop(K,P,T,0,0) :- travel_start(K,P,T), followed_by_move(K).

% the cheapest reading of stopping there.  Written as "no cheaper stop" rather than a
% #min: which stops exist depends on where the plan begins the travel, and clingo grounds
% a #min over such atoms as a rule per value with helper atoms for the aggregate (on the
% first 40 L paragraphs from four headings: solving -19%, grounding -3%, the same plans)
best_stop(K,P,T,D,C) :- stop(K,P,T,D,C), not cheaper_stop(K,P,T,D,C).
cheaper_stop(K,P,T,D,C) :- stop(K,P,T,D,C), stop(K,P,T,D,C2), C2 < C.

offer_main(K,P,H,Q,T,explicit) :- step(K,travel), main_begin(K,P,H), travel_heading(K,H,T),
                                  best_stop(K,P,T,D,_), ahead(P,T,D,Q).

travel_dist(K,D) :- step(K,travel), main_move(K,P,H,Q,T,explicit), travel_heading(K,H,T),
                    ahead(P,T,D,Q).
penalty(K,stop,C) :- step(K,travel), main_move(K,P,H,Q,T,explicit), travel_heading(K,H,T),
                     ahead(P,T,D,Q), best_stop(K,P,T,D,C), C > 0.
