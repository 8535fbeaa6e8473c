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
         objsee/2, pk/3, rel/3 (perception.lp).
Defines: holds(V,P,H)  view V holds at pose (P,H); lookway(R,R2): a side or behind
         (R) is looked at in the relative direction R2.
*%

cond(V,X,R) :- sees(V,X,R).
cond(V,X,R) :- unsees(V,X,R).

reld(front;left;right;back).
structure(intersection;corner;deadend;tee;end).
dfeat(path;wall).
dfeat(floor(F)) :- cond(_,floor(F),_).
dfeat(pic(W))   :- cond(_,pic(W),_).

% paths, walls, floors and pictures: in a direction, on a side, anywhere here, ahead
sat(V,X,R,P,H)     :- cond(V,X,R), dfeat(X), reld(R), dirsee(P,H,R,X).
sat(V,X,side,P,H)  :- cond(V,X,side), dfeat(X), dirsee(P,H,left,X).
sat(V,X,side,P,H)  :- cond(V,X,side), dfeat(X), dirsee(P,H,right,X).
sat(V,X,any,P,H)   :- cond(V,X,any), dfeat(X), dirsee(P,H,_,X).
sat(V,X,here,P,H)  :- cond(V,X,here), dfeat(X), X != wall, dirsee(P,H,_,X).
sat(V,wall,here,P,H) :- cond(V,wall,here), dirsee(P,H,front,wall).
sat(V,X,ahead,P,H) :- cond(V,X,ahead), dfeat(X), X != wall,
                      ahead(P,H,_,Q), dirsee(Q,H,front,X).
% down the corridor the side paths' floors show, not the pictures along them
ispic(pic(W)) :- dfeat(pic(W)).
sat(V,X,ahead,P,H) :- cond(V,X,ahead), dfeat(X), X != wall, not ispic(X),
                      ahead(P,H,_,Q), dirsee(Q,H,left,X).
sat(V,X,ahead,P,H) :- cond(V,X,ahead), dfeat(X), X != wall, not ispic(X),
                      ahead(P,H,_,Q), dirsee(Q,H,right,X).
sat(V,X,ahead,P,H) :- cond(V,X,ahead), ispic(X), dirsee(P,H,left,X).
sat(V,X,ahead,P,H) :- cond(V,X,ahead), ispic(X), dirsee(P,H,right,X).
sat(V,wall,ahead,P,H) :- cond(V,wall,ahead), dirsee(P,H,front,wall).

% objects: at this place, down the corridor, or down the corridor to one side
sat(V,obj(O),R,P,H) :- cond(V,obj(O),R), R != front, R != ahead, objsee(P,O), pose(P,H).
% the way looked down for a side or behind (objects here, kinds of place in shapes.lp)
lookway(left,left). lookway(right,right). lookway(back,back).
lookway(side,left). lookway(side,right).
sat(V,obj(O),R,P,H) :- cond(V,obj(O),R), lookway(R,R2), rel(H,R2,H2),
                       ahead(P,H2,D,Q), D >= 1, objsee(Q,O).
sat(V,obj(O),front,P,H) :- cond(V,obj(O),front), ahead(P,H,D,Q), D >= 1, objsee(Q,O).
sat(V,obj(O),ahead,P,H) :- cond(V,obj(O),ahead), ahead(P,H,_,Q), objsee(Q,O).

% kinds of place: here, or down the corridor
% (seen to one side or behind: shapes.lp)
sat(V,X,R,P,H) :- cond(V,X,R), structure(X), R = (here;any), pk(P,H,X).
sat(V,X,front,P,H) :- cond(V,X,front), structure(X), ahead(P,H,D,Q), D >= 1, pk(Q,H,X).
sat(V,X,ahead,P,H) :- cond(V,X,ahead), structure(X), ahead(P,H,_,Q), pk(Q,H,X).

fails(V,P,H) :- sees(V,X,R), pose(P,H), not sat(V,X,R,P,H).
fails(V,P,H) :- unsees(V,X,R), sat(V,X,R,P,H).
holds(V,P,H) :- view(V), pose(P,H), not fails(V,P,H).
