%*
views.lp -- when a view description holds (the conditions of every CAS).

Models:  a view description V (docs/facts.md) is the conjunction of what it expects
         (sees/3) and does not expect (unsees/3); it holds at a pose when every
         expectation is met by what the follower perceives there.  Objects stand at
         places: an object at the follower's place is beside it, so it is "here" and to
         every side; "front" means down the corridor (one segment or more), "ahead"
         also includes here; an object to the left, right or behind may also be seen
         down the corridor that way, looking round from here ("until the easel is on
         your right").
Reads:   view/1, sees/3, unsees/3 (instruction facts); pose/2, ahead/4, dirsee/4,
         objsee/2, pk/3, rel/3 (perception.lp); part_holds/5 (its own, shapes.lp's and
         fuzzy.lp's).
Defines: holds(V,P,H)  view V holds at pose (P,H);
         view_part(V,X,R)  V expects X at R, or expects it not there (its sees and
                           unsees atoms);
         part_holds(V,X,R,P,H)  that part of V is met at pose (P,H);
         lookway(R,R2)  a side or behind (R) is looked at in the relative direction R2;
         relative_direction(R) (front, left, right, back); structure(X) (a kind of
         place: intersection, corner, deadend, tee, end).
Helpers: direction_feature(X) (what is seen in a direction: path, wall, floor(F),
         pic(W)), is_picture/1, fails/3.
*%

view_part(V,X,R) :- sees(V,X,R).
view_part(V,X,R) :- unsees(V,X,R).

relative_direction(front;left;right;back).
structure(intersection;corner;deadend;tee;end).
direction_feature(path;wall).
direction_feature(floor(F)) :- view_part(_,floor(F),_).
direction_feature(pic(W))   :- view_part(_,pic(W),_).

% paths, walls, floors and pictures: in a direction, on a side, anywhere here, ahead
part_holds(V,X,R,P,H)     :- view_part(V,X,R), direction_feature(X), relative_direction(R),
                             dirsee(P,H,R,X).
part_holds(V,X,side,P,H)  :- view_part(V,X,side), direction_feature(X), dirsee(P,H,left,X).
part_holds(V,X,side,P,H)  :- view_part(V,X,side), direction_feature(X), dirsee(P,H,right,X).
part_holds(V,X,any,P,H)   :- view_part(V,X,any), direction_feature(X), dirsee(P,H,_,X).
part_holds(V,X,here,P,H)  :- view_part(V,X,here), direction_feature(X), X != wall, dirsee(P,H,_,X).
part_holds(V,wall,here,P,H) :- view_part(V,wall,here), dirsee(P,H,front,wall).
part_holds(V,X,ahead,P,H) :- view_part(V,X,ahead), direction_feature(X), X != wall,
                             ahead(P,H,_,Q), dirsee(Q,H,front,X).
% down the corridor the side paths' floors show, not the pictures along them
is_picture(pic(W)) :- direction_feature(pic(W)).
part_holds(V,X,ahead,P,H) :- view_part(V,X,ahead), direction_feature(X), X != wall,
                             not is_picture(X), ahead(P,H,_,Q), dirsee(Q,H,left,X).
part_holds(V,X,ahead,P,H) :- view_part(V,X,ahead), direction_feature(X), X != wall,
                             not is_picture(X), ahead(P,H,_,Q), dirsee(Q,H,right,X).
part_holds(V,X,ahead,P,H) :- view_part(V,X,ahead), is_picture(X), dirsee(P,H,left,X).
part_holds(V,X,ahead,P,H) :- view_part(V,X,ahead), is_picture(X), dirsee(P,H,right,X).
part_holds(V,wall,ahead,P,H) :- view_part(V,wall,ahead), dirsee(P,H,front,wall).

% objects: at this place, down the corridor, or down the corridor to one side
part_holds(V,obj(O),R,P,H) :- view_part(V,obj(O),R), R != front, R != ahead, objsee(P,O), pose(P,H).
% the way looked down for a side or behind (objects here, kinds of place in shapes.lp)
lookway(left,left). lookway(right,right). lookway(back,back).
lookway(side,left). lookway(side,right).
part_holds(V,obj(O),R,P,H) :- view_part(V,obj(O),R), lookway(R,R2), rel(H,R2,H2),
                              ahead(P,H2,D,Q), D >= 1, objsee(Q,O).
part_holds(V,obj(O),front,P,H) :- view_part(V,obj(O),front), ahead(P,H,D,Q), D >= 1, objsee(Q,O).
part_holds(V,obj(O),ahead,P,H) :- view_part(V,obj(O),ahead), ahead(P,H,_,Q), objsee(Q,O).

% kinds of place: here, or down the corridor
% (seen to one side or behind: shapes.lp)
part_holds(V,X,R,P,H) :- view_part(V,X,R), structure(X), R = (here;any), pk(P,H,X).
part_holds(V,X,front,P,H) :- view_part(V,X,front), structure(X), ahead(P,H,D,Q), D >= 1, pk(Q,H,X).
part_holds(V,X,ahead,P,H) :- view_part(V,X,ahead), structure(X), ahead(P,H,_,Q), pk(Q,H,X).

fails(V,P,H) :- sees(V,X,R), pose(P,H), not part_holds(V,X,R,P,H).
fails(V,P,H) :- unsees(V,X,R), part_holds(V,X,R,P,H).
holds(V,P,H) :- view(V), pose(P,H), not fails(V,P,H).
