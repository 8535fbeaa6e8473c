%*
crf_decode.lp -- map-constrained decoding of a tagger's labellings (Shimizu & Haas).

Models:  the CRF front end gives each sentence its n best labellings as readings,
         each costing its score gap to the best (reading/3).  Their decoder "chooses
         the best among the label sequences with a legal path in the map": here a
         labelling is illegal where one of its steps cannot be carried out as its
         label says -- recovery had to skip it or stop its travel elsewhere -- and
         illegal steps are minimised before everything else (priority 3), so an
         illegal best labelling loses to a legal second best, whatever their score
         gap; only where no labelling is legal does the least illegal plan stand.
         Without recover.lp an illegal labelling has no plan at all, same choice.
Reads:   active/1, main_move/6 (steps.lp).
Defines: no predicate; a #minimize of illegal steps (priority 3).
Helpers: illegal(K)  step K of the chosen labelling cannot be carried out as labelled.

The level it adds, as `follow` names the cost vector (above prefer.lp's three):
level 3 illegal: steps of the chosen labelling that cannot be carried out as labelled
*%

illegal(K) :- active(K), main_move(K,_,_,_,_,skip).
illegal(K) :- active(K), main_move(K,_,_,_,_,relaxed).
#minimize { 1@3,K : illegal(K) }.
