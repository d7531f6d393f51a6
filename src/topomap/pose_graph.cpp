#include "meander/topomap/pose_graph.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "meander/core/angles.hpp"

namespace meander::topomap {
namespace {

template <typename T>
T Wrap(const T& a) {
  return ceres::atan2(ceres::sin(a), ceres::cos(a));
}

// The whitened error of a relative-pose measurement: sqrt(information) (predicted - measured).
struct RelativePoseError {
  RelativePoseError(const Pose2& measured, const Eigen::Matrix3d& sqrt_information)
      : measured_(measured), sqrt_information_(sqrt_information) {}
  template <typename T>
  bool operator()(const T* const a, const T* const b, T* residual) const {
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    const T c = ceres::cos(a[2]), s = ceres::sin(a[2]);
    T e[3];
    e[0] = c * dx + s * dy - T(measured_.x);
    e[1] = -s * dx + c * dy - T(measured_.y);
    e[2] = Wrap(b[2] - a[2] - T(measured_.theta));
    for (int i = 0; i < 3; ++i)
      residual[i] = T(sqrt_information_(i, 0)) * e[0] + T(sqrt_information_(i, 1)) * e[1] + T(sqrt_information_(i, 2)) * e[2];
    return true;
  }
  Pose2 measured_;
  Eigen::Matrix3d sqrt_information_;
};

// The whitened error of a bearing and relative orientation (min-warping's partial pose).
struct BearingError {
  BearingError(double bearing, double orientation, const Eigen::Matrix2d& sqrt_information)
      : bearing_(bearing), orientation_(orientation), sqrt_information_(sqrt_information) {}
  template <typename T>
  bool operator()(const T* const a, const T* const b, T* residual) const {
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    T e[2];
    e[0] = Wrap(ceres::atan2(dy, dx) - a[2] - T(bearing_));
    e[1] = Wrap(b[2] - a[2] - T(orientation_));
    for (int i = 0; i < 2; ++i) residual[i] = T(sqrt_information_(i, 0)) * e[0] + T(sqrt_information_(i, 1)) * e[1];
    return true;
  }
  double bearing_, orientation_;
  Eigen::Matrix2d sqrt_information_;
};

// Upper-triangular square root of a symmetric positive-definite information matrix (L^T of its
// Cholesky factor: e^T I e = |L^T e|^2).
template <int N>
Eigen::Matrix<double, N, N> SqrtInformation(const Eigen::Matrix<double, N, N>& information) {
  const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(information);
  if (llt.info() != Eigen::Success) throw std::invalid_argument("pose graph: an edge's information is not positive definite");
  return llt.matrixL().transpose();
}

}  // namespace

int PoseGraph::AddNode(const Pose2& initial) {
  initial_.push_back(initial);
  fixed_.push_back(0);
  return int(initial_.size()) - 1;
}

void PoseGraph::AddEdge(const PoseGraphEdge& edge) {
  if (edge.from < 0 || edge.to < 0 || edge.from >= nodes() || edge.to >= nodes() || edge.from == edge.to)
    throw std::invalid_argument("pose graph: an edge between unknown or equal nodes");
  edges_.push_back(edge);
}

void PoseGraph::Fix(int node) { fixed_.at(size_t(node)) = 1; }

PoseGraphEdge PoseGraph::OdometryEdge(int from, int to, const Pose2& from_pose, const Pose2& to_pose, double k_odo,
                                      double floor) {
  PoseGraphEdge e;
  e.kind = PoseGraphEdgeKind::kRelativePose;
  e.from = from;
  e.to = to;
  e.relative = from_pose.inverse() * to_pose;
  const double travel = std::hypot(e.relative.x, e.relative.y) + 0.5 * std::abs(e.relative.theta);
  const double variance = std::max(floor, k_odo * k_odo * travel);
  e.information = Eigen::Matrix3d::Identity() / variance;
  return e;
}

PoseGraphResult PoseGraph::Optimize(const PoseGraphOptions& options) const {
  PoseGraphResult out;
  std::vector<std::array<double, 3>> x(initial_.size());
  for (size_t i = 0; i < initial_.size(); ++i) x[i] = {initial_[i].x, initial_[i].y, initial_[i].theta};
  // Graduated non-convexity: the robust edges' Cauchy scale starts wide (almost a quadratic, so
  // that right loop closures far from the dead-reckoned poses pull the graph into place) and
  // shrinks to robust_scale, each solve starting where the last ended; by then a wrong closure
  // has the largest residual and the loss lets go of it.
  bool any_robust = false;
  for (const PoseGraphEdge& e : edges_) any_robust = any_robust || e.robust;
  std::vector<double> scales = {options.robust_scale};
  if (any_robust && options.graduated_steps > 0) {
    scales.clear();
    for (int k = options.graduated_steps; k >= 0; --k) scales.push_back(options.robust_scale * std::pow(options.graduated_factor, k));
  }
  bool first = true;
  for (const double scale : scales) {
    ceres::Problem::Options problem_options;
    problem_options.loss_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    for (const PoseGraphEdge& e : edges_) {
      ceres::CostFunction* cost = nullptr;
      if (e.kind == PoseGraphEdgeKind::kRelativePose)
        cost = new ceres::AutoDiffCostFunction<RelativePoseError, 3, 3, 3>(
            new RelativePoseError(e.relative, SqrtInformation<3>(e.information)));
      else
        cost = new ceres::AutoDiffCostFunction<BearingError, 2, 3, 3>(
            new BearingError(e.bearing, e.orientation, SqrtInformation<2>(e.bearing_information)));
      ceres::LossFunction* loss = e.robust ? new ceres::CauchyLoss(scale) : nullptr;
      problem.AddResidualBlock(cost, loss, x[size_t(e.from)].data(), x[size_t(e.to)].data());
    }
    bool any_fixed = false;
    for (size_t i = 0; i < x.size(); ++i) {
      if (!problem.HasParameterBlock(x[i].data())) continue;
      if (fixed_[i]) {
        problem.SetParameterBlockConstant(x[i].data());
        any_fixed = true;
      }
    }
    if (!any_fixed && !x.empty() && problem.HasParameterBlock(x[0].data())) problem.SetParameterBlockConstant(x[0].data());
    if (edges_.empty()) break;
    ceres::Solver::Options solver;
    solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    solver.max_num_iterations = options.max_iterations;
    solver.num_threads = 1;
    solver.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    if (first) out.initial_cost = summary.initial_cost;
    first = false;
    out.final_cost = summary.final_cost;
    out.iterations += int(summary.iterations.size());
    out.converged = summary.termination_type == ceres::CONVERGENCE;
  }
  for (const auto& p : x) out.poses.push_back(Pose2(p[0], p[1], WrapAngle(p[2])));
  // Each edge's whitened squared residual without its loss.
  for (size_t k = 0; k < edges_.size(); ++k) {
    const PoseGraphEdge& e = edges_[k];
    double r[3] = {0, 0, 0};
    const double* params[2] = {x[size_t(e.from)].data(), x[size_t(e.to)].data()};
    int n = 3;
    if (e.kind == PoseGraphEdgeKind::kRelativePose) {
      RelativePoseError(e.relative, SqrtInformation<3>(e.information))(params[0], params[1], r);
    } else {
      BearingError(e.bearing, e.orientation, SqrtInformation<2>(e.bearing_information))(params[0], params[1], r);
      n = 2;
    }
    double chi2 = 0.0;
    for (int i = 0; i < n; ++i) chi2 += r[i] * r[i];
    out.edge_chi2.push_back(chi2);
    out.rejected.push_back(e.robust && chi2 > options.outlier_chi2);
  }
  return out;
}

}  // namespace meander::topomap
