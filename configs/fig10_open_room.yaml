# An empty 12 m x 10 m room for the pure-odometry pictures of the paper's Fig. 10 (§8.1): far from
# every wall, so that the drifting true lanes are never cut short by the range sensors or a wall
# (with k_odo = 0 and no correction the robot believes it drives a perfect meander, whatever it hits).
#   meander part configs/fig10_open_room.yaml --odometry-only --runs 20 --out runs/fig10
name: fig10_open_room
resolution: 0.02
wall_thickness: 0.1
wall_height: 2.5
texture: {seed: 10, kind: pink, scale: 1.0, contrast: 1.0}
rooms:
  - name: room
    rect: [0.0, 0.0, 12.0, 10.0]
dock: [8.0, 4.0, 1.5707963267948966]
