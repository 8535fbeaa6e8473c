# Floor textures: concept (docs/facts.md floor name) -> the ways directors name it.
# Worked out from the corpus: which floor the gold paths travel or face when a name is used
# (e.g. "black"/"stone" go along gravel, "octagon" faces yellow, "bare concrete" is concrete).
category: FLOOR
concepts:
  blue: [blue, blue tiled, blue tile, blue tiles, bvlue, navy, aqua, turquoise]
  brick: [brick, bricks, bricked, red brick, red, brown brick, red stone, rust]
  concrete: [concrete, bare concrete, bare, cement, plain cement, plain, white cement,
             white, regular concrete, grey concrete, gray concrete, cinder,
             # a floor with nothing on it is the plain one
             no tiles, no tile, without tiles, untiled, unpainted, unpainted floor]
  flower: [flower, flowers, flowered, flowery, floral, pink, pink flowered, rose, roses,
           pink flower, pnk]
  grass: [grass, grassy, green, green grass, lawn, turf]
  gravel: [gravel, stone, stones, rock, rocks, rocky, black, grey stone, gray stone,
           grey, gray, pebble, pebbles, slate]
  wood: [wood, wooden, brown, wood floored, hardwood, oak, timber, brown wooden, hexagonal,
         hexagonally, parquet]
  yellow: [yellow, octagon, octagonal, honeycomb, green octagon, olive green octagon,
           yellow octagon, gold, golden]
