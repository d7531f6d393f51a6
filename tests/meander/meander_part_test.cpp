// MeanderPart against a test double of the robot (robot side only: no world, no simulator): a
// perfect body in an axis-aligned rectangular room, exact range beams and exact homing.

#include "meander/meander/meander_part.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace meander::meander {
namespace {

class FakeRobot : public control::RobotInterface, public homing::HomingMethod {
 public:
  FakeRobot(double width, double depth, const Pose2& start) : w_(width), d_(depth), pose_(start) {}

  SimTime Now() const override { return now_; }
  double CycleTime() const override { return 0.1; }
  WheelOdometry Step(const control::WheelCommand& c) override {
    const double dl = c.v_left * 0.1, dr = c.v_right * 0.1, ds = 0.5 * (dl + dr), dth = (dr - dl) / 0.309;
    pose_ = {pose_.x + ds * std::cos(pose_.theta + dth / 2), pose_.y + ds * std::sin(pose_.theta + dth / 2),
             WrapAngle(pose_.theta + dth)};
    now_ += 0.1;
    max_y_ = std::max(max_y_, pose_.y);
    return {now_, dl, dr};
  }
  bool Bumped() const override { return false; }
  RangeScan ReadRanges() override {
    RangeScan s;
    for (double deg : {0.0, 30.0, 60.0, 90.0, 180.0, -90.0, -60.0, -30.0}) {
      const double a = pose_.theta + DegToRad(deg), c = std::cos(a), sn = std::sin(a);
      double t = std::numeric_limits<double>::infinity();
      if (c > 1e-9) t = std::min(t, (w_ - pose_.x) / c);
      if (c < -1e-9) t = std::min(t, -pose_.x / c);
      if (sn > 1e-9) t = std::min(t, (d_ - pose_.y) / sn);
      if (sn < -1e-9) t = std::min(t, -pose_.y / sn);
      s.readings.push_back({DegToRad(deg), t, t <= 1.0});
    }
    return s;
  }
  homing::View CaptureView() override {
    homing::View v;
    v.capture_id = static_cast<int64_t>(captures_.size());
    captures_[v.capture_id] = pose_;
    return v;
  }
  homing::HomingMeasurement Home(const homing::View& snap, const homing::View& cur,
                                 const std::optional<homing::HomingPrediction>&) override {
    const Pose2 s = captures_.at(snap.capture_id), c = captures_.at(cur.capture_id);
    ++calls_;
    homed_to_.push_back(s);
    return {true, WrapAngle(std::atan2(s.y - c.y, s.x - c.x) - c.theta), WrapAngle(s.theta - c.theta), 0.0};
  }
  bool NeedsImages() const override { return false; }

  const Pose2& pose() const { return pose_; }
  void Place(const Pose2& pose) { pose_ = pose; }  // carried elsewhere (between parts)
  double max_y() const { return max_y_; }
  int calls() const { return calls_; }
  const std::vector<Pose2>& homed_to() const { return homed_to_; }  // every snapshot's true pose homed to

