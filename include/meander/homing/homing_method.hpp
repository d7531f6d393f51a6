#pragma once
// The interface between the particle filter and a local visual homing method (paper §2, §3.3).
// Robot side: a method sees two Views, never poses. Two implementations plug in behind it:
//  - min-warping on the panoramic images (homing module, robot side);
//  - the paper's homing noise model (§5.4), which lives on the world side (sim) because it needs
//    the true capture poses: it looks them up by capture_id.

#include <cstdint>
#include <memory>
#include <optional>

#include "meander/core/panorama.hpp"
#include "meander/core/sensor_data.hpp"

namespace meander::homing {

// What the robot's camera delivered at one place and time. The image is shared between the
// map node that stores it and whoever compares with it.
struct View {
  int64_t capture_id = -1;                     // unique per capture in a run
  SimTime stamp = 0.0;                         // [s]
  std::shared_ptr<const Panorama> image;       // null when the method needs no image (noise model)
};

// Result in the conventions of DESIGN.md §3: home_angle = direction from the current position
// toward the snapshot's position, in the current robot frame; compass = theta_snapshot -
// theta_current (the paper's θ_C). Both wrapped to [-pi, pi).
struct HomingMeasurement {
  bool valid = false;
  double home_angle = 0.0;   // [rad]
  double compass = 0.0;      // [rad]
  double match_value = 0.0;  // method-specific quality (min-warping: the best match sum)
  double match_ratio = 0.0;  // min-warping: best / mean match sum over its search (lower: more distinct); 0 otherwise
};

// Predicted (home_angle, compass) from the two pose estimates, for methods that limit their
// search around it (min-warping's ±π/4 window).
struct HomingPrediction {
  double home_angle = 0.0;  // [rad]
  double compass = 0.0;     // [rad]
};

class HomingMethod {
 public:
  virtual ~HomingMethod() = default;
  virtual HomingMeasurement Home(const View& snapshot, const View& current,
                                 const std::optional<HomingPrediction>& prediction) = 0;
  // True when Views must carry images (min-warping); false for the noise model.
  virtual bool NeedsImages() const = 0;
  // True when results carry a match ratio (HomingMeasurement::match_ratio): how alike the two
  // views are, so that a whole-map search can tell the place (planner/relocalization.hpp).
  virtual bool HasMatchRatio() const { return false; }
  // Share of results unrelated to the pose (wrong matches): the outlier component of the filter's
  // homing likelihood when ParticleFilterOptions::homing_outlier is left to the method.
  virtual double OutlierRate() const { return 0.0; }
};

}  // namespace meander::homing
