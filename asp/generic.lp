%*
generic.lp -- generic things: "a piece of furniture", "an object", "something" is any
object.

Models:  directors name an object without saying which ("walk until you reach a piece
         of furniture", "the hall with no furniture"): the What obj(thing) is met by
         every object, wherever views.lp would meet the object named (here, down the
         corridor, down the corridor to one side).  Not a fuzzy meaning (fuzzy.lp, one
         seat for another, can be switched off): "furniture" means any object.
Reads:   view_part/3, lookway/2 (views.lp); pose/2, objsee/2, ahead/4, rel/3
         (perception.lp).
Defines: more part_holds/5 atoms for views.lp.
Helpers: generic_named/0 (some view names a generic thing: nothing here is grounded
         otherwise); some_object(Q) (an object stands at Q).
*%

generic_named :- view_part(_,obj(thing),_).
some_object(Q) :- generic_named, objsee(Q,O).

part_holds(V,obj(thing),R,P,H) :- view_part(V,obj(thing),R), R != front, R != ahead,
                                  some_object(P), pose(P,H).
part_holds(V,obj(thing),R,P,H) :- view_part(V,obj(thing),R), lookway(R,R2), rel(H,R2,H2),
                                  ahead(P,H2,D,Q), D >= 1, some_object(Q).
part_holds(V,obj(thing),front,P,H) :- view_part(V,obj(thing),front), ahead(P,H,D,Q), D >= 1,
                                      some_object(Q).
part_holds(V,obj(thing),ahead,P,H) :- view_part(V,obj(thing),ahead), ahead(P,H,_,Q),
                                      some_object(Q).
