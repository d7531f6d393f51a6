#pragma once
// Simulated range sensors (paper §5.3; DESIGN.md §3): a ring of beams around the robot body, as
// drawn in the paper's Figs. 2 and 4. Each beam is a horizontal ray at `beam_height` from the
// robot centre; the true distance d to the first cell that blocks at that height is found by an
// exact grid ray cast, and the reading is d ~ N(d_real, sigma_R). A beam that meets nothing
// within max_range — or whose noisy reading falls beyond it — reports a miss (no distance).
// Readings are distances from the robot centre (not from the body's rim).

#include <string>
#include <vector>

#include "meander/core/pose2.hpp"
#include "meander/core/random.hpp"
#include "meander/core/sensor_data.hpp"
#include "meander/world/floor_plan.hpp"

namespace meander::world {

struct RangeSensorOptions {
  // Beam bearings [deg], counter-clockwise from the heading, comma-separated. The paper does not
  // list its sensors (§5.1: "only a subset of them is used"); Figs. 2 and 4 show a ring around
  // the front half and sides. Default: front, ±30°, ±60°, ±90° (both walls reachable for
  // wall-following on either side) and rear.
  std::string bearings_deg = "0,30,60,90,180,-90,-60,-30";
  double sigma = 0.01;        // [m] reading noise σ_R (§5.3)
  double max_range = 1.0;     // [m] (§6, §10.1: "limited range (approximately 1 m)")
  double beam_height = 0.05;  // [m] above the floor: within the body height (§5.1: 0.1 m)

  template <class V>
  void Visit(V& v) {
    v("bearings_deg", bearings_deg, {}, "beam bearings [deg] CCW from the heading, comma-separated (paper Figs. 2, 4)");
    v("sigma", sigma, 0.0, 1.0, "reading noise sigma_R [m] (paper §5.3: 0.01)");
    v("max_range", max_range, 0.01, 100.0, "maximum range [m]; beyond it a beam reports a miss (§10.1: about 1)");
    v("beam_height", beam_height, 0.0, 2.0, "beam height above the floor [m] (within the 0.1 m body, §5.1)");
  }

  // The bearings in radians, in the order given. Throws InputError("", "range.bearings_deg", ...)
  // when the list is empty or has an entry that is not a number in [-360, 360].
  std::vector<double> BearingsRadians() const;
};

// True distances (no noise) along each beam, as RangeReadings: what a particle filter expects
// from a hypothesised pose (paper §3.4). A miss has hit = false.
RangeScan ExpectedRanges(const FloorPlan& plan, const Pose2& pose, const RangeSensorOptions& options);

// One noisy scan from the true pose. Draws exactly one normal per beam (hit or miss), so the
// stream's position never depends on the geometry. The stamp is left 0 for the caller to set.
RangeScan SimulateRangeScan(const FloorPlan& plan, const Pose2& true_pose, const RangeSensorOptions& options,
                            Rng& rng);

}  // namespace meander::world
