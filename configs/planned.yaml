# The whole floor as a plan (issue 36): part 0 from the dock and the edge pass map the apartment
# (the pass stores map nodes along the walls), then the belief's uncleaned floor is planned as
# rooms, cells with lanes along each room's own walls, and one tour (planner/coverage_planner),
# driven cell by cell as planned parts and planned again where the floor disagrees; what is left
# goes to the usual candidates and sweeps. The same settings as `meander clean --planner planned`.
# Measured in docs/RESULTS.md ("Planned coverage").
#   meander clean floorplans/family_apartment.yaml --config configs/planned.yaml --out runs/f
cleaner:
  edge_pass_first: true
  edge_loop_closure: true
  edge_wall_axes: true
  edge_axes_tolerance: 0.6
  edge_k_odo: 0.0005
  edge_nodes: true
  cell_tour: true
  first_part_lanes: 6
  cell_clearance_cells: 1.0
  max_explorations: 0
