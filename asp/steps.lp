%*
steps.lp -- the plan skeleton: readings, the order of steps, two phases per step.

Models:  the planner picks one reading per sentence; the chosen readings' steps run
         in order (sentence by sentence, step by step).  Each step runs in two
         phases: an implicit phase (actions the text leaves unsaid, offered by the
         infer_*, explore, find and winding modules as offer_implicit/6; one of them
         is chosen as implicit_move/6) and a main phase (the step itself, offered by
         the cas_*, verify, find_goal and recover modules as offer_main/6; one is
         chosen as main_move/6; docs/facts.md, "Extension points").  Instead of simple
         actions at time points, a phase is a move between two poses: a turn in
         place or a straight travel down a seen corridor, which the executor expands
         into simple actions.  Ground size is linear in the number of steps.
Reads:   sentence/1, reading/3, step/2, count/2, until/2, post/2, toward/2, away/2,
         start/2 (instruction and start facts); offer_implicit/6, offer_main/6 (other
         modules' offers, and its own).
Defines: chosen(S,R), active(K), begin(K,P,H) (pose before K), main_begin(K,P,H)
         (after the implicit phase), step_end(K,P,H) (after the step),
         implicit_move(K,P,H,P2,H2,M) and main_move(K,P,H,P2,H2,T) (the moves chosen
         for the two phases), offer_implicit(K,P,H,P,H,none) (doing nothing is always
         offered), final(P,H), step_count(K,N) (the count of K, default 1),
         has_view_goal(K), follows(K,K2) (K2 may come right after K).
Helpers: has_reading/1, next_step/2, last_step/3, prev_sentence/2, has_sentence/0,
         first_sentence/1, last_sentence/1, sentence_end(S,P,H) (pose after sentence S),
         implicit_made/3, main_made/3 (a move was chosen from that pose).
*%

has_reading(S) :- reading(S,_,_).
1 { chosen(S,R) : reading(S,R,_) } 1 :- has_reading(S).
active(s(S,R,I)) :- step(s(S,R,I),_), chosen(S,R).

next_step(s(S,R,I),s(S,R,I+1)) :- step(s(S,R,I),_), step(s(S,R,I+1),_).
last_step(S,R,s(S,R,I)) :- step(s(S,R,I),_), not step(s(S,R,I+1),_).
prev_sentence(S-1,S) :- sentence(S).
% the step that may come right after K (the next one of its reading, or the first
% of a reading of the next sentence)
follows(K,K2) :- next_step(K,K2).
follows(K,s(S+1,R2,1)) :- last_step(S,R,K), step(s(S+1,R2,1),_).

has_sentence :- sentence(_).
first_sentence(S) :- S = #min { X : sentence(X) }, sentence(S).
sentence_end(S-1,P,H) :- start(P,H), first_sentence(S).
sentence_end(S,P,H) :- sentence(S), not has_reading(S), prev_sentence(S0,S), sentence_end(S0,P,H).
sentence_end(S,P,H) :- chosen(S,R), last_step(S,R,K), step_end(K,P,H).
begin(s(S,R,1),P,H) :- chosen(S,R), prev_sentence(S0,S), sentence_end(S0,P,H).
begin(K2,P,H) :- active(K), next_step(K,K2), step_end(K,P,H).

last_sentence(S) :- S = #max { X : sentence(X) }, sentence(S).
final(P,H) :- last_sentence(S), sentence_end(S,P,H).
final(P,H) :- start(P,H), not has_sentence.

% The implicit phase: doing nothing is always offered.
offer_implicit(K,P,H,P,H,none) :- begin(K,P,H).
% Exactly one, said as a free choice, "not two" and "not none": the same answer sets as
% the bounds "1 { ... } 1" on the choice or a "#count != 1", whose translations clingo
% searches more slowly (on the first 40 L paragraphs from four headings, in one process:
% 1.10 of this form's time with the bounds, 1.06 with the count != 1).
{ implicit_move(K,P,H,P2,H2,M) : offer_implicit(K,P,H,P2,H2,M) } :- begin(K,P,H).
:- begin(K,P,H), 2 #count { P2,H2,M : implicit_move(K,P,H,P2,H2,M) }.
:- begin(K,P,H), not implicit_made(K,P,H).
implicit_made(K,P,H) :- implicit_move(K,P,H,_,_,_).
main_begin(K,P2,H2) :- implicit_move(K,_,_,P2,H2,_).

% The main phase: exactly one of the moves the step allows from where it starts.
{ main_move(K,P,H,P2,H2,T) : offer_main(K,P,H,P2,H2,T) } :- main_begin(K,P,H).
:- main_begin(K,P,H), 2 #count { P2,H2,T : main_move(K,P,H,P2,H2,T) }.
:- main_begin(K,P,H), not main_made(K,P,H).
main_made(K,P,H) :- main_move(K,P,H,_,_,_).
step_end(K,P2,H2) :- main_move(K,_,_,P2,H2,_).

step_count(K,N) :- count(K,N).
step_count(K,1) :- step(K,_), not count(K,_).
has_view_goal(K) :- until(K,_).
has_view_goal(K) :- post(K,_).
has_view_goal(K) :- toward(K,_).
has_view_goal(K) :- away(K,_).
