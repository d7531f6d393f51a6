#pragma once
// The topo-metric map as a pose graph (issue 37; the paper's §10.2-10.3 outlook): one 2-D pose per
// map node, edges from what the robot measured between nodes, and a least-squares optimisation of
// all poses (Ceres, the solver Cartographer's pose graph uses). Robot side: the poses are
// estimates, the edges the robot's own measurements; the truth never enters.
//
// Edge kinds:
// - kRelativePose: the pose of `to` in the frame of `from` (odometry between consecutive nodes,
//   a scan match, a loop closure measured by min-warping plus range), information 3x3 over
//   (dx, dy, dtheta).
// - kBearing: what min-warping gives without a scale (the paper's §1.2.2): the bearing of `to`
//   seen from `from` in `from`'s frame and the relative orientation theta_to - theta_from,
//   information 2x2 over (bearing, orientation).
// Edges flagged robust go through a Cauchy loss of scale robust_scale (on the whitened residual),
// so that a wrong loop closure bends the graph little and stands out by its residual.
// Deterministic: one thread, a fixed iteration budget, no time limit.
// initial_cost is the first solve's, final_cost the last one's (at robust_scale).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "meander/core/pose2.hpp"

namespace meander::topomap {

enum class PoseGraphEdgeKind { kRelativePose, kBearing };

struct PoseGraphEdge {
  PoseGraphEdgeKind kind = PoseGraphEdgeKind::kRelativePose;
  int from = 0, to = 0;
  Pose2 relative;                  // kRelativePose: `to` in `from`'s frame
  double bearing = 0.0;            // kBearing [rad]: direction of `to` from `from`, in `from`'s frame
  double orientation = 0.0;        // kBearing [rad]: theta_to - theta_from
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();  // kRelativePose (dx, dy, dtheta)
  Eigen::Matrix2d bearing_information = Eigen::Matrix2d::Identity();  // kBearing (bearing, orientation)
  bool robust = false;             // through the Cauchy loss (loop closures)
};

struct PoseGraphOptions {
  double robust_scale = 1.0;   // Cauchy loss scale on the whitened residual (1: one standard deviation)
  int max_iterations = 100;       // per solve
  // Graduated non-convexity over the robust edges: solves with the Cauchy scale robust_scale x
  // graduated_factor^k for k = graduated_steps ... 0 (0 steps: one solve at robust_scale).
  int graduated_steps = 4;
  double graduated_factor = 4.0;
  // A robust edge whose whitened squared residual after the optimisation exceeds this counts as
  // rejected (chi-square with 3 degrees of freedom: 11.3 is the 99 % quantile).
  double outlier_chi2 = 11.3;

  template <class V>
  void Visit(V& v) {
    v("robust_scale", robust_scale, 1e-3, 1e3, "Cauchy loss scale of loop-closure edges, in standard deviations (1)");
    v("max_iterations", max_iterations, 1, 100000, "optimiser iterations per solve at most (100)");
    v("graduated_steps", graduated_steps, 0, 20, "solves with a wider robust loss before the last (4)");
    v("graduated_factor", graduated_factor, 1.0, 100.0, "how much wider each earlier solve's loss is (4)");
    v("outlier_chi2", outlier_chi2, 0.0, 1e6, "a robust edge with a larger whitened squared residual is rejected (11.3)");
  }
};

struct PoseGraphResult {
  std::vector<Pose2> poses;           // per node, optimised
  std::vector<double> edge_chi2;      // per edge: whitened squared residual after the optimisation
  std::vector<bool> rejected;         // per edge: robust and above outlier_chi2
  double initial_cost = 0.0, final_cost = 0.0;
  int iterations = 0;
  bool converged = false;
};

class PoseGraph {
 public:
  // Returns the node's id (dense from 0).
  int AddNode(const Pose2& initial);
  void AddEdge(const PoseGraphEdge& edge);
  // Held where it is (at least one node must be: the dock).
  void Fix(int node);

  int nodes() const { return int(initial_.size()); }
  const std::vector<PoseGraphEdge>& edges() const { return edges_; }
  const Pose2& initial(int node) const { return initial_[size_t(node)]; }

  // The odometry edge between two poses, covariance from the paper's prediction model (§3.2):
  // per metre of travel k_odo^2 on the along and across position and on the heading, at least
  // `floor` on each (for a standing turn).
  static PoseGraphEdge OdometryEdge(int from, int to, const Pose2& from_pose, const Pose2& to_pose, double k_odo,
                                    double floor = 1e-6);

  PoseGraphResult Optimize(const PoseGraphOptions& options = {}) const;

 private:
  std::vector<Pose2> initial_;
  std::vector<uint8_t> fixed_;
  std::vector<PoseGraphEdge> edges_;
};

}  // namespace meander::topomap
