# A family apartment of about 96 m²: living room, kitchen with dining table, corridor, master
# bedroom with a walk-in closet, two children's rooms, bathroom. Interior walls 0.1 m, outer walls
# 0.2 m, 2.5 m high; doors 0.7–0.9 m; the living room and kitchen are also connected directly.
#
#   y 6.0–9.6   master [0, 3.6] | child_1 [3.7, 6.5] | bathroom [6.6, 8.2] | child_2 [8.3, 10.4]
#   y 4.7–5.9   closet [0, 1.7] | corridor (hall) [1.8, 10.4]
#   y 0.0–4.6   living room [0, 5.6]              | kitchen [5.7, 10.4]
name: family_apartment
wall_thickness: 0.2
wall_height: 2.5
texture: {seed: 10042, kind: pink, scale: 1.0, contrast: 1.0}
rooms:
  - {name: living_room, rect: [0.0, 0.0, 5.6, 4.6]}
  - {name: kitchen, rect: [5.7, 0.0, 10.4, 4.6]}
  - {name: hall, rect: [1.8, 4.7, 10.4, 5.9]}
  - {name: closet, rect: [0.0, 4.7, 1.7, 5.9]}
  - {name: master_bedroom, rect: [0.0, 6.0, 3.6, 9.6]}
  - {name: child_room_1, rect: [3.7, 6.0, 6.5, 9.6]}
  - {name: bathroom, rect: [6.6, 6.0, 8.2, 9.6]}
  - {name: child_room_2, rect: [8.3, 6.0, 10.4, 9.6]}
doors:
  - {name: living_room-hall, rect: [2.6, 4.6, 3.4, 4.7]}      # 0.8 m
  - {name: kitchen-hall, rect: [6.4, 4.6, 7.3, 4.7]}          # 0.9 m
  - {name: living_room-kitchen, rect: [5.6, 1.0, 5.7, 1.9]}   # 0.9 m
  - {name: master_bedroom-hall, rect: [2.6, 5.9, 3.4, 6.0]}   # 0.8 m
  - {name: master_bedroom-closet, rect: [0.5, 5.9, 1.2, 6.0]} # 0.7 m
  - {name: child_room_1-hall, rect: [4.2, 5.9, 5.0, 6.0]}     # 0.8 m
  - {name: bathroom-hall, rect: [7.0, 5.9, 7.7, 6.0]}         # 0.7 m
  - {name: child_room_2-hall, rect: [8.8, 5.9, 9.6, 6.0]}     # 0.8 m
furniture:
  # living room
  - {name: sofa, rect: [1.2, 0.0, 3.4, 0.95], z: [0.0, 0.85]}
  - {name: armchair, rect: [0.2, 1.6, 1.0, 2.4], z: [0.0, 0.8]}
  - {name: coffee_table, rect: [1.7, 1.4, 2.9, 2.1], z: [0.38, 0.42], legs: {size: 0.04, inset: 0.03}}
  - {name: tv_sideboard, rect: [0.9, 4.15, 2.4, 4.6], z: [0.0, 0.55]}
  - {name: bookshelf, rect: [5.25, 2.4, 5.6, 4.4], z: [0.0, 2.0]}
  - name: plant_pot
    polygon: [[0.45, 3.8], [0.62, 3.87], [0.69, 4.04], [0.62, 4.21], [0.45, 4.28], [0.28, 4.21], [0.21, 4.04], [0.28, 3.87]]
    z: [0.0, 0.9]
  # kitchen
  - {name: kitchen_counter, rect: [6.5, 0.0, 10.4, 0.6], z: [0.0, 0.9]}
  - {name: kitchen_counter_side, rect: [9.8, 0.6, 10.4, 3.0], z: [0.0, 0.9]}
  - {name: fridge, rect: [9.75, 3.0, 10.4, 3.7], z: [0.0, 1.85]}
  - {name: dining_table, rect: [6.6, 2.0, 8.4, 3.0], z: [0.72, 0.75], legs: {size: 0.05, inset: 0.05}}
  - {name: chair_s1, rect: [6.8, 1.45, 7.25, 1.9], z: [0.42, 0.46], legs: {size: 0.035, inset: 0.02}}
  - {name: chair_s2, rect: [7.75, 1.45, 8.2, 1.9], z: [0.42, 0.46], legs: {size: 0.035, inset: 0.02}}
  - {name: chair_n1, rect: [6.8, 3.1, 7.25, 3.55], z: [0.42, 0.46], legs: {size: 0.035, inset: 0.02}}
  - {name: chair_n2, rect: [7.75, 3.1, 8.2, 3.55], z: [0.42, 0.46], legs: {size: 0.035, inset: 0.02}}
  - {name: chair_w, rect: [6.05, 2.275, 6.5, 2.725], z: [0.42, 0.46], legs: {size: 0.035, inset: 0.02}}
  - {name: chair_e, rect: [8.5, 2.275, 8.95, 2.725], z: [0.42, 0.46], legs: {size: 0.035, inset: 0.02}}
  # hall and closet
  - {name: hall_cabinet, rect: [9.4, 4.7, 10.4, 5.05], z: [0.0, 1.0]}
  - {name: closet_shelves, rect: [0.0, 4.7, 1.7, 5.1], z: [0.0, 2.2]}
  # master bedroom
  - {name: double_bed, rect: [0.9, 7.6, 2.7, 9.6], z: [0.0, 0.55]}
  - {name: nightstand_left, rect: [0.4, 9.2, 0.85, 9.6], z: [0.0, 0.5]}
  - {name: nightstand_right, rect: [2.75, 9.2, 3.2, 9.6], z: [0.0, 0.5]}
  - {name: wardrobe, rect: [0.0, 6.2, 0.6, 7.4], z: [0.0, 2.1]}
  - {name: dresser, rect: [3.15, 7.0, 3.6, 8.2], z: [0.0, 0.8]}
  # child room 1
  - {name: child_bed_1, rect: [5.6, 7.6, 6.5, 9.6], z: [0.0, 0.5]}
  - {name: child_desk_1, rect: [3.7, 8.9, 4.9, 9.6], z: [0.72, 0.75], legs: {size: 0.04, inset: 0.03}}
  - {name: child_chair_1, rect: [4.05, 8.35, 4.5, 8.8], z: [0.42, 0.46], legs: {size: 0.035, inset: 0.02}}
  - {name: child_wardrobe_1, rect: [3.7, 6.4, 4.3, 7.6], z: [0.0, 1.9]}
  # bathroom
  - {name: bathtub, rect: [6.6, 8.85, 8.2, 9.6], z: [0.0, 0.55]}
  - {name: toilet, rect: [7.75, 7.4, 8.2, 8.1], z: [0.0, 0.45]}
  - {name: sink_cabinet, rect: [6.6, 6.9, 7.1, 7.8], z: [0.0, 0.85]}
  # child room 2
  - {name: child_bed_2, rect: [8.3, 7.6, 9.2, 9.6], z: [0.0, 0.5]}
  - {name: child_desk_2, rect: [9.8, 7.4, 10.4, 8.6], z: [0.72, 0.75], legs: {size: 0.04, inset: 0.03}}
  - {name: child_chair_2, rect: [9.3, 7.775, 9.75, 8.225], z: [0.42, 0.46], legs: {size: 0.035, inset: 0.02}}
  - {name: child_shelf_2, rect: [9.95, 6.2, 10.4, 7.2], z: [0.0, 1.8]}
dock: [5.3, 0.35, 1.5707963267948966]   # living room, by the right wall, heading along it
