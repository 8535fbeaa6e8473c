# Words that carry no route content of their own: the grammar reads the tag, not the word.
category: DET
concepts:
  the: [the, teh, th, a, an, this, that, these, those, its, their, another, antoher, any,
        each, some, same, other, said]
---
category: POSN
concepts:
  position: [position, pos, postion, postition, positon, spot number, location number]
  # the goal named as a noun: "your goal is the chair" is "position ? is the chair"
  goal: [goal, your goal, the goal, destination, your destination, the destination, target,
         your target, the target, final destination, your final destination]
---
category: PRON
concepts:
  it: [it, itself, there, here, them, they, one, which, that one, this one]
  you: [you, your, yourself, yours, i, me, we, u, he, she]
---
category: CONJ
concepts:
  and: [and, plus, but, also, as well as, along with, or, nor, while]
  then: [then, next, now, afterwards, after that, and then, once there, once here, from there,
         from here, from that point, at that point, thereafter]
---
category: BE
concepts:
  be: [is, are, be, am, was, were, been, being, s, will, should, would, could, can, may,
       might, must, shall, ll, re, do, does, did, done, appear, appears, seem, seems, become,
       has to, have to, need to, want to, going to, now, also, still, then be]
---
category: NEG
concepts:
  "no": ["no", not, nothing, none, without, never, doesn, don, isn, aren, t go, cannot,
         empty, blank, vacant, no longer]
---
category: MOD
concepts:
  # how far a hall runs: the long or the short way ("the longer end of the hall")
  long: [long, longer, longest, longetr]
  short: [short, shorter, shortest]
  # a hall that turns corner after corner
  winding: [winding, curving, twisting, twisty, curvy, windy, zigzag, zig zag, meandering]
  other: [big, small, large, wide, narrow, perpendicular,
          intersecting, side, main, whole,
         entire, only, new, previous, same, far, very, lovely,
         dark, bright, solid, pretty, colored, coloured, patterned, painted, hexagon,
         dotted, normal, regular, tall, open, visible, sure, certain,
         directly, exactly, just, all, about, roughly, approximately]
---
category: FILL
concepts:
  filler: [please, okay, ok, well, so, again, too, however, though, although, maybe, probably,
           believe, think, guess, hopefully, regardless, of course, perspective, able,
           possible, really, actually, quite, still, almost, sure, certain, way, ways,
           direction, directions, choice, choices, option, options,
           for, as, like, kind, sort, either, even, just, which, whose, who, what,
           many, more, much, most, less, total, click, series, together, brings, leads, lead,
           form, forms, located,
           standing, sitting, hanging, hang, visible, distance, top, bottom, stem,
           is at, off of, out, up, let, lets, let s, "yes",
           # "right" meaning correct, not a side: "if you are in the right place"
           the right place, the right spot, the right position, the right track,
           the right way, right place, right spot, the correct place, the correct spot]
---
# Verbs that say where two halls meet ("until it intersects with the grey hall", "until it
# crosses the black"): read with the hall that is met (frames.py)
category: MEET
concepts:
  meet: [intersect, intersects, intersected, intersecting, crosses, meets, joins]
