# Lanes that overlap by a tenth of the port, and no part for a sliver (docs/RESULTS.md, session 30).
# The paper's lanes are 0.3 m apart, the port's width: a centimetre of lane error leaves a line
# of floor unswept, the belief keeps such lines where neighbouring estimates part, and later
# parts drive long first lanes across cleaned floor to pick them up. Noise model, seeds 1-3, the
# public HouseExpo plans: repeated 73 / 70 / 57 % (defaults 81 / 86 / 89 %), coverage within
# 0.6 points, 4-70 min less. Min-warping, seeds 1-10, the shipped apartments: repeated 81 / 81 /
# 82 % (defaults 85 / 83 / 86 %), coverage 91.8 / 92.6 / 90.4 % (92.4 / 93.8 / 90.2 %), 29 of 30
# home; with the noise model the family apartment loses 2.8 points (87.3 against 90.1 %), so
# not the defaults.
#   meander clean ../shared/data/houseexpo/<plan>.json --config configs/overlapping_lanes.yaml --out runs/h
cleaner:
  lane_distance: 0.27           # a 3 cm overlap between neighbouring lanes' port swaths
objective:
  min_new_share: 0.2            # a part whose predicted lanes sweep under 20 % new floor is not worth it
