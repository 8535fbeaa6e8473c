%*
verify.lp -- Verify and Declare-goal.

Models:  a Verify step checks its expected view where the follower stands (a soft
         check: in a joint solve it steers earlier choices towards plans whose
         views match what was said); Declare-goal stops and declares the goal.
         Neither moves the follower.
Reads:   step/2, expect/2, main_begin/3, holds/3, active/1.
Defines: offer_main(K,P,H,P,H,explicit) for verify and declare steps; unmet(K,expect);
         penalty(K,expect,3); declared.
*%

offer_main(K,P,H,P,H,explicit) :- step(K,verify), main_begin(K,P,H).
offer_main(K,P,H,P,H,explicit) :- step(K,declare), main_begin(K,P,H).

unmet(K,expect) :- step(K,verify), expect(K,V), active(K), main_begin(K,P,H), not holds(V,P,H).
penalty(K,expect,3) :- unmet(K,expect).

declared :- step(K,declare), active(K).
