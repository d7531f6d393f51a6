#pragma once
// Prediction step (paper §3.2): differential-drive odometry of Siegwart & Nourbakhsh, Introduction
// to Autonomous Mobile Robots, §5.2.4. For wheel distances (Δs_l, Δs_r) and axle length b:
//   Δs = (Δs_r + Δs_l)/2, Δθ = (Δs_r − Δs_l)/b,
//   x' = x + Δs cos(θ + Δθ/2), y' = y + Δs sin(θ + Δθ/2), θ' = θ + Δθ.
// Each particle is moved to x' = f(x, Δs) and then drawn as x = (F_Δs C_Δs^½) z + x' with
// z ~ N(0, I₂) and C_Δs = diag(k_odo |Δs_l|, k_odo |Δs_r|), so that its covariance is
// F_Δs C_Δs F_Δsᵀ (the particle's own covariance is zero, §3.2).

#include <Eigen/Core>
#include <span>

#include "meander/core/pose2.hpp"
#include "meander/localization/particle_cloud.hpp"

namespace meander::localization {

// f(x, Δs): the noise-free motion [m, m, rad]. axle = 2 * RobotGeometry::half_axle.
Pose2 DiffDriveMotion(const Pose2& pose, double ds_left, double ds_right, double axle);

// F_Δs = ∂f/∂(Δs_l, Δs_r) at (pose, Δs): rows x, y, θ; columns left, right.
Eigen::Matrix<double, 3, 2> DiffDriveJacobian(const Pose2& pose, double ds_left, double ds_right,
                                              double axle);

// Moves every particle of the cloud by one prediction step. z holds 2 standard normal draws per
// particle (z[2i] for the left, z[2i+1] for the right wheel), so that the delayed correction
// scheme (§3.6) can replay a step with the same draws. k_odo [m] >= 0; weights are unchanged.
void PredictCloud(ParticleCloud& cloud, double ds_left, double ds_right, double k_odo,
                  double axle, std::span<const double> z);

}  // namespace meander::localization
