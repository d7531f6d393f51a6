#include "meander/planner/axis_wall_tracker.hpp"

#include <cmath>
#include <limits>

#include "meander/core/angles.hpp"

namespace meander::planner {

AxisWallTracker::AxisWallTracker(const AxisWallOptions& options, double axes_heading, WallSide side)
    : options_(options), axes_heading_(axes_heading), side_(side) {}

std::optional<localization::WallLine> AxisWallTracker::Update(const Pose2& estimate, const RangeScan& scan,
                                                              double travelled) {
  // The beam straight to the wall side: the wall beside the body, not a corner ahead.
  const double side_bearing = side_ == WallSide::kLeft ? kPi / 2 : -kPi / 2;
  const RangeReading* side = nullptr;
  for (const RangeReading& r : scan.readings)
    if (std::abs(AngleDiff(r.bearing, side_bearing)) < 0.05) side = &r;
  // Which of the four axes, 0-3: a heading that crosses ±π stays on the same one.
  const int axis = int(((std::lround(WrapAngle(estimate.theta - axes_heading_) / (kPi / 2)) % 4) + 4) % 4);
  const double axis_heading = axes_heading_ + axis * (kPi / 2);
  if (!side || !side->hit || side->range > options_.max_range ||
      std::abs(AngleDiff(estimate.theta, axis_heading)) > options_.heading_tolerance) {
    active_ = false;
    return std::nullopt;
  }
  if (active_ && axis == axis_) {
    const double expected =
        localization::ExpectedRange(estimate, side->bearing, seen_, std::numeric_limits<double>::infinity());
    if (std::abs(side->range - expected) <= options_.gate) {
      if (travelled - start_travel_ < options_.settle) return std::nullopt;
      return line_;
    }
  }
  // A new stretch: its line through this reading, in the axis direction.
  active_ = true;
  axis_ = axis;
  start_travel_ = travelled;
  const double beam = estimate.theta + side->bearing;
  line_.point = estimate.position() + side->range * Eigen::Vector2d(std::cos(beam), std::sin(beam));
  line_.direction = Eigen::Vector2d(std::cos(axis_heading), std::sin(axis_heading));
  seen_.point = line_.point;
  seen_.direction = Eigen::Vector2d(std::cos(estimate.theta), std::sin(estimate.theta));
  return std::nullopt;
}

}  // namespace meander::planner
