# Structural terms.  PATH: a corridor; UNIT: a counted distance; PLACE: a kind of place;
# FLOORN: the floor itself ("carpet", "floor") which names a path by its texture.
category: PATH
concepts:
  hall: [hall, halls, hallway, hallways, corridor, corridors, alley, alleys, alleyway,
         path, paths, road, roads, street, streets, walkway, aisle, aisles, passage,
         passageway, lane, avenue, route, branch, side alley, side hall, side path,
         side street, hal]
---
category: UNIT
concepts:
  segment: [segment, segments, block, blocks, space, spaces, step, steps, section,
            sections, movement, movements, square, squares, portion, piece, unit, units,
            length, tile space]
---
category: PLACE
concepts:
  intersection: [intersection, intersections, junction, junctions, juncture, crossing,
                 crossroads, crossroad, four way, 4 way, interesection]
  corner: [corner, corners, bend, turn in the hall]
  deadend: [dead end, deadend, dead-end, dead ends, cul de sac]
  tee: [t, t intersection, tee, t junction, t shaped intersection]
  end: [end, ends, ending, far end, very end]
  # a place inside a hall, not at its end
  middle: [middle, midway, halfway, half way, partway, part way, center, centre]
  wall: [wall, walls]
  place: [place, spot, point, location, patch]
  # a region: a stretch of halls that share a floor, a kind of picture or an object
  # (asp/regions.lp); "section(s)" and "part(s)" are a segment after a number or a count
  # word ("two sections", "another section": lexicon.py)
  region: [area, areas, room, rooms, zone, zones, region, regions, expanse, part, parts,
           section, sections]
---
category: FLOORN
concepts:
  floor: [floor, floors, flooring, floored, carpet, carpets, carpeted, carpeting, tile, tiles,
          tiled, tiling, rug, ground, pavement, surface, foored, floord, flor, florr]
