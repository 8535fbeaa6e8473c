# Objects standing at places.
category: OBJ
concepts:
  barstool: [barstool, bar stool, stool, stools, bench, benches, seat, black bench, bar]
  chair: [chair, chairs, armchair, seat chair]
  easel: [easel, easels, aesal, painting easel, easle, tripod]
  hatrack: [hatrack, hat rack, coat rack, coatrack, coat hanger, rack, hanger, pole, coat stand]
  lamp: [lamp, lamps, light, floor lamp, lampshade, lantern]
  sofa: [sofa, sofas, couch, futon, loveseat, settee]
  # any object at all ("a piece of furniture", "the two objects", "something"):
  # asp/generic.lp
  thing: [thing, things, something, anything, object, objects, item, items, furniture,
          piece of furniture, pieces of furniture, furnishing, furnishings]
