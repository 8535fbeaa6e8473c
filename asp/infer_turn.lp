%*
infer_turn.lp -- implicit Turn before a Travel.

Models:  "Go down the brick hallway" said to a follower not facing it needs a Turn
         first; so does any travel that cannot go on from the current heading.
         The module offers a turn in place to any heading with an open path in
         front, at a cost, so the optimiser turns only when that meets more of what
         was said (the path, the until-view, the count) than going straight on.
Reads:   step/2 (instruction facts); dirsee/4, rel/3 (perception.lp); begin/3,
         implicit_move/6 (steps.lp).
Defines: offer_implicit(K,P,H,P,H2,implicit_turn), penalty(K,implicit_turn,1).
*%

offer_implicit(K,P,H,P,H2,implicit_turn) :- step(K,travel), begin(K,P,H), rel(H,R,H2), R != front,
                                            dirsee(P,H,R,path).
penalty(K,implicit_turn,1) :- implicit_move(K,_,_,_,_,implicit_turn).
