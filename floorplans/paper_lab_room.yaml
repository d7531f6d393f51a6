# The paper's lab room (Möller et al. 2013, §8.4, §8.5, Figs. 8 and 17): 8.4 m x 5.3 m, walls 2.8 m
# high. The paper renders only its four walls (photographed); the real room held desks, office chairs
# and an H-shaped robot arm setup on the left (Fig. 17). Here: a few such objects along the walls,
# at robot height as legs (desks, chairs) or solid blocks (cabinet, arm setup), leaving the bottom
# and left walls clear for the first lane from the paper's start (0.3 m, 0.3 m) (Fig. 16).
name: paper_lab_room
wall_thickness: 0.2
wall_height: 2.8
texture: {seed: 84, kind: pink, scale: 1.0, contrast: 1.0}
rooms:
  - name: lab
    rect: [0.0, 0.0, 8.4, 5.3]
furniture:
  - {name: desk_1, rect: [1.6, 4.5, 3.2, 5.3], z: [0.72, 0.75], legs: {size: 0.05, inset: 0.03}}
  - {name: desk_2, rect: [3.4, 4.5, 5.0, 5.3], z: [0.72, 0.75], legs: {size: 0.05, inset: 0.03}}
  - {name: desk_3, rect: [5.2, 4.5, 6.8, 5.3], z: [0.72, 0.75], legs: {size: 0.05, inset: 0.03}}
  - {name: office_chair_1, rect: [2.15, 3.85, 2.65, 4.35], z: [0.45, 0.5], legs: {size: 0.06, inset: 0.02}}
  - {name: office_chair_2, rect: [5.75, 3.85, 6.25, 4.35], z: [0.45, 0.5], legs: {size: 0.06, inset: 0.02}}
  - {name: cabinet, rect: [7.95, 1.4, 8.4, 3.2], z: [0.0, 1.9]}
  - name: robot_arm_setup       # the H-shaped structure on the left of Fig. 17
    polygon: [[0.0, 3.2], [0.25, 3.2], [0.25, 3.75], [0.85, 3.75], [0.85, 3.2], [1.1, 3.2],
              [1.1, 4.7], [0.85, 4.7], [0.85, 4.05], [0.25, 4.05], [0.25, 4.7], [0.0, 4.7]]
    z: [0.0, 1.2]
dock: [0.3, 0.3, 0.0]
