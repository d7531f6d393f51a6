#pragma once
// The lane measures of paper §7 (DESIGN.md §3), computed on the world side from the TRUE poses
// at the map nodes (and, for posdiff, the robot's estimates there). Pure functions of
// (true positions, estimated positions, lane ids); nodes are given in driving order, lanes are
// identified by consecutive ids (the "previous lane" of lane k is lane k-1).
//
//  posdiff   mean over all nodes of |estimated - true| [m]
//  lanedev   mean over the nodes of lane 1, 2, ... of | min distance to the true nodes of the
//            previous lane - lane distance | [m]
//  fitdev    mean over lanes of sqrt(smallest eigenvalue of the covariance of the lane's true
//            node positions) — the rms perpendicular distance from the PCA line [m]
//  fitangdev mean over lanes of acos|cos(beta_fit - beta)| (sign of the eigenvector free) [rad]
//  angdiff   mean over lanes 1, 2, ... of sgn(cos(d)) asin(sin(d)), d = beta_fit - beta_fit,0 [rad]
//
// A measure without data (e.g. lanedev of a one-lane run) is NaN. Lanes with fewer than two
// nodes have no line fit and are left out of the fit measures.

#include <Eigen/Core>
#include <span>
#include <vector>

namespace meander::eval {

struct LineFit {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double angle = 0.0;          // [rad] direction of the principal eigenvector, in [-pi/2, pi/2)
  double perpendicular_rms = 0.0;  // [m] sqrt of the smallest eigenvalue
  int count = 0;
};

// PCA line fit (covariance normalised by n, so the smallest eigenvalue is the mean squared
// perpendicular distance, §7). Needs at least 2 points (count < 2: angle 0, rms 0).
LineFit FitLine(std::span<const Eigen::Vector2d> points);

double PosDiff(std::span<const Eigen::Vector2d> truth, std::span<const Eigen::Vector2d> estimate);
double LaneDev(std::span<const Eigen::Vector2d> truth, std::span<const int> lane_ids,
               double lane_distance);
double FitDev(std::span<const Eigen::Vector2d> truth, std::span<const int> lane_ids);
// desired_angle: the lane angle beta of the plan (either driving direction; §7 in simulation).
double FitAngDev(std::span<const Eigen::Vector2d> truth, std::span<const int> lane_ids,
                 double desired_angle);
double AngDiff(std::span<const Eigen::Vector2d> truth, std::span<const int> lane_ids);

struct LaneMeasures {
  double posdiff = 0.0, lanedev = 0.0, fitdev = 0.0, fitangdev = 0.0, angdiff = 0.0;
  int nodes = 0;
  int lanes = 0;
};

LaneMeasures ComputeLaneMeasures(std::span<const Eigen::Vector2d> truth,
                                 std::span<const Eigen::Vector2d> estimate,
                                 std::span<const int> lane_ids, double lane_distance,
                                 double desired_angle);

// The true node positions grouped by lane id (ascending ids), for the measures and plots.
std::vector<std::vector<Eigen::Vector2d>> GroupByLane(std::span<const Eigen::Vector2d> points,
                                                      std::span<const int> lane_ids,
                                                      std::vector<int>* ids_out = nullptr);

}  // namespace meander::eval
