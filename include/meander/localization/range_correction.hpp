#pragma once
// Range-sensor correction on the first lane (paper §3.4): the followed wall is modelled as an
// infinite straight line in the robot's own frame of reference (the map frame of its estimates),
// e.g. derived by the meander part from its start pose and the first range readings. Expected
// readings are ray cast from each particle against that line for the beam bearings of the scan;
// each hit reading contributes a Gaussian log-likelihood with σ_R.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "meander/core/sensor_data.hpp"
#include "meander/localization/particle_cloud.hpp"

namespace meander::localization {

// The followed wall in the robot's map frame: a point on it and its direction (need not be unit
// length, must not be zero).
struct WallLine {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();      // [m]
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  // any non-zero length
};

// Distance from `pose` along the beam at `bearing` (robot frame) to the line, or range_max if the
// beam is parallel to it, points away from it, or the line is farther than range_max. Beams start
// at the robot centre (RangeReading::range is measured from the centre).
double ExpectedRange(const Pose2& pose, double bearing, const WallLine& wall, double range_max);

// The beams of `scan` on one side of the heading (left: bearings in (0, π)), roughly perpendicular
// to it (|sin bearing| at least sin 45°): the beams that see the wall a lane follows (§3.4).
RangeScan WallSideBeams(const RangeScan& scan, bool left);

// Adds Σ_beams −½((r − r̂_i)/σ_R)² to log_weights[i] for every reading with hit == true and a
// finite range. Other readings are ignored (the caller passes only the beams on the wall side,
// §3.4), and so is, when gate > 0, a reading further than gate from the one expected at the
// cloud's mean pose: it saw something other than the wall.
void AddRangeLogWeights(const ParticleCloud& current, const RangeScan& scan, const WallLine& wall,
                        double sigma_range, double range_max, double gate, std::span<double> log_weights);

}  // namespace meander::localization
