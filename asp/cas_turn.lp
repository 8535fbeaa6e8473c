%*
cas_turn.lp -- the explicit Turn: change heading in place.

Models:  "turn left/right/around" rotates by the direction; "face the blue hall",
         "turn toward the lamp", "turn so that the wall is behind you" (no direction,
         a view goal) turns to a heading where the view holds (turning to look is
         part of the instruction here, so no module infers it); a bare "turn" turns
         to any other heading.  Facing a hall whose floor runs both ways means its
         longer stretch.  A turn that ends facing a wall when no view asked for
         one costs a little (people rarely mean it).
Reads:   step/2, direction/2, until/2, toward/2, away/2, sees/3 (instruction facts);
         heading/1, rotate/3 (map facts); pose/2, dirsee/4, ahead/4 (perception.lp);
         holds/3 (views.lp); main_begin/3, main_move/6, has_view_goal/1 (steps.lp).
Defines: offer_main(K,P,H,P,H2,explicit) for turn steps; has_face(K) (a turn K without
         direction faces, or turns its back to, a view); turn_face_fails(K,P,H) (at
         (P,H) that view does not hold); penalty(K,facing_wall,2),
         penalty(K,shorter_stretch,1).
Helpers: has_dir/1, face_view/2, back_view/2, face_floor/2; floor_run(K,P,H,F,D) (floor
         F goes on D segments ahead of (P,H)), run_length(K,P,H,F,N) (N: the whole
         run), longest_run/4.
*%

has_dir(K) :- direction(K,_).
face_view(K,V) :- step(K,turn), until(K,V).
face_view(K,V) :- step(K,turn), toward(K,V).
back_view(K,V) :- step(K,turn), away(K,V).
has_face(K) :- face_view(K,_).
has_face(K) :- back_view(K,_).

% a heading at which the views of a turn without direction do not hold
turn_face_fails(K,P,H) :- face_view(K,V), pose(P,H), not holds(V,P,H).
turn_face_fails(K,P,H) :- back_view(K,V), rotate(H,around,Hb), pose(P,H), not holds(V,P,Hb).

offer_main(K,P,H,P,H2,explicit) :- step(K,turn), direction(K,D), main_begin(K,P,H), rotate(H,D,H2).
offer_main(K,P,H,P,H2,explicit) :- step(K,turn), not has_dir(K), has_face(K),
                                   main_begin(K,P,H), heading(H2), not turn_face_fails(K,P,H2).
offer_main(K,P,H,P,H2,explicit) :- step(K,turn), not has_dir(K), not has_face(K),
                                   main_begin(K,P,H), heading(H2), H2 != H.

penalty(K,facing_wall,2) :- step(K,turn), not has_view_goal(K),
                            main_move(K,_,_,P,H,explicit), dirsee(P,H,front,wall).

% "face the (long) red hallway" where the red floor runs both ways: the hall meant is
% its longer stretch
face_floor(K,F) :- face_view(K,V), sees(V,floor(F),front).
floor_run(K,P,H,F,1) :- face_floor(K,F), main_begin(K,P,_), heading(H), dirsee(P,H,front,floor(F)).
floor_run(K,P,H,F,D+1) :- floor_run(K,P,H,F,D), ahead(P,H,D,Q), dirsee(Q,H,front,floor(F)).
run_length(K,P,H,F,N) :- floor_run(K,P,H,F,_), N = #max { D : floor_run(K,P,H,F,D) }.
longest_run(K,P,F,N) :- run_length(K,P,_,F,_), N = #max { L : run_length(K,P,_,F,L) }.
penalty(K,shorter_stretch,1) :- step(K,turn), main_move(K,P,_,P,H,explicit), run_length(K,P,H,F,L),
                                longest_run(K,P,F,M), L < M.
