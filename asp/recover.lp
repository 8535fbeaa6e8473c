%*
recover.lp -- recovery: a plan that meets most of what was said beats no plan.

Models:  a travel whose until-view or count cannot be met stops elsewhere
         (relaxed): preferably at the end of the hall, else wherever later
         sentences fit best; a turn or travel that cannot be carried out at all,
         or a find (asp/find_goal.lp) when that module is off, is skipped.  Both
         are costly, so they are chosen only when nothing better exists.  Without
         this module an impossible step yields "no plan".
Reads:   step/2 (instruction facts); ahead/4, pk/3 (perception.lp); main_begin/3,
         main_move/6 (steps.lp); travel_heading/3 (cas_travel.lp).
Defines: offer_main(K,P,H,Q,T,relaxed), offer_main(K,P,H,P,H,skip),
         penalty(K,relaxed,6|7), penalty(K,skip,10).
Solving: a text is first solved without this module, and that plan is kept when it
         costs less than the cheapest recovery move (6 here: the planner reads it from
         the penalties below, marco_asp/solving/recovery.py); else with it.  A shape
         that analysis does not model (a charge with another condition, a move of
         another module's kind) turns that off: the plans stay the same, only slower.
*%

offer_main(K,P,H,Q,T,relaxed) :- step(K,travel), main_begin(K,P,H), travel_heading(K,H,T),
                                 ahead(P,T,D,Q), D >= 1.
offer_main(K,P,H,P,H,skip) :- step(K,turn), main_begin(K,P,H).
offer_main(K,P,H,P,H,skip) :- step(K,travel), main_begin(K,P,H).
% a find step (find_goal.lp) switched off or impossible: not done
offer_main(K,P,H,P,H,skip) :- step(K,find), main_begin(K,P,H).

penalty(K,relaxed,6) :- main_move(K,_,_,Q,T,relaxed), pk(Q,T,end).
penalty(K,relaxed,7) :- main_move(K,_,_,Q,T,relaxed), not pk(Q,T,end).
penalty(K,skip,10) :- main_move(K,_,_,_,_,skip).
