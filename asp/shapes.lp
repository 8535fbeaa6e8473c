%*
shapes.lp -- the shapes of places that directors name, as view descriptions.

Models:  MARCO's places and paths as the follower sees them by looking round from where
         it stands (turning in place shows each way's corridor; what was seen is
         remembered), beyond the kinds of place of perception.lp:
         middle        a place inside a hall, not at its end: the hall goes on ahead
                       and behind ("in the middle of the hall", "halfway down");
         K at a side   a kind of place K (deadend, end, intersection, corner, tee) seen
                       down the corridor that way: "a dead end to your left" is a
                       branch ending in a dead end, the hall it opens from is here;
         long, short   that way the corridor runs further (less far) than the other
                       way along the same hall ("the longer end of the hall", "the
                       short red hallway"), or than the ways across where a wall is
                       opposite; for a side hall, than the hall the follower stands in
                       ("a short alley to the right", a branch off a longer hall);
         between(X,Y)  X down the corridor one way and Y the opposite way (X, Y an
                       object obj(O), obj(thing) for any object, or a kind of place):
                       "between the bench and the lamp", "between two intersections",
                       "between the two objects".
Reads:   view_part/3, relative_direction/1, structure/1, lookway/2 (views.lp); pose/2,
         ahead/4, dirsee/4, objsee/2, pk/3, stretch/3, rel/3 (perception.lp).
Defines: more part_holds/5 atoms for views.lp.
Helpers: inside(P,H) (P is inside a hall: paths ahead and behind); sizing/0 (some view
         names a length); way_len(P,H,R,N) (the corridor in relative direction R is N
         segments long); against/2, across/2, measured/4, other_len/4 (what a way is
         measured against); longer_way/3, shorter_way/3, sizeway/2; between_end(X) (X
         is one end of a between(X,Y)), seen_way/3.
*%

% -- middle: inside a hall, here or down the corridor ------------------------------
inside(P,H) :- dirsee(P,H,front,path), dirsee(P,H,back,path).
part_holds(V,middle,R,P,H) :- view_part(V,middle,R), R != front, R != ahead, inside(P,H).
part_holds(V,middle,front,P,H) :- view_part(V,middle,front), ahead(P,H,D,Q), D >= 1, inside(Q,H).
part_holds(V,middle,ahead,P,H) :- view_part(V,middle,ahead), ahead(P,H,_,Q), inside(Q,H).

% -- a kind of place seen down the corridor to one side or behind -------------------
part_holds(V,X,R,P,H) :- view_part(V,X,R), structure(X), lookway(R,R2), rel(H,R2,H2),
                         ahead(P,H2,D,Q), D >= 1, pk(Q,H2,X).

% -- long and short: how far each way runs ------------------------------------------
sizing :- view_part(_,long,_).
sizing :- view_part(_,short,_).
way_len(P,H,R,N) :- sizing, rel(H,R,H2), stretch(P,H2,N).
% what a way is measured against: the other end of the same hall, or (for a side
% hall) the longer stretch of the hall the follower stands in; with a wall opposite
% (at the hall's end, or facing a side hall), the ways across
against(front,back). against(back,front).
against(left,front). against(left,back). against(right,front). against(right,back).
across(front,left). across(front,right). across(back,left). across(back,right).
measured(P,H,R,R2) :- against(R,R2), way_len(P,H,R,_).
measured(P,H,R,R2) :- across(R,R2), against(R,R3), way_len(P,H,R3,0).
other_len(P,H,R,M) :- way_len(P,H,R,_), relative_direction(R),
                      M = #max { N : measured(P,H,R,R2), way_len(P,H,R2,N) }.
longer_way(P,H,R)  :- way_len(P,H,R,N), other_len(P,H,R,M), N > M.
shorter_way(P,H,R) :- way_len(P,H,R,N), N >= 1, other_len(P,H,R,M), N < M.
% "ahead", "here" or "any" of a length mean the way in front; "side" either side
sizeway(R,R) :- relative_direction(R).
sizeway(R,front) :- R = (ahead;here;any).
sizeway(side,left). sizeway(side,right).
part_holds(V,long,R,P,H)  :- view_part(V,long,R), sizeway(R,R2), longer_way(P,H,R2).
part_holds(V,short,R,P,H) :- view_part(V,short,R), sizeway(R,R2), shorter_way(P,H,R2).

% -- between two things, one each way along a hall ----------------------------------
between_end(X) :- view_part(_,between(X,_),_).
between_end(Y) :- view_part(_,between(_,Y),_).
seen_way(P,H,obj(O)) :- between_end(obj(O)), ahead(P,H,D,Q), D >= 1, objsee(Q,O).
seen_way(P,H,obj(thing)) :- between_end(obj(thing)), ahead(P,H,D,Q), D >= 1, objsee(Q,O).
seen_way(P,H,X) :- between_end(X), structure(X), ahead(P,H,D,Q), D >= 1, pk(Q,H,X).
part_holds(V,between(X,Y),R,P,H) :- view_part(V,between(X,Y),R), R != front, R != ahead, pose(P,H),
                                    seen_way(P,H2,X), rel(H2,back,H3), seen_way(P,H3,Y).
