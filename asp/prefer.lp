%*
prefer.lp -- preferences among plans.

Models:  first, the least cost of what the plan fails to honour plus what it had to
         infer (penalty/3: skipped steps, unmet conditions, implicit actions) and
         the readings' preference costs; among equally good plans, the shortest
         (fewest segments travelled), then the fewest turns.
Reads:   penalty/3, chosen/2, reading/3, travel_dist/2, begin/3, done/3.
Defines: nothing (optimisation statements only).
*%

#minimize { W@2,K,C : penalty(K,C,W) }.
#minimize { C@2,S,reading : chosen(S,R), reading(S,R,C) }.
#minimize { D@1,K,dist : travel_dist(K,D) }.
#minimize { 1@0,K,turned : begin(K,P,H), done(K,P2,H2), H != H2 }.
