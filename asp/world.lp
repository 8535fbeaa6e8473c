%*
world.lp -- the map as the rules see it: poses and the shape of each place.

Models:  which headings exist at which places, how many paths meet at a place and
         whether a two-way place is a straight hall or a corner.
Reads:   place/1, link/3, heading/1, rotate/3 (map facts, docs/facts.md).
Defines: pose(P,H)   the follower can stand at P facing H;
         open_paths(P,N)  N paths leave place P;
         straight(P) two of P's paths are opposite each other.
Static:  grounded once per map (see marco_asp/solving/grounding.py).
*%

pose(P,H) :- place(P), heading(H).
open_paths(P,N) :- place(P), N = #count { H : link(P,H,_) }.
straight(P) :- link(P,H,_), rotate(H,around,H2), link(P,H2,_).
