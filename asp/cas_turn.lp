%*
cas_turn.lp -- the explicit Turn: change heading in place.

Models:  "turn left/right/around" rotates by the direction; "face the blue hall",
         "turn toward the lamp", "turn so that the wall is behind you" (no direction,
         a view goal) turns to a heading where the view holds (turning to look is
         part of the instruction here, so no module infers it); a bare "turn" turns
         to any other heading.  A turn that ends facing a wall when no view asked for
         one costs a little (people rarely mean it).
Reads:   step/2, direction/2, until/2, toward/2, away/2 (instruction facts);
         pose/2, rotate/3, dirsee/4; holds/3 (views.lp).
Defines: main(K,P,H,P,H2,explicit) for turn steps; turn_face_fails(K,P,H);
         penalty(K,facing_wall,C).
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

main(K,P,H,P,H2,explicit) :- step(K,turn), direction(K,D), mid(K,P,H), rotate(H,D,H2).
main(K,P,H,P,H2,explicit) :- step(K,turn), not has_dir(K), has_face(K),
                             mid(K,P,H), heading(H2), not turn_face_fails(K,P,H2).
main(K,P,H,P,H2,explicit) :- step(K,turn), not has_dir(K), not has_face(K),
                             mid(K,P,H), heading(H2), H2 != H.

penalty(K,facing_wall,2) :- step(K,turn), not has_view_goal(K),
                            fin(K,_,_,P,H,explicit), dirsee(P,H,front,wall).
