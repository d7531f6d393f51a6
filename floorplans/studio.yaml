# A studio flat of about 29 m²: one main room (sleeping, living, kitchenette), an entrance hall and
# a bathroom. Interior walls 0.1 m, outer walls 0.2 m, 2.5 m high; doors 0.7–0.8 m.
name: studio
wall_thickness: 0.2
wall_height: 2.5
texture: {seed: 301, kind: pink, scale: 1.0, contrast: 1.0}
rooms:
  - {name: main_room, rect: [0.0, 0.0, 4.2, 5.0]}
  - {name: hall, rect: [4.3, 2.6, 6.0, 5.0]}
  - {name: bathroom, rect: [4.3, 0.0, 6.0, 2.5]}
doors:
  - {name: main_room-hall, rect: [4.2, 3.5, 4.3, 4.3]}      # 0.8 m
  - {name: bathroom-hall, rect: [4.6, 2.5, 5.3, 2.6]}       # 0.7 m
furniture:
  # main room
  - {name: bed, rect: [0.0, 0.0, 1.4, 2.0], z: [0.0, 0.5]}
  - {name: wardrobe, rect: [1.6, 0.0, 2.8, 0.6], z: [0.0, 2.1]}
  - {name: sofa, rect: [3.35, 1.2, 4.2, 3.0], z: [0.0, 0.85]}
  - {name: coffee_table, rect: [2.3, 1.6, 2.9, 2.4], z: [0.4, 0.44], legs: {size: 0.04, inset: 0.03}}
  - {name: kitchen_counter, rect: [0.0, 4.4, 2.6, 5.0], z: [0.0, 0.9]}
  - {name: fridge, rect: [2.6, 4.35, 3.25, 5.0], z: [0.0, 1.85]}
  - {name: dining_table, rect: [1.0, 3.0, 1.8, 3.8], z: [0.71, 0.74], legs: {size: 0.05, inset: 0.03}}
  - {name: chair_west, rect: [0.45, 3.175, 0.9, 3.625], z: [0.42, 0.46], legs: {size: 0.035, inset: 0.02}}
  - {name: chair_east, rect: [1.9, 3.175, 2.35, 3.625], z: [0.42, 0.46], legs: {size: 0.035, inset: 0.02}}
  # hall and bathroom
  - {name: shoe_cabinet, rect: [5.65, 3.2, 6.0, 4.6], z: [0.0, 1.0]}
  - {name: shower, rect: [4.3, 0.0, 5.2, 0.9], z: [0.0, 2.0]}
  - {name: toilet, rect: [5.5, 0.2, 6.0, 0.9], z: [0.0, 0.45]}
  - {name: sink, rect: [5.45, 1.5, 6.0, 2.1], z: [0.0, 0.85]}
dock: [0.3, 2.4, 1.5707963267948966]   # by the left wall between bed and dining area, heading along it
