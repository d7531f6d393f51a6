# The edge pass first (configs/edge_pass_first.yaml), then the floor still to clean inside the
# walls it drew as boustrophedon cells, one part each, in the order of a planned tour
# (cleaner.cell_tour: the layout of `meander ideal` on the robot's own map), then the usual
# candidates for what is left, without exploration drives (the pass has been round every wall).
# Measured in docs/RESULTS.md, session 31.
#   meander clean floorplans/apartment_a.yaml --config configs/cell_tour.yaml --out runs/a
cleaner:
  edge_pass_first: true
  edge_loop_closure: true
  edge_wall_axes: true
  edge_axes_tolerance: 0.6
  edge_k_odo: 0.0005
  cell_tour: true
  max_explorations: 0
