# Verbs by the simple action they ask for.  go: travel; turn: turn in place; face: turn
# until a view holds; take: "take/make/hang a left" (a turn) or "take the blue path" (a
# travel); follow: travel along; reach: arriving verbs that end a travel ("until you
# reach"); search: look for a described place (find); see: perception (verify); stop:
# declare the goal; place: "place your back".
category: VERB
concepts:
  go: [go, goes, going, went, goin, goi, walk, walks, walking, walked, move, moves, moving,
       moved, head, heading, proceed, proceeding, travel, travelling, traveling, continue,
       continuing, keep going, keep walking, keep moving, keep, run, advance, resume,
       drive, get going, carry on, come, comes, coming, enter, exit, leave,
       go down, wander, cross, navigate, venture]
  turn: [turn, turns, turning, tunr, rotate, rotating, pivot, spin, swing, veer, hang, bear]
  face: [face, faces, orient, orientate, orienting, look, looking, position yourself,
         orient yourself, align]
  take: [take, taek, tke, make, makes, hook]
  follow: [follow, follows, following, followed, trace]
  reach: [reach, reaches, reached, rech, hit, hits, arrive, arrives, arrived, get to, gets to,
          come to, comes to, arrive at, arrives at, arrived at, run into, meet, meets, bump into, encounter,
          get, gets, end up]
  search: [find, finds, locate, look for, looking for, search for, searching for, seek,
           hunt for]
  see: [see, sees, seeing, notice, view, observe, find yourself]
  stop: [stop, stops, halt, wait, stay, rest]
  place: [place, put, stand, set, keep your back]
