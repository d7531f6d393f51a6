#pragma once
// Options of the particle filter (paper §3, defaults = the paper's simulation values).

namespace meander::localization {

struct ParticleFilterOptions {
  int num_particles = 100;          // M (§3)
  double k_odo_first_lane = 0.001;  // [m] odometry noise gain on the first lane (§3.2, §8.2)
  double k_odo = 0.006;             // [m] on all other lanes, turns and lane switches (§8.2)
  double sigma_home = 0.1;          // [rad] home vector angle sigma, kappa_H = 1/sigma² (§3.3.2, §5.4)
  double sigma_compass = 0.1;       // [rad] compass sigma, kappa_C = 1/sigma² (§3.3.1, §5.4)
  double sigma_range = 0.01;        // [m] range reading sigma (§3.4)
  // [m] validation gate of a range reading: used only when it is within this of the reading
  // expected at the cloud's mean pose. The paper's wall is a clean wall; in an apartment the side
  // beams of a lane along a "wall" also hit chair legs, plinths and furniture beside it, and one
  // such reading against σ_R = 1 cm drags the cloud to whatever heading explains it (heading
  // errors up to 1.4 rad after one lane were seen). 0: no gate (the paper's filter; on its clean
  // wall the gate changes the §8 measures only in the fourth digit, docs/RESULTS.md session 4).
  // 0.2, not 0.05: a first lane that drifts 5 cm from its wall (the dock part of the family
  // apartment) lost every reading behind a 5 cm gate and kept drifting (20 runs: fitangdev 0.085
  // rad, posdiff 0.093 m; with 0.2: 0.028 rad, 0.043 m, as without a gate; session 9).
  double range_gate = 0.2;
  // ε of the homing likelihood's outlier mixture (AddHomingLogWeights): the share of homing
  // results taken to be unrelated to the pose. 0: the paper's eq. 6. Negative: the homing
  // method's own rate (HomingMethod::OutlierRate: min-warping 0.05, the noise model 0, whose
  // errors are von Mises by construction, so eq. 6 is its exact likelihood; a clean run takes at
  // least cleaner.homing_outlier_floor, for landmark clouds that drifted).
  double homing_outlier = -1.0;
  // Compass innovation gate [rad] (not in the paper): a homing measurement whose compass differs
  // from the one predicted at the means of the current and the landmark cloud by more than this is
  // not applied. Min-warping has false matches that agree with each other (two neighbouring
  // landmarks both 0.7 rad off) and a cloud spread in heading has particles where they point; one
  // such correction turned the estimate 0.75 rad, the lane controller turned the robot after it,
  // and 9 of 10 family-apartment runs lost their heading so (docs/RESULTS.md, session 11).
  // 0: no gate.
  double homing_compass_gate = 0.0;
  // ... but after this many gated measurements in a row the next one is applied whatever its
  // compass: a heading that really is off by more than the gate is not locked out for good.
  int homing_gate_release = 20;
  // With homing_outlier > 0 (not in the paper): after this many homing results in a row that no
  // particle explains (every particle's von Mises term below the outlier term: more than about
  // 0.4 rad from every prediction), the cloud at the capture step is widened by these spreads
  // before the next correction. The mixture keeps one result against a drifted landmark cloud
  // from dragging the estimate, but it also keeps a heading that really is 0.8 rad off from
  // being corrected by results that are right (office_b_furnitures, noise model, seed 3: 70 min;
  // docs/RESULTS.md, session 23). 0: off.
  int homing_unexplained_release = 0;
  double release_spread_xy = 0.2;     // [m]
  double release_spread_theta = 0.3;  // [rad]
  // [m] A landmark nearer than this (between the means of the current and the landmark cloud)
  // gives the compass only, not the home vector (not in the paper, whose lanes keep landmarks
  // 0.3 m away): the direction toward a view taken a few centimetres away is what min-warping
  // gets worst. In family-apartment runs 21-31 % of its home angles under 0.1 m were more than
  // 0.5 rad off, against 0-3 % at 0.2-0.5 m, where the filter's σ_H = 0.1 is about right
  // (homing.csv, docs/RESULTS.md session 11). Transits and sweeps home against such nodes.
  // 0: always both.
  double home_vector_min_distance = 0.0;
  // Range correction against the robot's own occupancy map (map_range_correction.hpp; not in the
  // paper): σ of a beam end point's distance to the map's nearest obstacle, the share of readings
  // the map does not explain, and the gate beyond which a reading at the mean sees something new.
  double sigma_map = 0.05;  // [m]
  double map_outlier = 0.2;
  double map_gate = 0.25;   // [m]
  bool map_ray_cast = true;  // the beam model (ray cast through the map) instead of the likelihood field
  double range_max = 1.0;           // [m] sensor maximum range: expected reading of a beam that misses the wall (§5.2)
  // The caller (meander part) applies a range correction after every n-th prediction on the
  // first lane (§3.4: "approximately every 10th prediction step").
  int range_correction_interval = 10;
  // Homing results arrive this many prediction steps after the capture (§3.6; paper: 2 on the
  // robot, 0 in the §8.2 simulations). Used by the caller to schedule corrections; the filter
  // itself accepts any capture step still in its history.
  int delay_steps = 0;
  // Prediction steps kept for the delayed correction scheme (§3.6): a correction may refer to a
  // capture at most this many steps back.
  int history_steps = 64;

