%*
winding.lp -- follow a winding hall round its corners.

Models:  "all the way down the winding hall", "follow the curving hall to the dead end":
         a travel said of a winding hall goes on round each corner (where the hall
         turns: two paths at a right angle) instead of stopping at the first.  Its
         implicit phase follows the hall leg by leg (a straight stretch, then the turn
         onto the corner's other path) up to the last corner, where the travel's own
         straight stretch begins; the executor walks that route (as for find.lp).  A
         travel said of a winding hall that does not follow it, where it could, costs
         more.
Reads:   winding/1 (instruction facts); ahead/4, pk/3, dirsee/4, rel/3 (perception.lp);
         begin/3, implicit_move/6, offer_implicit/6 (steps.lp and this module's offers).
Defines: offer_implicit(K,P,H,Q,T,winding), penalty(K,unwound,2).
Helpers: corner_turn(Q,T,T2)  arriving at corner Q along T, the hall turns onto T2;
         winding_corner(K,P,H,Q,T,L)  from (P,H), L legs along the hall reach corner Q,
                                      turned onto T;
         goes_on/5, can_wind/1, wound/1.
*%

#const wind_legs = 8.

corner_turn(Q,T,T2) :- pk(Q,T,corner), dirsee(Q,T,R,path), R != back, rel(T,R,T2).

winding_corner(K,P,H,Q,T2,1) :- winding(K), begin(K,P,H), rel(H,_,T), ahead(P,T,D,Q), D >= 1,
                                corner_turn(Q,T,T2).
winding_corner(K,P,H,Q2,T2,L+1) :- winding_corner(K,P,H,Q,T,L), L < wind_legs,
                                   ahead(Q,T,D,Q2), D >= 1, corner_turn(Q2,T,T2), Q2 != P.
goes_on(K,P,H,Q,T) :- winding_corner(K,P,H,Q,T,_), ahead(Q,T,D,Q2), D >= 1, corner_turn(Q2,T,_).
offer_implicit(K,P,H,Q,T,winding) :- winding_corner(K,P,H,Q,T,_), not goes_on(K,P,H,Q,T).

can_wind(K) :- begin(K,P,H), offer_implicit(K,P,H,_,_,winding).
wound(K) :- implicit_move(K,_,_,_,_,winding).
penalty(K,unwound,2) :- can_wind(K), not wound(K).
