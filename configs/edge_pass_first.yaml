# The edge pass along the walls right after part 0, with its loop closed by the views of its start
# (docs/RESULTS.md, session 26). Off by default: with min-warping, seeds 1-5, it brings repeated
# coverage 10-14 points down (73.6 / 68.4 / 75.2 % in the studio, apartment_a, family apartment)
# and 15 of 15 runs home, but misses 0.9-3.0 points more floor (90.9 / 90.8 / 88.4 %). On the
# public plans (noise model, filter, seed 1) it repeats more than the defaults on seven of ten.
#   meander clean floorplans/apartment_a.yaml --config configs/edge_pass_first.yaml --out runs/a
cleaner:
  edge_pass_first: true       # the pass before the other parts: the wall band cleaned once
  edge_loop_closure: true     # its start stretch recognised by its views, the pass redrawn corrected
  edge_wall_axes: true        # walls at right angles hold its heading (a "Manhattan" prior)
  edge_axes_tolerance: 0.6    # ... recaptured when the estimate heads within 0.6 rad of an axis
  edge_k_odo: 0.0005          # the cloud spread by the wheels' true noise, not the paper's k_odo
  # edge_map_correction stays on: the pass corrects against the walls it has drawn (off: 12 of 15
  # runs home, repeated coverage 0-7 points higher, coverage +0.3 / +1.6 / -0.8 points)
