# Wall pictures along segments; PICN are the nouns for "picture" itself.
category: PIC
concepts:
  butterfly: [butterfly, butterflies, butterflys, moth, moths]
  fish: [fish, fishes, fishs]
  tower: [tower, towers, eiffel tower, eiffel towers, eiffel, eifel tower]
---
category: PICN
concepts:
  picture: [picture, pictures, pic, pics, painting, paintings, photo, photos, poster,
            posters, hanging, hangings, image, images, print, prints, artwork, wallpaper]
