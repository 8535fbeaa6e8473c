"""The second approach to reading route instructions (Shimizu & Haas 2006): tagging.

Every token of a sentence gets a BIO label of an action from a small inventory
(:mod:`.inventory`, documented in ``docs/crf.md``); a linear-chain CRF scores label
sequences (:mod:`.features`, :mod:`.model`); the n best label sequences become
alternative readings of the sentence whose cost is the CRF's score gap, and the
answer-set planner picks the best-scoring labelling whose plan is legal from the start
pose (``asp/crf_decode.lp``) -- Shimizu & Haas's map-constrained Viterbi written as
rules.  Training labels come from the corpus's gold path segments, not from hand
annotation (:mod:`.derive`).  :mod:`.baseline` is their hand-written rule baseline;
:mod:`.tagger` makes either a front end of the ASP follower (registered in
:mod:`marco_asp.language.frontend`), building the instruction model of
:mod:`marco_asp.language.instructions` as the rule grammar does.

One file per concern: ``tokens`` (words and their lexicon classes), ``inventory``
(labels, chunks), ``derive`` (labels from gold paths), ``features``, ``model``
(train, save, load, n-best), ``steps`` (labels -> steps of the instruction model),
``baseline``, ``tagger`` (the front ends), ``measures`` (exact / overlap match).  The
three-front-end table is :mod:`marco_asp.experiments.front_ends`.
"""
