# Named module sets: which rule files under asp/ a solve loads.  Edit freely; a user's
# --rules DIR may hold its own variants.yaml whose entries add to or replace these.
# A variant lists modules by file stem; `base: NAME` plus `without: [...]` derives one.
# The static modules (world, perception, routes) are grounded once per map.
full:
  modules: [defined, world, perception, routes, views, shapes, fuzzy, regions, generic, steps,
            cas_turn, cas_travel, cas_conditions, verify, infer_turn, infer_travel, explore,
            find, find_goal, winding, recover, prefer, show]
# a search walks where the text gave no route: an implicit travel too
no_implicit_travel:
  base: full
  without: [infer_travel, find, find_goal]
no_implicit_turn:
  base: full
  without: [infer_turn]
explicit_only:
  base: full
  without: [infer_travel, infer_turn, explore, find, find_goal]
# the goal search alone (asp/find_goal.lp) switched off
no_find_goal:
  base: full
  without: [find_goal]
# regions as perception (asp/regions.lp) switched off (the ablation of issue 24): the
# front end still reads "the brick area" as a region, whose views then hold nowhere, so
# this measures what the module's rules add to those readings
no_regions:
  base: full
  without: [regions]
