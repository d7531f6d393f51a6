# The edge pass along the walls right after part 0, with its loop closed by the views of its start
# (docs/RESULTS.md, session 26). Off by default: with min-warping it brings repeated coverage 7-10
# points down but misses 1-3 points more floor, and 3 of 15 runs did not get home (12 of 15).
#   meander clean floorplans/apartment_a.yaml --config configs/edge_pass_first.yaml --out runs/a
cleaner:
  edge_pass_first: true       # the pass before the other parts: the wall band cleaned once
  edge_loop_closure: true     # its start stretch recognised by its views, the pass redrawn corrected
  edge_wall_axes: true        # walls at right angles hold its heading (a "Manhattan" prior)
  edge_axes_tolerance: 0.6    # ... recaptured when the estimate heads within 0.6 rad of an axis
  edge_k_odo: 0.0005          # the cloud spread by the wheels' true noise, not the paper's k_odo
  edge_map_correction: false  # no correction against the walls it is drawing itself
