# The lowest repeated coverage measured so far (docs/RESULTS.md, session 28): the edge pass first
# with its loop closed by its views (configs/edge_pass_first.yaml), exploration drives only to
# unknown floor the body could reach, parts charged for the floor they would sweep again and
# predicted to stop where they will, transits weighed by length and by the floor they repeat.
# Perfect localisation, seeds 1-3: repeated 65 / 61 / 64 % (studio, apartment_a, family; the
# defaults 86 / 82 / 85 %), a third less path, coverage 92.5 / 92.7 / 88.7 % (defaults 93.0 /
# 93.5 / 90.9 %); HouseExpo 7555... (one empty room) 23.5 %. With min-warping, seeds 1-5:
# repeated 76 / 67 / 69 %, coverage 90.9 / 90.3 / 86.7 %, 14 of 15 home: the family apartment
# below the 90 % target, so not the defaults.
#   meander clean floorplans/apartment_a.yaml --config configs/low_repeat.yaml --out runs/a
cleaner:
  edge_pass_first: true         # the pass before the other parts: the wall band cleaned once
  edge_loop_closure: true       # its start stretch recognised by its views, the pass redrawn corrected
  edge_wall_axes: true          # walls at right angles hold its heading
  edge_axes_tolerance: 0.6
  edge_k_odo: 0.0005
  exploration_opening: 0.33     # exploration drives through gaps the body passes ...
  exploration_min_unknown: 0.25 # ... to unknown floor somewhere this wide
objective:
  transit_weight: 1.0           # a metre of transit costs 1 m^2 of new floor (nearer parts first)
  repeat_weight: 0.5            # a square metre swept again costs half one swept new
candidates:
  predict_cleaned_stops: true   # predicted lanes end at cleaned floor, as the part's will
transit:
  repeat_weight: 3.0            # paths keep off floor cleaned once
