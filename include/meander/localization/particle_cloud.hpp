#pragma once
// A particle cloud: the robot's belief about its pose (paper §3), and — stored in a map node —
// the belief about a landmark's pose (§3.3). A plain value type: copied into map nodes, compared
// in tests, passed to the corrections by const reference.

#include <Eigen/Core>
#include <ostream>
#include <span>
#include <vector>

#include "meander/core/pose2.hpp"

namespace meander::localization {

// One hypothesis of the pose plus its importance factor (§3). Weights of a cloud sum to 1; after
// each resampling step all weights are 1/M.
struct Particle {
  double x = 0.0;      // [m]
  double y = 0.0;      // [m]
  double theta = 0.0;  // [rad], wrapped to [-pi, pi)
  double w = 0.0;      // normalised weight, >= 0

  Pose2 pose() const { return {x, y, theta}; }
};

class ParticleCloud {
 public:
  ParticleCloud() = default;
  explicit ParticleCloud(std::vector<Particle> particles) : particles_(std::move(particles)) {}

  // M copies of one pose with weight 1/M: the known start pose at the dock (§3.1).
  static ParticleCloud AtPose(const Pose2& pose, int num_particles);

  int size() const { return static_cast<int>(particles_.size()); }
  bool empty() const { return particles_.empty(); }
  std::span<const Particle> particles() const { return particles_; }
  std::span<Particle> mutable_particles() { return particles_; }
  const Particle& operator[](int i) const { return particles_[static_cast<size_t>(i)]; }

  // The pose estimate used for control and stored in map nodes (§4.2): weighted mean x, mean y
  // and weighted circular mean theta.
  Pose2 Estimate() const;

  // Weighted covariance of the (x, y) components [m²]: the quantity of the paper's Fig. 15.
  Eigen::Matrix2d PositionCovariance() const;

  // Area of the 1-sigma ellipse of PositionCovariance(), pi * sqrt(det) [m²]: one number for
  // "how spread out is the cloud" (§8.3: the area covered by the cloud stays about constant).
  double EllipseArea() const;

  // Circular standard deviation of theta, sqrt(-2 ln R) with R the weighted mean resultant
  // length [rad].
  double HeadingSpread() const;

  // Rescales the weights to sum 1; if they sum to zero (or are not finite), sets them uniform.
  void NormalizeWeights();

 private:
  std::vector<Particle> particles_;
};

std::ostream& operator<<(std::ostream& os, const ParticleCloud& c);

}  // namespace meander::localization