  double kappa_home() const { return 1.0 / (sigma_home * sigma_home); }
  double kappa_compass() const { return 1.0 / (sigma_compass * sigma_compass); }

  template <class V>
  void Visit(V& v) {
    v("num_particles", num_particles, 1, 100000, "particles in the cloud M (paper §3: 100)");
    v("k_odo_first_lane", k_odo_first_lane, 0.0, 1.0, "odometry noise gain on the first lane [m] (§3.2, §8.2: 0.001)");
    v("k_odo", k_odo, 0.0, 1.0, "odometry noise gain on other lanes, turns, switches [m] (§8.2: 0.006)");
    v("sigma_home", sigma_home, 1e-3, 10.0, "home vector angle sigma [rad], kappa = 1/sigma^2 (§5.4: 0.1)");
    v("sigma_compass", sigma_compass, 1e-3, 10.0, "compass sigma [rad], kappa = 1/sigma^2 (§5.4: 0.1)");
    v("sigma_range", sigma_range, 1e-4, 1.0, "range reading sigma [m] (§3.4: 0.01)");
    v("range_gate", range_gate, 0.0, 10.0, "a range reading further than this from the one expected at the mean pose is ignored [m] (0.2; 0: none, the paper's filter)");
    v("homing_outlier", homing_outlier, -1.0, 0.5, "share of homing results taken as outliers, uniform over their angles (-1: the homing method's, min-warping 0.05, noise model 0, in clean runs at least cleaner.homing_outlier_floor; 0: the paper's eq. 6)");
    v("homing_compass_gate", homing_compass_gate, 0.0, 3.15, "a homing measurement whose compass is further than this from the predicted one is not applied [rad] (0: no gate)");
    v("homing_gate_release", homing_gate_release, 1, 100000, "gated homing measurements in a row after which the next one is applied anyway (20)");
    v("homing_unexplained_release", homing_unexplained_release, 0, 100000, "with homing_outlier > 0: after this many homing results in a row that no particle explains, the cloud is widened (0: off)");
    v("release_spread_xy", release_spread_xy, 0.0, 5.0, "... by this position spread [m] (0.2)");
    v("release_spread_theta", release_spread_theta, 0.0, 3.2, "... and this heading spread [rad] (0.3)");
    v("home_vector_min_distance", home_vector_min_distance, 0.0, 10.0, "a landmark nearer than this gives the compass only, not the home vector [m] (0: always both)");
    v("sigma_map", sigma_map, 1e-3, 1.0, "map range correction: sigma of a beam end point's distance to the map's nearest obstacle [m] (0.05)");
    v("map_outlier", map_outlier, 1e-6, 0.99, "map range correction: share of readings the map does not explain (0.2)");
    v("map_gate", map_gate, 0.0, 10.0, "map range correction: a reading ending farther than this from the map at the mean pose is skipped [m] (0.25)");
    v("map_ray_cast", map_ray_cast, "map range correction: ray cast the expected reading through the map instead of the likelihood field (on)");
    v("range_max", range_max, 0.05, 100.0, "range sensor maximum range [m] (§5.2: about 1)");
    v("range_correction_interval", range_correction_interval, 1, 1000,
      "range correction after every n-th prediction on the first lane (§3.4: 10)");
    v("delay_steps", delay_steps, 0, 1000, "prediction steps between capture and homing result (§3.6: 0 in simulation, 2 on the robot)");
    v("history_steps", history_steps, 1, 100000, "prediction steps kept for delayed corrections (§3.6)");
  }
};

}  // namespace meander::localization