 private:
  double w_, d_;
  Pose2 pose_;
  SimTime now_ = 0.0;
  double max_y_ = 0.0;
  int calls_ = 0;
  std::vector<Pose2> homed_to_;
  std::map<int64_t, Pose2> captures_;
};

struct Rig {
  FakeRobot robot;
  localization::ParticleFilter filter;
  topomap::TopoMetricMap map;
  topomap::LandmarkSelector landmarks;
  Rig(double width, double depth, const Pose2& start)
      : robot(width, depth, start), filter(localization::ParticleFilterOptions{}, RobotGeometry{}, start, Rng(1)) {}
};

// Runs a part of one lane with `spec` from where the rig stands; returns its progress.
PartProgress RunOneLane(Rig& rig, const PartSpec& spec) {
  MeanderPartOptions o;
  o.max_lanes = 1;
  MeanderPart part(o, {}, RobotGeometry{}, spec, rig.robot, rig.filter, rig.map, rig.landmarks, rig.robot);
  part.Run();
  return part.progress();
}

// Part 0: one lane of `length` along the wall, from where the rig stands.
void RunOneLanePart(Rig& rig, double length) {
  PartSpec first;
  first.max_lane_length = length;
  RunOneLane(rig, first);
}

// Part 1: a one-lane part along `angle` from where the robot stands, its first lane guided by
// map nodes but without a border lane.
PartSpec NextPartWithoutBorder(double angle, Side side, double length) {
  PartSpec next;
  next.part_id = 1;
  next.lane_angle = angle;
  next.next_side = side;
  next.guide = FirstLaneGuide::kMapNodes;
  next.max_lane_length = length;
  return next;
}

TEST(MeanderPart, DrivesParallelReversedLanesAwayFromTheWall) {
  Rig rig(3.0, 3.0, {0.5, 0.3, 0.0});  // wall 0.3 m to the right (y = 0)
  MeanderPartOptions o;
  o.max_lanes = 4;
  PartSpec spec;
  MeanderPart part(o, {}, RobotGeometry{}, spec, rig.robot, rig.filter, rig.map, rig.landmarks, rig.robot);
  int steps = 0;
  while (part.Step()) ++steps;
  EXPECT_EQ(part.end_reason(), PartEnd::kMaxLanes);
  EXPECT_EQ(steps + 1, part.progress().cycles);
  ASSERT_EQ(part.lanes().size(), 4u);
  for (size_t k = 0; k < 4; ++k) {
    const DrivenLane& lane = part.lanes()[k];
    // Lanes stack up to the left (away from the wall), alternate in direction, 0.3 m apart.
    EXPECT_NEAR(std::abs(AngleDiff(lane.line.angle, k % 2 == 0 ? 0.0 : kPi)), 0.0, 1e-9) << k;
    EXPECT_NEAR(lane.line.start.y(), 0.3 + 0.3 * static_cast<double>(k), 0.03) << k;
    EXPECT_GE(lane.node_ids.size(), 10u) << k;
    EXPECT_LE(lane.node_ids.size(), 20u) << k;
    for (int id : lane.node_ids) EXPECT_EQ(rig.map.node(id).lane_id, static_cast<int>(k));
  }
  EXPECT_GT(rig.robot.calls(), 0);  // homing on lanes 1..3 and in the turns
  EXPECT_EQ(part.progress().nodes, rig.map.size());
}

TEST(MeanderPart, NoLaneRunsBeyondThePreviousLane) {
  Rig rig(4.0, 3.0, {0.5, 0.3, 0.0});
  MeanderPartOptions o;
  o.max_lanes = 3;
  PartSpec spec;
  spec.max_lane_length = 1.0;  // lane 0 stops after 1 m; the others must stay within its extent
  MeanderPart part(o, {}, RobotGeometry{}, spec, rig.robot, rig.filter, rig.map, rig.landmarks, rig.robot);
  part.Run();
  ASSERT_EQ(part.lanes().size(), 3u);
  for (const DrivenLane& lane : part.lanes())
    for (int id : lane.node_ids) {
      EXPECT_GT(rig.map.node(id).estimate.x, 0.5 - 0.06);
      EXPECT_LT(rig.map.node(id).estimate.x, 1.5 + 0.06);
    }
}

TEST(MeanderPart, EndsWhenNoFurtherLaneFits) {
  // 1.2 m deep: from y = 0.3, lanes at 0.3, 0.6, 0.9 leave no room for a fourth at 1.2.
  Rig rig(3.0, 1.2, {0.5, 0.3, 0.0});
  MeanderPartOptions o;
  PartSpec spec;
  MeanderPart part(o, {}, RobotGeometry{}, spec, rig.robot, rig.filter, rig.map, rig.landmarks, rig.robot);
  part.Run();
  EXPECT_EQ(part.end_reason(), PartEnd::kNoSpace);
  EXPECT_LE(part.lanes().size(), 3u);
  EXPECT_GE(part.lanes().size(), 2u);
  EXPECT_LT(rig.robot.max_y() + 0.165, 1.2);  // the body never reached the far wall
}

// A first lane without a border lane (across lane ends, from a frontier, on free floor) homes
// against earlier parts' nodes near it when asked to, and runs on odometry alone when not.
TEST(MeanderPart, FirstLaneWithoutBorderLaneHomesAgainstNearbyNodesOfEarlierParts) {
  for (const double radius : {0.0, 1.0}) {
    Rig rig(4.0, 3.0, {0.5, 0.3, 0.0});
    RunOneLanePart(rig, 1.0);
    const int calls_before = rig.robot.calls();
    const int nodes_before = rig.map.size();
    PartSpec next = NextPartWithoutBorder(kPi / 2, Side::kRight, 0.8);  // away from part 0's lane, along +y
    next.nearby_landmark_radius = radius;
    const PartProgress progress = RunOneLane(rig, next);
    ASSERT_GT(rig.map.size(), nodes_before + 3) << radius;
    if (radius > 0) {
      EXPECT_GT(progress.homing_calls, 0);
      EXPECT_GT(rig.robot.calls(), calls_before);
    } else {
      EXPECT_EQ(progress.homing_calls, 0);
      EXPECT_EQ(rig.robot.calls(), calls_before);
    }
  }
}

// Nearby and cross-part landmarks are only nodes the robot's map shows in sight (a wall
// believed at x = 1.2 hides the end of part 0's lane); without the sight test the same lane homes
// against nodes on both sides of it.
TEST(MeanderPart, NearbyAndCrossLandmarksAreOnlyNodesInSight) {
  for (const bool sight : {false, true}) {
    Rig rig(4.0, 3.0, {0.5, 0.3, 0.0});
    RunOneLanePart(rig, 1.0);  // part 0's nodes from x = 0.5 to 1.5 along y = 0.3
    const size_t homed_before = rig.robot.homed_to().size();
    PartSpec next = NextPartWithoutBorder(kPi / 2, Side::kLeft, 0.8);  // from x = 1.5 along +y
    next.nearby_landmark_radius = 1.0;
    next.cross_landmark_radius = 1.0;
    if (sight) {
      next.landmark_in_sight = [](const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
        return (from.x() < 1.2) == (to.x() < 1.2);
      };
    }
    RunOneLane(rig, next);
    int beyond = 0, before = 0;
    for (size_t i = homed_before; i < rig.robot.homed_to().size(); ++i)
      (rig.robot.homed_to()[i].x < 1.2 ? before : beyond) += 1;
    EXPECT_GT(beyond, 0) << sight;  // the robot itself stands beyond the wall: those stay in sight
    if (sight) EXPECT_EQ(before, 0);
    else EXPECT_GT(before, 0);
  }
}

// A part whose start estimate is 0.2 m off (the error an apartment run carries from part to
// part) and whose first lane has nothing to home against: with cross landmarks its nodes home
// against the earlier part's nodes beside it and the estimate comes back; without, it stays off.
TEST(MeanderPart, CrossLandmarksPullADriftedPartBackOntoTheEarlierPart) {
  std::map<double, double> error;  // cross radius -> final |estimate - truth| [m]
  for (const double radius : {0.0, 1.0}) {
    Rig rig(4.0, 3.0, {0.5, 0.3, 0.0});
    RunOneLanePart(rig, 2.0);
    const int part0_nodes = rig.map.size();
    // The robot is put one lane distance beside the end of part 0's lane, facing back along it;
    // its estimate says 0.2 m further from the lane, with a cloud as wide as that error (100
    // particles evenly over y +- 0.25 m around the estimate).
    const Pose2 truth{rig.robot.pose().x, 0.6, kPi};
    rig.robot.Place(truth);
    std::vector<localization::Particle> spread;
    for (int i = 0; i < 100; ++i) spread.push_back({truth.x, truth.y + 0.2 + 0.005 * (i - 49.5), truth.theta, 0.01});
    rig.filter.SetCloud(localization::ParticleCloud(spread));
    // Back along part 0's lane, on odometry alone but for the cross landmarks.
    PartSpec next = NextPartWithoutBorder(kPi, Side::kLeft, 1.5);
    next.cross_landmark_radius = radius;
    const PartProgress progress = RunOneLane(rig, next);
    ASSERT_GT(rig.map.size(), part0_nodes + 5) << radius;
    if (radius == 0.0) EXPECT_EQ(progress.homing_calls, 0);
    else EXPECT_GT(progress.homing_calls, rig.map.size() - part0_nodes);  // several a node
    error[radius] = (rig.filter.Estimate().position() - rig.robot.pose().position()).norm();
  }
  EXPECT_GT(error[0.0], 0.15);
  EXPECT_LT(error[1.0], 0.5 * error[0.0]);
}

// A round pillar of radius 0.6 m at (2, 2) in a 6 m x 4 m room, the body starting 0.2 m from it,
// heading along its tangent with the pillar on the left: the range corrections against a
// straight wall would hold the estimate "parallel" and the lane controller would steer the body
// round the pillar (aws_small_house: a dock chosen beside a block, 2π of true turn on lane 0).
class PillarRobot : public FakeRobot {
 public:
  PillarRobot() : FakeRobot(6.0, 4.0, {2.0, 2.0 - 0.6 - 0.165 - 0.2, 0.0}) {}
  RangeScan ReadRanges() override {
    RangeScan s = FakeRobot::ReadRanges();
    for (RangeReading& r : s.readings) {
      const double a = pose().theta + r.bearing;
      const Eigen::Vector2d d(std::cos(a), std::sin(a)), o = pose().position() - Eigen::Vector2d(2.0, 2.0);
      // |o + t d| = 0.6: t^2 + 2 (o.d) t + |o|^2 - 0.36 = 0, the nearer root.
      const double b = o.dot(d), disc = b * b - (o.squaredNorm() - 0.36);
      if (disc < 0.0) continue;
      const double t = -b - std::sqrt(disc);
      if (t > 0.0 && t < r.range) r.range = t;
      r.hit = r.range <= 1.0;
    }
    return s;
  }
};

TEST(MeanderPart, AFirstLaneAlongAWallEndsWhereTheWallBends) {
  std::map<double, double> turned;  // wall_bend_limit -> |true heading change| over lane 0 [rad]
  for (const double limit : {0.0, 0.3}) {
    PillarRobot robot;
    localization::ParticleFilter filter(localization::ParticleFilterOptions{}, RobotGeometry{}, robot.pose(), Rng(1));
    topomap::TopoMetricMap map;
    topomap::LandmarkSelector landmarks;
    MeanderPartOptions o;
    o.max_lanes = 1;
    o.max_snapshots = 60;  // 6 m: a lane that follows the pillar would go most of the way round
    o.wall_bend_limit = limit;
    PartSpec spec;
    spec.wall_side = Side::kLeft;
    spec.max_lane_length = 6.0;
    MeanderPart part(o, {}, RobotGeometry{}, spec, robot, filter, map, landmarks, robot);
    double total = 0.0, last = robot.pose().theta;
    while (part.Step() && part.progress().lanes_done == 0) {
      total += AngleDiff(robot.pose().theta, last);
      last = robot.pose().theta;
    }
    turned[limit] = std::abs(total);
  }
  EXPECT_GT(turned[0.0], 1.5);  // without: the body follows the pillar round
  EXPECT_LT(turned[0.3], 0.6);  // with: the lane ends where the pillar bends away
}

// The wall the first lane follows ends: the room's south wall exists only up to x = 2 m, and the
// side beams see nothing beyond (an opening as wide as the room). Past the end the lane would run
// on odometry alone (hrl_house: 5 m of it, curving 0.8 rad with the wheels' systematic error).
class WallEndRobot : public FakeRobot {
 public:
  WallEndRobot() : FakeRobot(6.0, 4.0, {0.3, 0.2, 0.0}) {}
  RangeScan ReadRanges() override {
    RangeScan s = FakeRobot::ReadRanges();
    for (RangeReading& r : s.readings) {
      const double a = pose().theta + r.bearing;
      const double x = pose().x + r.range * std::cos(a), y = pose().y + r.range * std::sin(a);
      if (std::abs(y) < 1e-6 && x > 2.0) {
        r.range = 1.0;
        r.hit = false;
      }
    }
    return s;
  }
};

TEST(MeanderPart, AFirstLaneAlongAWallEndsAMetrePastTheWallsEnd) {
  std::map<double, double> end_x;  // wall_lost_distance -> x where lane 0 ended [m]
  for (const double lost : {0.0, 1.0}) {
    WallEndRobot robot;
    localization::ParticleFilter filter(localization::ParticleFilterOptions{}, RobotGeometry{}, robot.pose(), Rng(1));
    topomap::TopoMetricMap map;
    topomap::LandmarkSelector landmarks;
    MeanderPartOptions o;
    o.max_lanes = 1;
    o.max_snapshots = 60;
    PartSpec spec;
    spec.wall_lost_distance = lost;
    spec.wall_side = Side::kRight;
    spec.max_lane_length = 5.0;
    MeanderPart part(o, {}, RobotGeometry{}, spec, robot, filter, map, landmarks, robot);
    while (part.Step() && part.progress().lanes_done == 0) {}
    end_x[lost] = robot.pose().x;
  }
  EXPECT_GT(end_x[0.0], 4.5);  // off: on to the lane's length
  EXPECT_GT(end_x[1.0], 2.8);  // doors (up to 0.9 m) are crossed ...
  EXPECT_LT(end_x[1.0], 3.3);  // ... a metre past the end, the lane ends
}

}  // namespace
}  // namespace meander::meander
