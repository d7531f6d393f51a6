#include "meander/topomap/pose_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/core/random.hpp"

namespace meander::topomap {
namespace {

// A 4 m x 4 m square driven anticlockwise, a node every 0.1 m and a quarter turn at each corner:
// the true poses.
std::vector<Pose2> SquareLoop() {
  std::vector<Pose2> truth;
  Pose2 p(0.0, 0.0, 0.0);
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < 40; ++k) {
      truth.push_back(p);
      p = p * Pose2(0.1, 0.0, 0.0);
    }
    p = p * Pose2(0.0, 0.0, kPi / 2);
  }
  truth.push_back(p);  // back at the start
  return truth;
}

// The odometry of that loop with a heading bias of `bias` rad per metre (uneven wheels, the
// paper's eta): the dead-reckoned poses, which do not close.
std::vector<Pose2> DeadReckoning(const std::vector<Pose2>& truth, double bias) {
  std::vector<Pose2> odo = {truth.front()};
  for (size_t i = 1; i < truth.size(); ++i) {
    Pose2 step = truth[i - 1].inverse() * truth[i];
    step.theta += bias * std::hypot(step.x, step.y);
    odo.push_back(odo.back() * step);
  }
  return odo;
}

// The odometry edges' noise gain: a heading bias is an error the edges must allow for, so it is
// larger than the filter's k_odo for random noise (0.006): 0.05 gives the whole loop a heading
// standard deviation of 0.2 rad against the bias's 0.32 rad.
constexpr double kOdoGraph = 0.05;

PoseGraph OdometryGraph(const std::vector<Pose2>& odo, double k_odo) {
  PoseGraph g;
  for (const Pose2& p : odo) g.AddNode(p);
  g.Fix(0);
  for (size_t i = 1; i < odo.size(); ++i)
    g.AddEdge(PoseGraph::OdometryEdge(int(i - 1), int(i), odo[i - 1], odo[i], k_odo));
  return g;
}

PoseGraphEdge LoopClosure(int from, int to, const Pose2& relative, double sigma_xy, double sigma_theta) {
  PoseGraphEdge e;
  e.from = from;
  e.to = to;
  e.relative = relative;
  e.information = Eigen::Vector3d(1 / (sigma_xy * sigma_xy), 1 / (sigma_xy * sigma_xy), 1 / (sigma_theta * sigma_theta))
                      .asDiagonal();
  e.robust = true;
  return e;
}

double MaxError(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  double m = 0.0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, a[i].DistanceTo(b[i]));
  return m;
}

// Odometry with a heading bias of 0.02 rad/m ends 0.9 m from the start after the 16 m loop; one
// loop closure (the end seen again at the start, to 1 cm) closes it to within 5 cm everywhere.
TEST(PoseGraph, ASquareLoopWithAHeadingBiasClosesToFiveCentimetres) {
  const std::vector<Pose2> truth = SquareLoop();
  const std::vector<Pose2> odo = DeadReckoning(truth, 0.02);
  const int last = int(odo.size()) - 1;
  ASSERT_GT(odo.back().DistanceTo(truth.back()), 0.8);
  PoseGraph g = OdometryGraph(odo, kOdoGraph);
  g.AddEdge(LoopClosure(0, last, truth.front().inverse() * truth.back(), 0.01, 0.01));
  const PoseGraphResult r = g.Optimize();
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.final_cost, r.initial_cost);
  EXPECT_LT(r.poses.back().DistanceTo(truth.back()), 0.05);
  EXPECT_LT(MaxError(r.poses, truth), 0.05) << "dead reckoning was " << MaxError(odo, truth) << " m off";
  EXPECT_FALSE(r.rejected.back());
}

// A wrong loop closure (two nodes on opposite sides of the square said to be 0.2 m apart) among
// right ones: the robust loss keeps the map as the right ones make it, and the wrong one is the
// rejected edge.
TEST(PoseGraph, AFalseLoopClosureIsRejectedByTheRobustLoss) {
  const std::vector<Pose2> truth = SquareLoop();
  const std::vector<Pose2> odo = DeadReckoning(truth, 0.02);
  const int last = int(odo.size()) - 1;
  PoseGraph right = OdometryGraph(odo, kOdoGraph);
  // Right closures: the start seen again at the end, and two corners revisited.
  right.AddEdge(LoopClosure(0, last, truth.front().inverse() * truth.back(), 0.01, 0.01));
  right.AddEdge(LoopClosure(40, 120, truth[40].inverse() * truth[120], 0.02, 0.02));
  PoseGraph with_false = right;
  with_false.AddEdge(LoopClosure(20, 100, Pose2(0.2, 0.0, kPi), 0.02, 0.02));  // truly 4 m apart
  const PoseGraphResult clean = right.Optimize(), robust = with_false.Optimize();
  EXPECT_LT(MaxError(clean.poses, truth), 0.05);
  EXPECT_LT(MaxError(robust.poses, clean.poses), 0.05);
  ASSERT_EQ(robust.rejected.size(), with_false.edges().size());
  EXPECT_TRUE(robust.rejected.back());
  int rejected = 0;
  for (bool b : robust.rejected) rejected += b;
  EXPECT_EQ(rejected, 1);
  // Without the robust loss the same wrong closure bends the map by metres.
  PoseGraph plain = with_false;
  PoseGraph naive;
  for (int i = 0; i < plain.nodes(); ++i) naive.AddNode(plain.initial(i));
  naive.Fix(0);
  for (PoseGraphEdge e : plain.edges()) {
    e.robust = false;
    naive.AddEdge(e);
  }
  EXPECT_GT(MaxError(naive.Optimize().poses, truth), 0.5);
}

// Min-warping's partial pose (bearing and relative orientation, no distance) from three fixed
// nodes places a fourth node where it is.
TEST(PoseGraph, BearingsFromThreeNodesPlaceAFourth) {
  const std::vector<Pose2> fixed = {Pose2(0, 0, 0), Pose2(3, 0, 1.0), Pose2(0, 2, -0.5)};
  const Pose2 truth(1.2, 0.9, 0.3);
  PoseGraph g;
  for (const Pose2& p : fixed) g.Fix(g.AddNode(p));
  const int free = g.AddNode(Pose2(2.0, 1.5, 0.0));
  for (int i = 0; i < 3; ++i) {
    PoseGraphEdge e;
    e.kind = PoseGraphEdgeKind::kBearing;
    e.from = i;
    e.to = free;
    const Eigen::Vector2d d = truth.position() - fixed[size_t(i)].position();
    e.bearing = WrapAngle(std::atan2(d.y(), d.x()) - fixed[size_t(i)].theta);
    e.orientation = WrapAngle(truth.theta - fixed[size_t(i)].theta);
    e.bearing_information = Eigen::Matrix2d::Identity() / (0.01 * 0.01);
    g.AddEdge(e);
  }
  const PoseGraphResult r = g.Optimize();
  EXPECT_LT(r.poses[size_t(free)].DistanceTo(truth), 1e-3);
  EXPECT_NEAR(AngleDiff(r.poses[size_t(free)].theta, truth.theta), 0.0, 1e-3);
}

}  // namespace
}  // namespace meander::topomap
