#include "meander/planner/path_follower.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "meander/core/angles.hpp"

namespace meander::planner {

PathFollower::PathFollower(const PathFollowerOptions& options, std::vector<Eigen::Vector2d> path,
                           std::optional<double> final_heading, double half_axle)
    : options_(options), path_(std::move(path)), final_heading_(final_heading), half_axle_(half_axle) {
  assert(!path_.empty());
  cumulative_.assign(path_.size(), 0.0);
  for (size_t i = 1; i < path_.size(); ++i) cumulative_[i] = cumulative_[i - 1] + (path_[i] - path_[i - 1]).norm();
}

Eigen::Vector2d PathFollower::NormalAt(double s) const {
  for (size_t i = 1; i < path_.size(); ++i) {
    const Eigen::Vector2d ab = path_[i] - path_[i - 1];
    if (ab.squaredNorm() > 0 && (cumulative_[i] >= s || i + 1 == path_.size())) {
      const Eigen::Vector2d t = ab.normalized();
      return {-t.y(), t.x()};
    }
  }
  return Eigen::Vector2d::Zero();
}

double PathFollower::remaining() const { return std::max(0.0, cumulative_.back() - progress_); }

Eigen::Vector2d PathFollower::LookaheadPoint(const Eigen::Vector2d& p) {
  // Project onto the path no further back than the last projection and no further ahead than one
  // look-ahead (so that a path passing near itself is not short-cut).
  double best_s = progress_, best_d = 1e300;
  for (size_t i = 1; i < path_.size(); ++i) {
    if (cumulative_[i] < progress_) continue;
    if (cumulative_[i - 1] > progress_ + options_.lookahead) break;
    const Eigen::Vector2d a = path_[i - 1], ab = path_[i] - path_[i - 1];
    const double len2 = ab.squaredNorm();
    double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    double s = cumulative_[i - 1] + t * std::sqrt(len2);
    if (s < progress_) {
      s = progress_;
      t = len2 > 0 ? (s - cumulative_[i - 1]) / std::sqrt(len2) : 0.0;
    }
    const double d = (a + t * ab - p).norm();
    if (d < best_d) {
      best_d = d;
      best_s = s;
      if (len2 > 0) offset_ = (p - a - t * ab).dot(Eigen::Vector2d(-ab.y(), ab.x())) / std::sqrt(len2);
    }
  }
  progress_ = std::max(progress_, best_s);
  const double target = std::min(cumulative_.back(), progress_ + options_.lookahead);
  for (size_t i = 1; i < path_.size(); ++i) {
    if (cumulative_[i] >= target) {
      const double seg = cumulative_[i] - cumulative_[i - 1];
      const double t = seg > 0 ? (target - cumulative_[i - 1]) / seg : 1.0;
      return path_[i - 1] + t * (path_[i] - path_[i - 1]) + shift_ * NormalAt(target);
    }
  }
  return path_.back() + shift_ * NormalAt(cumulative_.back());
}

control::WheelCommand PathFollower::TurnToward(double err) const {
  // On the spot, slowing down near the target so that the last step does not overshoot.
  const double v = std::min(options_.turn_speed, options_.turn_gain * std::abs(err) * half_axle_);
  return err > 0 ? control::WheelCommand{-v, v} : control::WheelCommand{v, -v};
}

control::WheelCommand PathFollower::Step(const Pose2& est) {
  const Eigen::Vector2d p = est.position();
  const Eigen::Vector2d goal = path_.back() + shift_ * NormalAt(cumulative_.back());
  if (phase_ == FollowPhase::kTurnToPath || phase_ == FollowPhase::kTrack) {
    if ((goal - p).norm() <= options_.goal_tolerance) {
      progress_ = cumulative_.back();
      phase_ = final_heading_ ? FollowPhase::kFinalTurn : FollowPhase::kDone;
    }
  }
  if (phase_ == FollowPhase::kFinalTurn) {
    const double err = AngleDiff(*final_heading_, est.theta);
    if (std::abs(err) <= options_.heading_tolerance) {
      phase_ = FollowPhase::kDone;
    } else {
      return TurnToward(err);
    }
  }
  if (phase_ == FollowPhase::kDone) return {0.0, 0.0};

  const Eigen::Vector2d target = LookaheadPoint(p);
  const Eigen::Vector2d to = target - p;
  const double err = AngleDiff(std::atan2(to.y(), to.x()), est.theta);
  if (phase_ == FollowPhase::kTurnToPath) {
    if (std::abs(err) > options_.heading_tolerance) return TurnToward(err);
    phase_ = FollowPhase::kTrack;
  }
  if (std::abs(err) > options_.turn_in_place_angle) {
    phase_ = FollowPhase::kTurnToPath;
    return TurnToward(err);
  }
  // Pure pursuit: the arc through the target point tangent to the heading, curvature 2 y / L^2.
  const double l2 = std::max(to.squaredNorm(), 1e-6);
  const double lateral = -std::sin(est.theta) * to.x() + std::cos(est.theta) * to.y();
  const double curvature = 2.0 * lateral / l2;
  const double v = options_.speed;
  double omega = v * curvature;
  // Never ask a wheel to run backwards on a path: cap the turn rate at v / half_axle.
  omega = std::clamp(omega, -v / half_axle_, v / half_axle_);
  return {v - omega * half_axle_, v + omega * half_axle_};
}

}  // namespace meander::planner
