# Apartment A: a three-room apartment of about 61 m² (living room, bedroom, study, kitchen,
# bathroom), all rooms off one corridor. Interior walls 0.1 m, outer walls 0.2 m, 2.5 m high;
# doors 0.7–0.9 m. Furniture at robot height: tables and chairs stand on legs (the robot passes
# under their tops), sofa, beds, wardrobe, shelves and counters are solid from the floor.
#
#   y 4.9–8.0   bedroom [0, 3.8]   | bathroom [3.9, 5.9] | study [6.0, 8.0]
#   y 3.7–4.8   corridor (hall) across the whole width
#   y 0.0–3.6   living room [0, 4.8]                | kitchen [4.9, 8.0]
name: apartment_a
wall_thickness: 0.2
wall_height: 2.5
texture: {seed: 6001, kind: pink, scale: 1.0, contrast: 1.0}
rooms:
  - {name: living_room, rect: [0.0, 0.0, 4.8, 3.6]}
  - {name: kitchen, rect: [4.9, 0.0, 8.0, 3.6]}
  - {name: hall, rect: [0.0, 3.7, 8.0, 4.8]}
  - {name: bedroom, rect: [0.0, 4.9, 3.8, 8.0]}
  - {name: bathroom, rect: [3.9, 4.9, 5.9, 8.0]}
  - {name: study, rect: [6.0, 4.9, 8.0, 8.0]}
doors:
  - {name: living_room-hall, rect: [3.6, 3.6, 4.4, 3.7]}   # 0.8 m
  - {name: kitchen-hall, rect: [5.2, 3.6, 6.1, 3.7]}       # 0.9 m
  - {name: bedroom-hall, rect: [2.6, 4.8, 3.4, 4.9]}       # 0.8 m
  - {name: bathroom-hall, rect: [4.3, 4.8, 5.0, 4.9]}      # 0.7 m
  - {name: study-hall, rect: [6.4, 4.8, 7.2, 4.9]}         # 0.8 m
furniture:
  # living room
  - {name: sofa, rect: [0.9, 0.0, 3.0, 0.9], z: [0.0, 0.85]}
  - {name: armchair, rect: [3.6, 0.15, 4.4, 0.95], z: [0.0, 0.8]}
  - {name: coffee_table, rect: [1.4, 1.35, 2.5, 1.95], z: [0.38, 0.42], legs: {size: 0.04, inset: 0.03}}
  - {name: tv_sideboard, rect: [0.9, 3.15, 2.7, 3.6], z: [0.0, 0.55]}
  - {name: bookshelf, rect: [0.0, 2.2, 0.35, 3.6], z: [0.0, 1.9]}
  - {name: dining_table, rect: [3.2, 2.0, 4.4, 2.9], z: [0.71, 0.75], legs: {size: 0.05, inset: 0.04}}
  - {name: dining_chair_south, rect: [3.575, 1.5, 4.025, 1.95], z: [0.42, 0.46], legs: {size: 0.035, inset: 0.02}}
  - {name: dining_chair_south/back, rect: [3.575, 1.5, 4.025, 1.54], z: [0.46, 0.9]}
  - {name: dining_chair_west, rect: [2.7, 2.225, 3.15, 2.675], z: [0.42, 0.46], legs: {size: 0.035, inset: 0.02}}
  - {name: dining_chair_west/back, rect: [2.7, 2.225, 2.74, 2.675], z: [0.46, 0.9]}
  # kitchen
  - {name: kitchen_counter, rect: [5.6, 0.0, 8.0, 0.6], z: [0.0, 0.9]}
  - {name: kitchen_counter_side, rect: [7.4, 0.6, 8.0, 2.4], z: [0.0, 0.9]}
  - {name: fridge, rect: [4.9, 0.0, 5.55, 0.65], z: [0.0, 1.85]}
  - {name: kitchen_table, rect: [5.8, 1.7, 6.8, 2.5], z: [0.71, 0.75], legs: {size: 0.05, inset: 0.03}}
  - {name: kitchen_chair_west, rect: [5.3, 1.875, 5.75, 2.325], z: [0.42, 0.46], legs: {size: 0.035, inset: 0.02}}
  - {name: kitchen_chair_east, rect: [6.85, 1.875, 7.3, 2.325], z: [0.42, 0.46], legs: {size: 0.035, inset: 0.02}}
  # hall
  - {name: shoe_cabinet, rect: [7.3, 4.45, 8.0, 4.8], z: [0.0, 1.0]}
  # bedroom
  - {name: double_bed, rect: [1.0, 6.0, 2.6, 8.0], z: [0.0, 0.55]}
  - {name: nightstand_left, rect: [0.5, 7.6, 0.95, 8.0], z: [0.0, 0.5]}
  - {name: nightstand_right, rect: [2.65, 7.6, 3.1, 8.0], z: [0.0, 0.5]}
  - {name: wardrobe, rect: [0.0, 4.9, 0.6, 6.7], z: [0.0, 2.1]}
  # bathroom
  - {name: bathtub, rect: [3.9, 7.25, 5.6, 8.0], z: [0.0, 0.55]}
  - {name: toilet, rect: [5.4, 5.6, 5.9, 6.3], z: [0.0, 0.45]}
  - {name: sink_cabinet, rect: [3.9, 5.5, 4.4, 6.4], z: [0.0, 0.85]}
  # study
  - {name: desk, rect: [6.4, 7.3, 8.0, 8.0], z: [0.72, 0.75], legs: {size: 0.05, inset: 0.03}}
  - {name: desk_chair, rect: [6.95, 6.75, 7.45, 7.25], z: [0.45, 0.5], legs: {size: 0.05, inset: 0.02}}
  - {name: study_shelf, rect: [7.65, 5.0, 8.0, 6.8], z: [0.0, 2.0]}
dock: [0.3, 1.2, 1.5707963267948966]   # living room, by the left wall between sofa and bookshelf
