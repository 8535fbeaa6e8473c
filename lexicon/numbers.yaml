# Counts, ordinals and adverbs of repetition; digits and "2nd"-style ordinals are read by text.py.
category: NUM
concepts:
  "1": [one, single, a single, oine]
  "2": [two, couple, a couple, a couple of, both]
  "3": [three, thre, few, a few]
  "4": [four]
  "5": [five]
  "6": [six]
  "7": [seven]
  "8": [eight]
  "9": [nine]
  "10": [ten]
---
category: ORD
concepts:
  "1": [first, next, immediate, nearest, closest, 1st]
  "2": [second, 2nd]
  "3": [third, 3rd]
  "4": [fourth, 4th]
  "5": [fifth, 5th]
  "6": [sixth, 6th]
  "-1": [last, final, farthest, furthest]
---
category: TIMES
concepts:
  "1": [once, one time, a single time]
  "2": [twice, two times]
  "3": [thrice, three times]
  "4": [four times]
  "5": [five times]
  "6": [six times]
  "7": [seven times]
