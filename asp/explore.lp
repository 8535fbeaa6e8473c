%*
explore.lp -- exploration and find: look for what a turn should face.

Models:  "Face the chair" where no heading here shows the chair: walk on (ahead,
         or after turning to another open path) to the nearest place from which a
         heading shows it, then make the turn there.  Costlier than the other
         implicit actions, as it is a search.
Reads:   step/2, direction/2 (instruction facts); pose/2, ahead/4, rel/3, dirsee/4
         (perception.lp); begin/3, implicit_move/6, offer_implicit/6 (steps.lp and
         this module's offers); has_face/1, turn_face_fails/3 (cas_turn.lp).
Defines: offer_implicit(K,P,H,Q,T,explore), penalty(K,explore,C).
Helpers: can_face(K,P) (some heading at P shows what turn K should face),
         explore_dir/5, explore_hit/5, explore_hit_before/5, explore_cost/6.
*%

can_face(K,P) :- step(K,turn), has_face(K), pose(P,H), not turn_face_fails(K,P,H),
                 not direction(K,_).
explore_dir(K,P,H,H,2) :- step(K,turn), has_face(K), not direction(K,_), begin(K,P,H),
                          not can_face(K,P).
explore_dir(K,P,H,T,3) :- step(K,turn), has_face(K), not direction(K,_), begin(K,P,H),
                          not can_face(K,P), rel(H,R,T), R != front, dirsee(P,H,R,path).
explore_hit(K,P,H,T,D) :- explore_dir(K,P,H,T,_), ahead(P,T,D,Q), D >= 1, can_face(K,Q).
offer_implicit(K,P,H,Q,T,explore) :- explore_hit(K,P,H,T,D), ahead(P,T,D,Q),
                                     not explore_hit_before(K,P,H,T,D).
explore_hit_before(K,P,H,T,D) :- explore_hit(K,P,H,T,D), explore_hit(K,P,H,T,D2), D2 < D.
explore_cost(K,P,H,Q,T,C) :- offer_implicit(K,P,H,Q,T,explore), explore_dir(K,P,H,T,C).
penalty(K,explore,C) :- implicit_move(K,P,H,Q,T,explore), explore_cost(K,P,H,Q,T,C).
