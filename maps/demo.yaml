name: Demo
# An original demo environment in the style of the SAIL maps (not Grid, L or Jelly).
# Every long hall has one floor along its length; wall pictures come in runs.
# Headings: 0 -> y-1 (up in the drawing), 90 -> x+1 (right), 180 -> y+1, 270 -> x-1.
# A right turn adds 90.  See maps/README.md for the format.
#
#       x=0     x=1     x=2     x=3     x=4     x=5     x=6     x=7
# y=0           6-------o-------4-------o-------o-------o-------1    blue hall
#               |               |(lamp)         |
# y=1           o               o               B
#               |gravel         |wood           |concrete
# y=2           H               o               o
#               |               |               |
# y=3   C-------o-------o-------o-------o-------7-------o-------3    brick hall
#       |grass                  |               |       |yellow
# y=4   o                       S               o       o
#       |                       |               |       |
# y=5   2                       o-------5-------o-------E            flower hall
#
# 1..7 named positions (4 stands at the lamp); o a place; objects: H hatrack,
# B barstool, C chair, S sofa, E easel.  Dead ends: 1, 2, 3.
places:
  # the blue hall, y = 0, from position 1 (east dead end) west to position 6 (corner)
  - {at: [1, 0], position: 6}
  - {at: [2, 0]}
  - {at: [3, 0], object: lamp, position: 4}
  - {at: [4, 0]}
  - {at: [5, 0]}
  - {at: [6, 0]}
  - {at: [7, 0], position: 1}
  # the gravel hall, x = 1, from the blue hall's west corner down to the brick hall
  - {at: [1, 1]}
  - {at: [1, 2], object: hatrack}
  # the wood hall, x = 3, from the lamp south to the flower hall
  - {at: [3, 1]}
  - {at: [3, 2]}
  - {at: [3, 4], object: sofa}
  - {at: [3, 5]}
  # the concrete hall, x = 5, from the blue hall south to the flower hall
  - {at: [5, 1], object: barstool}
  - {at: [5, 2]}
  - {at: [5, 4]}
  - {at: [5, 5]}
  # the brick hall, y = 3, from the grass corner east to position 3 (dead end)
  - {at: [0, 3], object: chair}
  - {at: [1, 3]}
  - {at: [2, 3]}
  - {at: [3, 3]}
  - {at: [4, 3]}
  - {at: [5, 3], position: 7}
  - {at: [6, 3]}
  - {at: [7, 3], position: 3}
  # the grass hall, x = 0, south from the chair to position 2 (dead end)
  - {at: [0, 4]}
  - {at: [0, 5], position: 2}
  # the flower hall, y = 5, and the yellow hall, x = 6, closing the south-east loop
  - {at: [4, 5], position: 5}
  - {at: [6, 4]}
  - {at: [6, 5], object: easel}
segments:
  # blue hall: fish at the east end, towers in the middle, butterflies at the west end
  - {from: [6, 0], to: [7, 0], floor: blue, picture: fish}
  - {from: [5, 0], to: [6, 0], floor: blue, picture: fish}
  - {from: [4, 0], to: [5, 0], floor: blue, picture: tower}
  - {from: [3, 0], to: [4, 0], floor: blue, picture: tower}
  - {from: [2, 0], to: [3, 0], floor: blue, picture: butterfly}
  - {from: [1, 0], to: [2, 0], floor: blue, picture: butterfly}
  # gravel hall
  - {from: [1, 0], to: [1, 1], floor: gravel, picture: butterfly}
  - {from: [1, 1], to: [1, 2], floor: gravel, picture: butterfly}
  - {from: [1, 2], to: [1, 3], floor: gravel, picture: butterfly}
  # wood hall
  - {from: [3, 0], to: [3, 1], floor: wood, picture: tower}
  - {from: [3, 1], to: [3, 2], floor: wood, picture: tower}
  - {from: [3, 2], to: [3, 3], floor: wood, picture: fish}
  - {from: [3, 3], to: [3, 4], floor: wood, picture: fish}
  - {from: [3, 4], to: [3, 5], floor: wood}
  # concrete hall
  - {from: [5, 0], to: [5, 1], floor: concrete, picture: fish}
  - {from: [5, 1], to: [5, 2], floor: concrete, picture: fish}
  - {from: [5, 2], to: [5, 3], floor: concrete, picture: tower}
  - {from: [5, 3], to: [5, 4], floor: concrete, picture: tower}
  - {from: [5, 4], to: [5, 5], floor: concrete, picture: butterfly}
  # brick hall
  - {from: [0, 3], to: [1, 3], floor: brick, picture: butterfly}
  - {from: [1, 3], to: [2, 3], floor: brick, picture: butterfly}
  - {from: [2, 3], to: [3, 3], floor: brick, picture: fish}
  - {from: [3, 3], to: [4, 3], floor: brick, picture: fish}
  - {from: [4, 3], to: [5, 3], floor: brick, picture: tower}
  - {from: [5, 3], to: [6, 3], floor: brick, picture: tower}
  - {from: [6, 3], to: [7, 3], floor: brick}
  # grass hall
  - {from: [0, 3], to: [0, 4], floor: grass, picture: fish}
  - {from: [0, 4], to: [0, 5], floor: grass, picture: fish}
  # flower hall
  - {from: [3, 5], to: [4, 5], floor: flower, picture: butterfly}
  - {from: [4, 5], to: [5, 5], floor: flower, picture: butterfly}
  - {from: [5, 5], to: [6, 5], floor: flower, picture: tower}
  # yellow hall
  - {from: [6, 3], to: [6, 4], floor: yellow, picture: tower}
  - {from: [6, 4], to: [6, 5], floor: yellow}
