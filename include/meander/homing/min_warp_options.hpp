#pragma once
// Options of min-warping (paper §2; Möller et al. 2010 for the method's details). Defaults are
// the paper's values. The scale set and its thresholds are comma-separated lists so that the
// strict config loader (core/options.hpp) can read them; ParseScaleSet() validates them.

#include <string>
#include <vector>

namespace meander::homing {

struct MinWarpOptions {
  int steps_alpha = 72;  // search steps of the movement direction α over [0, 2π) (§2)
  int steps_psi = 72;    // search steps of the orientation change ψ over [0, 2π) (§2)
  double w = 0.1;        // weight of the intensity term in J²(w), eq. (2) (§2)
  // Scale factors σ for the vertical magnification of columns (§2), and the thresholds: a σ from
  // eq. (1) in [t_k, t_{k+1}) uses scale k; σ outside [t_0, t_last) is not searched.
  std::string scales = "0.4,0.5,0.625,0.8,1.0,1.25,1.6,2.0,2.5";
  std::string thresholds = "0.0,0.45,0.56,0.71,0.9,1.12,1.42,1.8,2.25,3.0";
  // "full": all α, ψ; "predicted": ±window_half_width around the predicted (α, ψ) when a
  // prediction is given (§2: ±π/4 from the pose estimates), full search otherwise.
  std::string search = "predicted";
  double window_half_width = 0.7853981633974483;  // [rad] π/4 (§2)
  // How a column is magnified about the horizon: "linear" scales the row index (the paper's
  // vertical magnification), "tangent" maps elevation e to atan(tan(e)·σ), exact for a vertical
  // wall. A refinement of ours, off by default.
  std::string elevation_model = "linear";
  // Refinement (off by default): also search with the images exchanged (Möller's later papers
  // search both ways); "better" keeps the direction with the smaller match value, "average"
  // takes the circular mean of both directions' home angles and compasses.
  std::string exchange = "off";
  // Refinement (off by default): refine the best (α, ψ) below the step size by a parabola
  // through the match values of the neighbouring steps, separately in α and ψ.
  bool subpixel = false;
  // A best orientation change ψ on the edge of the predicted window is no measurement: it is the
  // best inside the window, not an optimum, and the true one most likely lies outside (seen in
  // the family apartment: compass results ±0.8 rad = ±π/4 from the prediction, two landmarks at
  // a time, dragged the filter 1.5 rad off once its cloud had widened enough to follow them).
  // Off: measured with 5 seeds (docs/RESULTS.md, session 7) it stops that collapse but costs
  // apartment_a 4 points, where an edge result is sometimes the only compass there is.
  bool reject_window_edge = false;
  // "fast": integer tables, AVX2 when the CPU has it, else the portable loops; "portable": the
  // fast algorithm without intrinsics; "reference": plain scalar loops. All give the same result.
  std::string implementation = "fast";
  // Share of results that are wrong matches, unrelated to the true pose: what the particle filter
  // takes as its homing outlier rate (ParticleFilterOptions::homing_outlier). Measured on rendered
  // pairs (docs/RESULTS.md, issue 4): 13 of 300 apartment pairs failed; along apartment walls
  // 16 % of the compass values are beyond 0.3 rad.
  double outlier_rate = 0.05;
  // A result whose match ratio (best sum / mean sum over the searched hypotheses, MinWarpResult)
  // is above this is no measurement: a best match hardly better than the average one is a view
  // that matches nothing in particular (taken too far away, or under furniture). Not in the
  // paper. In whole family-apartment runs (homing audit, docs/RESULTS.md session 11), 0.8 kept
  // 70 % of the results and dropped 98 % of the compasses more than 0.3 rad off; over 10 seeds
  // min-warping runs went from 83.9 to 85.1 % coverage there (docked 3 -> 6) and from 87.2 to
  // 88.8 % in apartment_a (7 -> 8). 0: no limit.
  double max_match_ratio = 0.8;

  template <class V>
  void Visit(V& v) {
    v("outlier_rate", outlier_rate, 0.0, 0.5, "share of wrong matches the filter allows for (0.05: measured, 13 of 300 apartment pairs)");
    v("steps_alpha", steps_alpha, 4, 3600, "movement-direction steps over 2π; must divide the image width (paper §2: 72)");
    v("steps_psi", steps_psi, 4, 3600, "orientation-change steps over 2π; must divide the image width (§2: 72)");
    v("w", w, 0.0, 1.0, "weight of the intensity term of the column distance J²(w), eq. 2 (§2: 0.1)");
    v("scales", scales, {}, "comma-separated scale factors σ, ascending (§2: 0.4,...,2.5)");
    v("thresholds", thresholds, {}, "comma-separated thresholds, one more than scales, ascending (§2: 0.0,...,3.0)");
    v("search", search, {"full", "predicted"}, "search all (α, ψ) or only around the prediction (§2: predicted)");
    v("window_half_width", window_half_width, 0.01, 3.15, "half width of the predicted search window [rad] (§2: π/4)");
    v("elevation_model", elevation_model, {"linear", "tangent"}, "vertical magnification: row index (§2) or elevation tangent");
    v("exchange", exchange, {"off", "better", "average"}, "refinement: also search with the images exchanged");
    v("max_match_ratio", max_match_ratio, 0.0, 1.0, "a result with best / mean match sum above this is no measurement (0.8; 0: no limit)");
    v("reject_window_edge", reject_window_edge, "a best ψ on the edge of the predicted window is no measurement");
    v("subpixel", subpixel, "refinement: parabolic interpolation of the best (α, ψ) between steps");
    v("implementation", implementation, {"fast", "portable", "reference"}, "search code: fast (SIMD), portable, reference");
  }
};

// The parsed, validated scale set.
struct ScaleSet {
  std::vector<double> scales;      // ascending, all > 0
  std::vector<double> thresholds;  // scales.size() + 1 values, ascending
};

// Parses options.scales / options.thresholds. Throws InputError("minwarp", field, problem) on a
// malformed list, a count mismatch or values out of order.
ScaleSet ParseScaleSet(const MinWarpOptions& options);

}  // namespace meander::homing
