%*
defined.lp -- predicates that a variant or an instruction may leave without rules
or facts; declaring them keeps clingo from warning when a module is switched off.
*%

#defined sentence/1. #defined reading/3. #defined step/2. #defined start/2.
#defined direction/2. #defined count/2. #defined until/2. #defined path/2.
#defined past/2. #defined toward/2. #defined away/2. #defined pre/2. #defined post/2.
#defined expect/2. #defined winding/1. #defined goal/2. #defined view/1. #defined sees/3. #defined unsees/3.
#defined imp/6. #defined main/6. #defined penalty/3. #defined unmet/2.
#defined travel_dist/2. #defined theading/3. #defined has_face/1.
#defined turn_face_fails/3. #defined described/1. #defined declared/0. #defined object/2. #defined picture/3.
