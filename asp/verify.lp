%*
verify.lp -- Verify and Declare-goal.

Models:  a Verify step checks its expected view where the follower stands (a soft
         check: in a joint solve it steers earlier choices towards plans whose
         views match what was said); Declare-goal stops and declares the goal.
         Neither moves the follower.
Reads:   step/2, expect/2 (instruction facts); holds/3 (views.lp); main_begin/3,
         active/1 (steps.lp); unmet/2 (its own).
Defines: offer_main(K,P,H,P,H,explicit) for verify and declare steps; unmet(K,expect);
         penalty(K,expect,3); declared/0 (the plan declares the goal).
*%

offer_main(K,P,H,P,H,explicit) :- step(K,verify), main_begin(K,P,H).
offer_main(K,P,H,P,H,explicit) :- step(K,declare), main_begin(K,P,H).

unmet(K,expect) :- step(K,verify), expect(K,V), active(K), main_begin(K,P,H), not holds(V,P,H).
penalty(K,expect,3) :- unmet(K,expect).

declared :- step(K,declare), active(K).
