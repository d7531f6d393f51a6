# A hand-made ROS map_server map (nav2 semantics): two rooms joined by a 0.8 m door.
# The image is an ASCII PGM (P2) with comments, which meander parses itself.
image: two_rooms.pgm
mode: trinary
resolution: 0.05
origin: [-0.2, -0.2, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
