# Condition words: prepositions and subordinators that make a pre-, while-, until- or
# post-condition of an action, and fixed phrases that name a view ("your back to the wall").
category: PREP
concepts:
  at: [at, upon, once at, once you are at, once you reach, once you get to]
  when: [when, whe, whne, once, as soon as, after you, if, where, whenever]
  until: [until, till, til, untill, unitl, unti, util, tilll, up to, as far as]
  to: [to, tot, ot, unto]
  into: [into, tinto, in to]
  onto: [onto, on to]
  toward: [toward, towards, towad, towars, tward, in the direction of, facing toward]
  past: [past, passing, pst, beyond, by, after passing, pass by]
  away: [away from, away]
  along: [along, down, up, through, throughout, over, across, the length of]
  "on": ["on", in, inside, within]
  with: [with, witht, wiht, containing, contains, contain, conataining, containg, contained,
         has, have, having, holding, featuring, which has, that has]
  of: [of]
  from: [from, out of, "off"]
  after: [after, beyond that]
  before: [before, just before, prior to]
  between: [between]
  # outside a region ("the sofa outside the blue area"; "not in the X area" is read so too)
  outside: [outside, outside of]
  near: [near, next to, beside, close to, alongside, adjacent to]
  facing: [facing]
  so: [so, so that, such that, in such a way that, in order that]
  backto: [with your back to, your back to, your back is to, your back is against, your back is toward,
           your back is facing, your back against, with your back against,
           back to, back against, with back to, with the back to]
---
category: SIDE
concepts:
  left: [to your left, on your left, to the left, on the left, at your left, your left,
         the left, left side, on your left side, to your left side, left of you]
  right: [to your right, on your right, to the right, on the right, at your right, your right,
          the right, right side, on your right side, to your right side, right of you]
  side: [to either side, on either side, on both sides, either side, to the side,
         on the side, both sides, one side, either sides, on either sides, to either sides,
         both side, on both side, to the sides, on the sides, the sides, sides]
  back: [behind, behind you, at your back, to your back, on your back, at your rear,
         in back of you, your back]
  front: [in front of you, in front, ahead of you, before you, directly ahead,
          straight ahead of you, in front of]
---
category: TEEPHRASE
concepts:
  tee: [can only go left or right, can only go right or left, only go left or right,
        only go right or left, can only turn left or right, can only turn right or left,
        either go left or right, either go right or left, only either go right or left,
        only either go left or right, can go only left or right, can go only right or left,
        left or right, right or left]
---
category: DECL
concepts:
  declare: [you are there, you re there, you are here, you have arrived, you will be there,
            you are done, that is it, this is it, that s it, there you are, you made it,
            you have reached it,
            you should be there, you should be done, you are at your destination, done,
            finished, you re done]
---
category: ENDPHRASE
concepts:
  end: [all the way, all the way down, the whole way, as far as you can, as far as you can go,
        as far as possible,
        until you can go no further, until you cannot go any further, until it ends,
        until the hall ends, until the end]
  # as far as the hall itself goes: round its corners, to where it really ends
  whole: [as far as it will go, as far as it goes, for as far as it will go,
          for as far as it goes, as long as it will go, for as long as it will go,
          as far as the hall goes, as far as the hallway goes]
