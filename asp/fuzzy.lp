%*
fuzzy.lp -- fuzzy meanings: a seat named is any seat.

Models:  directors name the furniture loosely ("the chair" for the sofa, "the stool"
         for a chair; MARCO's "chair, bench or stool"): an object of a kind (here the
         seats: chair, sofa, barstool) expected in a view is also met by another
         object of the same kind.  Switch it off (--without fuzzy) to read objects
         strictly.
Reads:   view_part/3, lookway/2 (views.lp); pose/2, objsee/2, ahead/4, rel/3
         (perception.lp).
Defines: more part_holds/5 atoms for views.lp.
Helpers: kind_of(O,K) (object O is of kind K), alike(O,O2) (two objects of one kind).
*%

kind_of(chair,seat). kind_of(sofa,seat). kind_of(barstool,seat).
alike(O,O2) :- kind_of(O,K), kind_of(O2,K), O != O2.

part_holds(V,obj(O),R,P,H) :- view_part(V,obj(O),R), R != front, R != ahead, alike(O,O2),
                              objsee(P,O2), pose(P,H).
part_holds(V,obj(O),R,P,H) :- view_part(V,obj(O),R), lookway(R,R2), rel(H,R2,H2), alike(O,O2),
                              ahead(P,H2,D,Q), D >= 1, objsee(Q,O2).
part_holds(V,obj(O),front,P,H) :- view_part(V,obj(O),front), alike(O,O2), ahead(P,H,D,Q), D >= 1,
                                  objsee(Q,O2).
part_holds(V,obj(O),ahead,P,H) :- view_part(V,obj(O),ahead), alike(O,O2), ahead(P,H,_,Q),
                                  objsee(Q,O2).
