%*
show.lp -- the plan atoms (docs/facts.md), and nothing else.
Reads:   chosen/2, begin/3, done/3, impl/6, fin/6, unmet/2, penalty/3, declared/0.
*%

#show.
#show chosen/2.
#show step(K,T) : step(K,T), active(K).
#show direction(K,D) : direction(K,D), active(K).
#show final/2.
#show begin/3.
#show do(K,implicit,P,H) : impl(K,_,_,P,H,M), M != none.
#show do(K,main,P,H) : done(K,P,H).
#show inferred(K,M) : impl(K,_,_,_,_,M), M != none.
#show skipped(K) : fin(K,_,_,_,_,skip).
#show relaxed(K) : fin(K,_,_,_,_,relaxed).
#show unmet/2.
#show penalty/3.
#show declared/0.
