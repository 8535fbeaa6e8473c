%*
recover.lp -- recovery: a plan that meets most of what was said beats no plan.

Models:  a travel whose until-view or count cannot be met stops elsewhere
         (relaxed): preferably at the end of the hall, else wherever later
         sentences fit best; a turn or travel that cannot be carried out at all,
         or a find (asp/find_goal.lp) when that module is off, is skipped.  Both
         are costly, so they are chosen only when nothing better exists.  Without
         this module an impossible step yields "no plan".
Reads:   step/2, mid/3, fin/6, theading/3, ahead/4, pk/3.
Defines: main(K,P,H,Q,T,relaxed), main(K,P,H,P,H,skip), penalty(K,relaxed,6|7),
         penalty(K,skip,10).
*%

main(K,P,H,Q,T,relaxed) :- step(K,travel), mid(K,P,H), theading(K,H,T),
                           ahead(P,T,D,Q), D >= 1.
main(K,P,H,P,H,skip) :- step(K,turn), mid(K,P,H).
main(K,P,H,P,H,skip) :- step(K,travel), mid(K,P,H).
% a find step (find_goal.lp) switched off or impossible: not done
main(K,P,H,P,H,skip) :- step(K,find), mid(K,P,H).

penalty(K,relaxed,6) :- fin(K,_,_,Q,T,relaxed), pk(Q,T,end).
penalty(K,relaxed,7) :- fin(K,_,_,Q,T,relaxed), not pk(Q,T,end).
penalty(K,skip,10) :- fin(K,_,_,_,_,skip).
