"""Reading and writing files safely: bounded reads and input limits (:mod:`.limits`),
whole files or nothing on output (:mod:`.atomic`).  The bottom of the house: every
stage reads and writes through these."""
