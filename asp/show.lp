%*
show.lp -- the plan atoms (docs/facts.md), and nothing else.
Reads:   step/2, direction/2 (instruction facts); chosen/2, active/1, begin/3,
         step_end/3, implicit_move/6, main_move/6, final/2 (steps.lp); unmet/2,
         penalty/3 (the modules'); declared/0 (verify.lp).
Shows:   chosen/2, step/2, direction/2, begin/3, do/4, inferred/2, skipped/1,
         relaxed/1, unmet/2, penalty/3, declared/0, final/2.
*%

#show.
#show chosen/2.
#show step(K,T) : step(K,T), active(K).
#show direction(K,D) : direction(K,D), active(K).
#show final/2.
#show begin/3.
#show do(K,implicit,P,H) : implicit_move(K,_,_,P,H,M), M != none.
#show do(K,main,P,H) : step_end(K,P,H).
#show inferred(K,M) : implicit_move(K,_,_,_,_,M), M != none.
#show skipped(K) : main_move(K,_,_,_,_,skip).
#show relaxed(K) : main_move(K,_,_,_,_,relaxed).
#show unmet/2.
#show penalty/3.
#show declared/0.
