%*
regions.lp -- regions as the follower perceives them: "the brick area", "the room with
the towers", "the area with the sofa", its end and its middle.

Models:  a region is not a place but a stretch of the map that shares a floor, a kind of
         picture or an object.  A place is in the region of a floor or a picture when a
         segment at the place has it (looking round from where one stands: the place
         where two floors meet is in both); in the region of an object when the object
         stands there or one segment away.  Seen from a pose, the region lies in a
         direction when the path that way has its floor or picture (an object's region:
         the object is seen down the corridor that way); ahead when the follower is in
         it or the corridor ahead has it.  Walking through a region, its end is where
         the path behind is in it and the path ahead is not (another floor or a wall);
         its middle where the paths ahead and behind are both in it.  Every judgement
         is made from what is seen at the pose itself, so the checker judges it from
         the simulator's view of one place.
Reads:   view_part/3, relative_direction/1, lookway/2 (views.lp); pose/2, ahead/4,
         dirsee/4, objsee/2, rel/3 (perception.lp).
Defines: more part_holds/5 atoms for views.lp (What region(X), region_end(X),
         region_middle(X), X a floor(F), pic(W) or obj(O)).
Helpers: region_named(X) (some view names the region of X: nothing here is grounded for
         a text without regions); feature_region(X) (a region of a floor or picture);
         in_region(P,X) (place P is in the region of X).
*%

region_named(X) :- view_part(_,region(X),_).
region_named(X) :- view_part(_,region_end(X),_).
region_named(X) :- view_part(_,region_middle(X),_).
feature_region(floor(F)) :- region_named(floor(F)).
feature_region(pic(W))   :- region_named(pic(W)).

% -- membership: a segment at the place has the feature, or the object is near -------
in_region(P,X)      :- feature_region(X), pose(P,H), dirsee(P,H,_,X).
in_region(P,obj(O)) :- region_named(obj(O)), pose(P,H), ahead(P,H,D,Q), D <= 1, objsee(Q,O).

% -- in the region (here), or seeing it in a direction ------------------------------
part_holds(V,region(X),R,P,H) :- view_part(V,region(X),R), R = (here;any), in_region(P,X),
                                 pose(P,H).
part_holds(V,region(X),R,P,H) :- view_part(V,region(X),R), feature_region(X),
                                 relative_direction(R), dirsee(P,H,R,X).
part_holds(V,region(X),side,P,H) :- view_part(V,region(X),side), feature_region(X),
                                    dirsee(P,H,left,X).
part_holds(V,region(X),side,P,H) :- view_part(V,region(X),side), feature_region(X),
                                    dirsee(P,H,right,X).
part_holds(V,region(X),ahead,P,H) :- view_part(V,region(X),ahead), in_region(P,X), pose(P,H).
part_holds(V,region(X),ahead,P,H) :- view_part(V,region(X),ahead), feature_region(X),
                                     ahead(P,H,_,Q), dirsee(Q,H,front,X).
% an object's region that way: the object down the corridor that way
part_holds(V,region(obj(O)),front,P,H) :- view_part(V,region(obj(O)),front), ahead(P,H,D,Q),
                                          D >= 1, objsee(Q,O).
part_holds(V,region(obj(O)),R,P,H) :- view_part(V,region(obj(O)),R), lookway(R,R2),
                                      rel(H,R2,H2), ahead(P,H2,D,Q), D >= 1, objsee(Q,O).
part_holds(V,region(obj(O)),ahead,P,H) :- view_part(V,region(obj(O)),ahead), ahead(P,H,_,Q),
                                          objsee(Q,O).

% -- walking through it: its end and its middle -------------------------------------
part_holds(V,region_end(X),R,P,H) :- view_part(V,region_end(X),R), R = (here;any),
                                     feature_region(X), dirsee(P,H,back,X),
                                     not dirsee(P,H,front,X).
part_holds(V,region_middle(X),R,P,H) :- view_part(V,region_middle(X),R), R = (here;any),
                                        feature_region(X), dirsee(P,H,back,X),
                                        dirsee(P,H,front,X).
