%*
perception.lp -- what the follower sees from a pose (MARCO's perception model).

Models:  from a pose the follower looks down the corridor ahead, place by place while
         a segment continues; at its own place it sees the path (or wall) in each
         direction with its floor and wall picture (the one behind is remembered from
         before turning), and the object standing there.
Reads:   link/3, floor/3, picture/3, object/2, heading/1, rotate/3 (map facts); pose/2,
         open_paths/2, straight/1 (world.lp).
Defines: ahead(P,H,D,Q)    from (P,H) place Q is seen D segments down the corridor
                           (D = 0 is P itself);
         dirsee(P,H,R,X)   from (P,H), in relative direction R (front, left, right,
                           back), X is seen: path, wall, floor(F), pic(W);
         objsee(P,O)       object O stands where the follower is (at P);
         pk(P,H,K)         the place P, seen facing H, is of kind K: intersection
                           (three or four paths, or a corner), corner, deadend, tee
                           (wall ahead, paths left and right), end (wall ahead);
         stretch(P,H,N)    the corridor ahead of (P,H) runs N segments to its end wall
                           (0: a wall in front), how long that way looks;
         rel(H,R,H2)       facing H, the relative direction R is heading H2.
Static:  grounded once per map.  Every other module reads these atoms, never the map
         facts themselves ("views, not maps").
*%

#const maxview = 20.

rel(H,front,H) :- heading(H).
rel(H,left,H2) :- rotate(H,left,H2).
rel(H,right,H2) :- rotate(H,right,H2).
rel(H,back,H2) :- rotate(H,around,H2).

ahead(P,H,0,P) :- pose(P,H).
ahead(P,H,D+1,Q) :- ahead(P,H,D,R), link(R,H,Q), D < maxview.

dirsee(P,H,R,path)     :- pose(P,H), rel(H,R,H2), link(P,H2,_).
dirsee(P,H,R,wall)     :- pose(P,H), rel(H,R,H2), not link(P,H2,_).
dirsee(P,H,R,floor(F)) :- pose(P,H), rel(H,R,H2), link(P,H2,Q), floor(P,Q,F).
dirsee(P,H,R,pic(W))   :- pose(P,H), rel(H,R,H2), link(P,H2,Q), picture(P,Q,W).

objsee(P,O) :- object(P,O).

pk(P,H,intersection) :- pose(P,H), open_paths(P,N), N >= 3.
% where two halls meet at a corner is an intersection too, as directors say
pk(P,H,intersection) :- pose(P,H), open_paths(P,2), not straight(P).
pk(P,H,corner)       :- pose(P,H), open_paths(P,2), not straight(P).
pk(P,H,deadend)      :- pose(P,H), open_paths(P,1).
pk(P,H,tee)          :- dirsee(P,H,front,wall), dirsee(P,H,left,path), dirsee(P,H,right,path).
pk(P,H,end)          :- dirsee(P,H,front,wall).

stretch(P,H,N) :- pose(P,H), N = #max { D : ahead(P,H,D,_) }.
