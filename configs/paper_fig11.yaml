# The paper's Fig. 11 (Möller et al. 2013, §8.2): lane measures against the odometry constant k_odo
# for the three homing-based correction regimes, 20 runs a point, homing noise model (§5.4),
# η_l = -0.025, η_r = +0.025, ε = 0.2, 14 lanes of 20 snapshots 0.3 m apart; k_odo on the first
# lane stays 0.001 (range-sensor correction along the wall, §3.4).
#   meander sweep configs/paper_fig11.yaml --out runs/fig11
plan: floorplans/paper_texture_room.yaml
homing: noise
seeds: 20
first_seed: 1
k_odo: [0.0005, 0.001, 0.002, 0.004, 0.006, 0.01, 0.02, 0.04, 0.08]
regimes: [alternate, fb, fbc]
# Overrides applied to every run, as with --set (section.key=value); none: the paper's defaults.
settings: []
