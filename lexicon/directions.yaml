# Directions and sides.
category: DIR
concepts:
  left: [left, lft, lt, left hand, leftward, leftwards, left hand side]
  right: [right, rt, right hand, rightward, rightwards, right hand side]
  around: [around, round, about face]
  forward: [forward, forwards, foward, straight, ahead, onward, onwards, straight ahead,
            straight forward, farther, further]
  back: [back, backward, backwards]
  front: [front, in front, in front of]
