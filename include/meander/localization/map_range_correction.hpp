#pragma once
// Range correction against the robot's own occupancy map: the likelihood field model (Thrun,
// Burgard & Fox, Probabilistic Robotics, §6.4). Not in the paper, whose filter corrects range
// readings only against the wall a first lane follows (§3.4). In a whole apartment the visual
// corrections alone let the estimate turn away from the map it built (docs/RESULTS.md, session 7:
// a 90° turn in the hall after window-edge compasses); the walls the range sensors saw before
// pull the estimate back toward the map it built. They do not stop every collapse: in the family
// apartment estimates still end metres off (docs/RESULTS.md, session 8).
//
// The field is built by the caller from the robot's map (never the plan): per cell, the distance to
// the nearest occupied cell. A hit reading whose end point, at particle i, lies d from the nearest
// occupied cell contributes log((1 − ε) exp(−d²/2σ²) + ε): the mixture keeps a chair leg the map
// has not seen yet from dragging the cloud. A reading whose end point at the cloud's mean lies
// farther than `gate` from anything the map holds sees something new and is skipped.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "meander/core/sensor_data.hpp"
#include "meander/localization/particle_cloud.hpp"

namespace meander::localization {

struct LikelihoodField {
  double origin_x = 0.0, origin_y = 0.0;  // [m] lower-left corner of cell (0, 0)
  double resolution = 0.05;               // [m] cell edge
  int width = 0, height = 0;
  std::vector<float> distance;  // [m] per cell (row-major, width × height): to the nearest occupied cell

  // Distance at a point, interpolated bilinearly between cell centres (a 5 cm step would be as
  // large as σ), capped at `far`; `far` outside the grid.
  double DistanceAt(const Eigen::Vector2d& p, double far) const {
    const double fc = (p.x() - origin_x) / resolution - 0.5, fr = (p.y() - origin_y) / resolution - 0.5;
    if (!(fc >= 0.0 && fr >= 0.0 && fc < width - 1 && fr < height - 1)) return far;
    const int c = int(fc), r = int(fr);
    const double u = fc - c, v = fr - r;
    const size_t i = static_cast<size_t>(r) * static_cast<size_t>(width) + static_cast<size_t>(c);
    const double d00 = std::min<double>(distance[i], far), d10 = std::min<double>(distance[i + 1], far);
    const double d01 = std::min<double>(distance[i + width], far), d11 = std::min<double>(distance[i + width + 1], far);
    return (1 - v) * ((1 - u) * d00 + u * d10) + v * ((1 - u) * d01 + u * d11);
  }
};

struct MapRangeParameters {
  double sigma = 0.05;    // [m] end point to the map's nearest obstacle (a 5 cm map, its own drift)
  double outlier = 0.2;   // ε: share of readings the map does not explain (new obstacles, legs)
  double gate = 0.25;     // [m] end points at the mean farther than this from the map: skipped
  // Beam model instead of the likelihood field: the expected reading is ray cast through the
  // map's occupied cells from each particle (a field matches a beam end to the nearest mapped wall
  // on whichever side of it the particle is); the gate then applies to |reading − expected| at
  // the mean, and a beam that meets no mapped obstacle at the mean is skipped.
  bool ray_cast = false;
  double range_max = 1.0;  // [m] ray casting stops here
};

// The end point of a hit reading at a pose (beams start at the robot centre).
inline Eigen::Vector2d BeamEnd(const Pose2& pose, const RangeReading& r) {
  const double a = pose.theta + r.bearing;
  return pose.position() + r.range * Eigen::Vector2d(std::cos(a), std::sin(a));
}

// The range at which a beam from `pose` at `bearing` meets the first occupied cell of the field
// (distance 0), stepping half a cell; range_max when it meets none.
double RayCastRange(const LikelihoodField& field, const Pose2& pose, double bearing, double range_max);

// Whether a reading takes part, judged at the cloud's mean pose: a hit that the map explains
// within the gate (a field model: its end point near a mapped obstacle; ray casting: the beam
// meets a mapped obstacle at about the range read).
bool MapReadingUsable(const LikelihoodField& field, const Pose2& mean, const RangeReading& reading,
                      const MapRangeParameters& parameters);

// The number of readings of the scan that MapReadingUsable at the cloud's mean.
int CountUsableMapReadings(const ParticleCloud& current, const RangeScan& scan, const LikelihoodField& field,
                           const MapRangeParameters& parameters);

// Adds the usable readings' log-likelihoods to log_weights (one entry per particle). Returns the
// number of readings used (0: nothing changed).
int AddMapRangeLogWeights(const ParticleCloud& current, const RangeScan& scan, const LikelihoodField& field,
                          const MapRangeParameters& parameters, std::span<double> log_weights);

}  // namespace meander::localization
