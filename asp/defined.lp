%*
defined.lp -- the inputs (docs/facts.md) that an instruction or a map may leave without
facts: a text with no Verify has no expect/2, a map with no pictures no picture/3.
Only real inputs are declared, so that clingo still reports a predicate that no rule
defines -- a typo in an edited module, or a module switched off that another reads.
Reads:   nothing.
Defines: nothing (#defined declarations only).
*%

#defined sentence/1. #defined reading/3. #defined step/2. #defined start/2.
#defined direction/2. #defined count/2. #defined until/2. #defined path/2.
#defined past/2. #defined toward/2. #defined away/2. #defined pre/2. #defined post/2.
#defined expect/2. #defined winding/1. #defined described/1. #defined goal/2. #defined view/1.
#defined sees/3. #defined unsees/3. #defined object/2. #defined picture/3.
