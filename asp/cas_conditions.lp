%*
cas_conditions.lp -- pre-, while-, post-conditions, purpose clauses and orientation.

Models:  the soft conditions of a step, each a cost when the plan does not meet it
         (recovery: a plan that meets most of what was said beats no plan):
         pre    holds where the step's main phase starts ("at the corner, turn");
         path   the travel starts facing the described path ("down the brick hall")
                and stays on it (while-condition: every segment travelled matches);
         past   the landmark is passed on the way;
         toward the view is ahead when the step starts;
         away   the view is behind the follower when the step ends;
         post   holds when the step ends (purpose clauses: "so that you face ...");
         until  (turns with a direction) holds when the turn ends.
Reads:   pre/2, path/2, past/2, toward/2, away/2, post/2, until/2, step/2, direction/2
         (instruction facts); ahead/4, rotate/3 (perception.lp, map facts); holds/3
         (views.lp); active/1, main_begin/3, step_end/3, main_move/6 (steps.lp);
         travel_heading/3 (cas_travel.lp); unmet/2 (every module's, for its weight).
Defines: unmet(K,C) (a condition kind C of step K is not met), penalty(K,C,W).
Helpers: weight(C,W) (what an unmet condition of kind C costs), passed/1.
*%

weight(pre,4). weight(path,3). weight(while,1). weight(past,3).
weight(toward,3). weight(away,3). weight(post,3). weight(until,3).

unmet(K,pre) :- pre(K,V), active(K), main_begin(K,P,H), not holds(V,P,H).
unmet(K,post) :- post(K,V), active(K), step_end(K,P,H), not holds(V,P,H).
unmet(K,until) :- step(K,turn), direction(K,_), until(K,V), active(K),
                  step_end(K,P,H), not holds(V,P,H).

% a travel starts facing its path and every segment travelled is on it
unmet(K,path) :- step(K,travel), path(K,V), main_move(K,P,H,_,_,explicit),
                 travel_heading(K,H,T), not holds(V,P,T).
unmet(K,while) :- step(K,travel), path(K,V), main_move(K,P,H,Q1,T,explicit), travel_heading(K,H,T),
                  ahead(P,T,D,Q1), ahead(P,T,D2,Q), D2 < D, D2 >= 1, not holds(V,Q,T).

% the landmark of "past" lies strictly before the stop (with "past" alone, the
% stop is chosen just after it by cas_travel.lp)
passed(K) :- step(K,travel), past(K,V), main_move(K,P,H,Q1,T,explicit),
             travel_heading(K,H,T), ahead(P,T,D,Q1), ahead(P,T,D2,Q), D2 < D, holds(V,Q,T).
unmet(K,past) :- step(K,travel), past(K,_), main_move(K,_,_,_,_,explicit), not passed(K).

unmet(K,toward) :- step(K,travel), toward(K,V), main_move(K,P,H,_,_,explicit),
                   travel_heading(K,H,T), not holds(V,P,T).
unmet(K,away) :- away(K,V), active(K), step_end(K,P,H), rotate(H,around,Hb), not holds(V,P,Hb).

penalty(K,C,W) :- unmet(K,C), weight(C,W).
