# The paper's first virtual room (Möller et al. 2013, §5.5, §8.3, Fig. 7): four walls 4.55 m and
# 2.55 m wide, 8 m high (so that a 360x60 view never sees above them), covered with a random
# texture with a 1/f amplitude spectrum; nothing else in the room.
# Orientation: the 4.55 m walls run along x. As in §8.3 the lanes are about 2 m long (20 snapshots
# at D = 0.1 m) and 14 of them (0.3 m apart) stack up along the long wall; the lane switches move in
# x ("the cloud mainly elongates perpendicularly to the lanes (in x-direction)", Fig. 15). The dock
# is at the paper's start (0.3 m, 0.3 m) in the lower-left corner, heading +y along the left wall.
name: paper_texture_room
resolution: 0.01          # 4.55 and 2.55 are whole multiples of 0.01 m, so the walls are exact
wall_thickness: 0.1
wall_height: 8.0
texture: {seed: 813, kind: pink, scale: 1.0, contrast: 1.0}
rooms:
  - name: room
    rect: [0.0, 0.0, 4.55, 2.55]
dock: [0.3, 0.3, 1.5707963267948966]
