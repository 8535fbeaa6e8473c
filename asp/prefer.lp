%*
prefer.lp -- preferences among plans.

Models:  first, the least cost of what the plan fails to honour plus what it had to
         infer (penalty/3: skipped steps, unmet conditions, implicit actions) and
         the readings' preference costs; among equally good plans, the shortest
         (fewest segments travelled), then the fewest turns.
Reads:   reading/3 (instruction facts); penalty/3 (every module's); travel_dist/2
         (cas_travel.lp, find_goal.lp); walked/1, walk_turned/1 (find_goal.lp); chosen/2,
         implicit_move/6, main_move/6 (steps.lp).
Defines: no predicate; the optimisation statements.
Helpers: turned(K,Phase) (a phase of K changes heading).

The levels, as `follow` names the cost vector (highest priority first):
level 2 penalty: what the plan fails to honour or had to infer, plus reading costs
level 1 distance: segments travelled by the explicit travel and find steps (relaxed and implicit
        moves are charged as penalty instead)
level 0 turns: phases that change heading
*%

#minimize { W@2,K,C : penalty(K,C,W) }.
#minimize { C@2,S,reading : chosen(S,R), reading(S,R,C) }.
#minimize { D@1,K,dist : travel_dist(K,D) }.
% a walk round corners (a search, find_goal.lp) has turned when it does not end facing
% the way it last walked, whatever heading it set out with
turned(K,main) :- main_move(K,_,H,_,H2,_), H != H2, not walked(K).
turned(K,main) :- walk_turned(K).
turned(K,implicit) :- implicit_move(K,_,H,_,H2,_), H != H2.
#minimize { 1@0,K,Phase : turned(K,Phase) }.
% every level is in every cost vector, even where nothing is charged at it (clingo
% drops a level with no element), so the vector can be read by the names above
#minimize { 0@2,level; 0@1,level; 0@0,level }.
