"""Solving: instruction facts + map facts + rule modules -> a plan, with clingo.

The typed fact layer (:mod:`.facts`, the contract every stage shares), the rule modules
and variants (:mod:`.rules`), grounding (:mod:`.grounding`), the planner and its
strategies (:mod:`.planner`: joint and stepwise; :mod:`.windows` for long texts,
:mod:`.batch` for many one-sentence texts, :mod:`.bounded` for a solve that can be
stopped), the canonical choice among equally good plans (:mod:`.canonical`) and the
words for what a plan says (:mod:`.explain`).
"""
