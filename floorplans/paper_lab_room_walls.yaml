# The paper's simulated lab room (Möller et al. 2013, §8.4, Fig. 16): only the four walls of the
# 8.4 m x 5.3 m lab (2.8 m high), as the paper renders them ("we do not model the depth structure
# of objects in the room"). The paper covers them with photos of the lab's walls (Fig. 8); here the
# same 1/f texture as floorplans/paper_lab_room.yaml (seed 84). That plan adds the lab's furniture
# (desks, chairs, cabinet, arm setup), which cut the lanes short; this one reproduces Fig. 16's
# free room: long lanes (almost 8 m) along the bottom wall from the dock, or short ones (almost
# 5 m) along the left wall with `--start 0.3,0.3,1.5707963267948966`.
name: paper_lab_room_walls
wall_thickness: 0.2
wall_height: 2.8
texture: {seed: 84, kind: pink, scale: 1.0, contrast: 1.0}
rooms:
  - name: lab
    rect: [0.0, 0.0, 8.4, 5.3]
dock: [0.3, 0.3, 0.0]
