#include "meander/meander/meander_part.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "meander/control/front_clearance.hpp"

namespace meander::meander {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double SideSign(Side s) { return s == Side::kLeft ? 1.0 : -1.0; }

homing::HomingPrediction Predict(const Pose2& landmark, const Pose2& current) {
  homing::HomingPrediction p;
  p.home_angle = WrapAngle(std::atan2(landmark.y - current.y, landmark.x - current.x) - current.theta);
  p.compass = WrapAngle(landmark.theta - current.theta);
  return p;
}

}  // namespace

const char* PhaseName(PartPhase phase) {
  switch (phase) {
    case PartPhase::kStart: return "start";
    case PartPhase::kLane: return "lane";
    case PartPhase::kTurnToSwitch: return "turn";
    case PartPhase::kSwitch: return "switch";
    case PartPhase::kTurnToLane: return "turn";
    case PartPhase::kDone: return "done";
  }
  return "?";
}

const char* PartEndName(PartEnd end) {
  switch (end) {
    case PartEnd::kNone: return "running";
    case PartEnd::kMaxLanes: return "max_lanes";
    case PartEnd::kNoSpace: return "no_space";
    case PartEnd::kBlocked: return "blocked";
    case PartEnd::kCycleLimit: return "cycle_limit";
    case PartEnd::kCleaned: return "cleaned";
    case PartEnd::kPlanDone: return "plan_done";
  }
  return "?";
}

MeanderPart::MeanderPart(const MeanderPartOptions& options, const control::LaneControllerOptions& controller,
                         const RobotGeometry& geometry, const PartSpec& spec, control::RobotInterface& robot,
                         localization::ParticleFilter& filter, topomap::TopoMetricMap& map,
                         topomap::LandmarkSelector& landmarks, homing::HomingMethod& homing)
    : options_(options),
      controller_options_(controller),
      geometry_(geometry),
      spec_(spec),
      robot_(robot),
      filter_(filter),
      map_(map),
      landmarks_(landmarks),
      homing_(homing),
      steering_(controller),
      wall_bend_(options.wall_bend_limit, options.wall_bend_window) {}

bool MeanderPart::Step() {
  if (done()) return false;
  if (progress_.cycles >= options_.max_cycles) {
    Finish(PartEnd::kCycleLimit);
    return false;
  }
  // Phase changes take no time; loop until one cycle of motion happened (bounded: every change
  // without motion moves the state machine forward).
  for (int guard = 0; guard < 16 && !done(); ++guard) {
    bool moved = false;
    switch (progress_.phase) {
      case PartPhase::kStart: Begin(); break;
      case PartPhase::kLane: moved = DriveLane(); break;
      case PartPhase::kTurnToSwitch:
      case PartPhase::kTurnToLane: moved = Turn(); break;
      case PartPhase::kSwitch: moved = Switch(); break;
      case PartPhase::kDone: return false;
    }
    if (moved) break;
  }
  return !done();
}

control::Lane MeanderPart::PlannedLine(size_t i) const {
  const auto& [a, b] = spec_.planned_lanes[i];
  const Eigen::Vector2d d = b - a;
  return control::Lane{a, d.squaredNorm() > 1e-18 ? std::atan2(d.y(), d.x()) : spec_.lane_angle};
}

void MeanderPart::Begin() {
  const Pose2 est = filter_.Estimate();
  estimated_path_.push_back(est);
  if (planned()) {
    // The plan's line, not the estimate's: lanes lie where the plan put them next to the lanes
    // cleaned before, and the controller draws the body onto the line from where the transit left it.
    StartLane(PlannedLine(0));
    return;
  }
  control::Lane first{est.position(), spec_.lane_angle};
  side_ = spec_.next_side.value_or(Side::kLeft);
  if (spec_.guide == FirstLaneGuide::kWall) {
    // The followed wall (§3.4): parallel to the lane, at the perpendicular distance the side
    // beams see now. The robot knows only that it stands beside a wall, not where the wall is.
    const RangeScan scan = robot_.ReadRanges();
    double sum[2] = {0, 0};
    int count[2] = {0, 0};  // [0] left, [1] right
    for (const RangeReading& r : scan.readings) {
      const double b = WrapAngle(r.bearing);
      if (!r.hit || std::abs(std::sin(b)) < std::sin(DegToRad(45.0))) continue;
      const int k = b > 0 ? 0 : 1;
      sum[k] += r.range * std::abs(std::sin(b));
      ++count[k];
    }
    const double left = count[0] ? sum[0] / count[0] : kInf, right = count[1] ? sum[1] / count[1] : kInf;
    wall_side_ = spec_.wall_side.value_or(left < right ? Side::kLeft : Side::kRight);
    const double d = wall_side_ == Side::kLeft ? left : right;
    if (!spec_.next_side) side_ = wall_side_ == Side::kLeft ? Side::kRight : Side::kLeft;
    wall_.direction = first.direction();
    wall_.point = est.position() + SideSign(wall_side_) * (std::isfinite(d) ? d : 1e6) * first.left_normal();
    if (!std::isfinite(d)) spec_.guide = FirstLaneGuide::kMapNodes;  // no wall in sight: odometry only
    if (std::isfinite(d) && spec_.wall_clearance > 0.0) {
      // Hold the body wall_clearance from the wall the side beams see (whole-apartment runs: the
      // strip along the wall is cleaned only this close), shifting the lane by at most 0.15 m.
      const double shift = std::clamp(d - (geometry_.radius() + spec_.wall_clearance), -0.15, 0.15);
      first.start += SideSign(wall_side_) * shift * first.left_normal();
    }
  }
  StartLane(first);
}

std::optional<topomap::LaneKey> MeanderPart::PreviousLane() const {
  if (progress_.lane > 0) return topomap::LaneKey{spec_.part_id, progress_.lane - 1};
  if (spec_.guide == FirstLaneGuide::kMapNodes && spec_.border_lane) return spec_.border_lane;
  return std::nullopt;
}

void MeanderPart::StartLane(const control::Lane& line) {
  line_ = line;
  lanes_.push_back({{spec_.part_id, progress_.lane}, line, {}});
  progress_.phase = PartPhase::kLane;
  progress_.lane_nodes = 0;
  steering_.Reset();  // §4.2: the integrator restarts with each movement phase
  landmarks_.ResetAlternation();
  since_node_ = 0.0;
  since_range_ = 0;
  lane_travel_ = 0.0;
  wall_bend_.Reset();
  wall_unseen_ = 0.0;
  lane_limit_ = LaneLimit();
  CaptureNode(PreviousLane().has_value());
}

double MeanderPart::LaneLimit() const {
  if (planned()) {
    return line_.Along(spec_.planned_lanes[size_t(progress_.lane)].second);  // the planned end (the line starts at the lane's start)
  }
  double limit = spec_.max_lane_length > 0 ? spec_.max_lane_length : kInf;
  // §10.1: a lane must not run beyond the previous lane, so that landmark nodes stay near.
  if (const auto prev = PreviousLane()) {
    double extent = -kInf;
    for (int id : map_.LaneNodes(*prev)) extent = std::max(extent, line_.Along(map_.node(id).estimate.position()));
    if (std::isfinite(extent)) limit = std::min(limit, extent);
  }
  return limit;
}

double MeanderPart::KOdo() const {
  const bool wall_lane = progress_.lane == 0 && spec_.guide == FirstLaneGuide::kWall &&
                         progress_.phase == PartPhase::kLane;
  return wall_lane ? filter_.options().k_odo_first_lane : filter_.options().k_odo;
}

WheelOdometry MeanderPart::Move(const control::WheelCommand& command, double k_odo) {
  const WheelOdometry odo = robot_.Step(command);
  filter_.Predict(odo, k_odo);
  ++progress_.cycles;
  if (robot_.Bumped()) ++progress_.bumps;
  ProcessPending(false);
  estimated_path_.push_back(filter_.Estimate());
  return odo;
}

double MeanderPart::FrontClearance(const RangeScan& scan) const {
  return control::FrontClearance(scan, geometry_.radius(), 0.02);
}

RangeScan MeanderPart::WallSideBeams(const RangeScan& scan) const {
  return localization::WallSideBeams(scan, wall_side_ == Side::kLeft);  // §3.4
}

bool MeanderPart::SeesWall(const RangeScan& scan, const Pose2& est) const {
  for (const RangeReading& r : WallSideBeams(scan).readings) {
    if (!r.hit) continue;
    const double expected = localization::ExpectedRange(est, r.bearing, wall_, filter_.options().range_max);
    if (std::abs(r.range - expected) <= options_.wall_lost_gate) return true;
  }
  return false;
}

bool MeanderPart::AheadCleaned(const Pose2& est) const {
  if (!spec_.cleaned_share || planned()) return false;
  if (progress_.lane == 0 && line_.Along(est.position()) < spec_.first_lane_cleaned_skip) return false;
  const Eigen::Vector2d dir = line_.direction();
  const Eigen::Vector2d a = est.position() + 0.05 * dir;
  const double lookahead = options_.cleaned_lookahead;
  return spec_.cleaned_share(a, a + lookahead * dir, options_.cleaned_strip) >= options_.cleaned_stop_share;
}

bool MeanderPart::DriveLane() {
  const Pose2 est = filter_.Estimate();
  const double tolerance = 0.5 * options_.node_distance;
  if (AheadCleaned(est)) {
    // The floor ahead was cleaned before (by the robot's own account): the lane ends here, and
    // a lane that cannot even begin ends the part.
    if (progress_.lane_nodes < 2) {
      Finish(PartEnd::kCleaned);
      return false;
    }
    FinishLane();
    return false;
  }
  const RangeScan scan = robot_.ReadRanges();
  if (planned() && line_.Along(est.position()) >= lane_limit_) {
    FinishLane();  // the planned end
    return false;
  }
  if (FrontClearance(scan) < options_.front_stop || line_.Along(est.position()) > lane_limit_ + tolerance) {
    if (planned() && line_.Along(est.position()) < lane_limit_ - options_.planned_short_tolerance) ++progress_.short_lanes;
    FinishLane();
    return false;
  }
  const bool wall_lane = progress_.lane == 0 && spec_.guide == FirstLaneGuide::kWall;
  if (wall_lane && spec_.wall_lost_distance > 0.0) {
    if (SeesWall(scan, est)) wall_unseen_ = 0.0;
    if (wall_unseen_ > spec_.wall_lost_distance && progress_.lane_nodes >= 2) {
      // Past the wall's end: the rest of the lane would run on odometry alone.
      FinishLane();
      return false;
    }
  }
  const WheelOdometry odo = Move(steering_.FollowLane(line_, est, robot_.CycleTime()), KOdo());
  if (robot_.Bumped()) {
    if (planned() && line_.Along(filter_.Estimate().position()) < lane_limit_ - options_.planned_short_tolerance)
      ++progress_.short_lanes;
    FinishLane();
    return true;
  }
  const double travel = std::abs(0.5 * (odo.ds_left + odo.ds_right));
  since_node_ += travel;
  lane_travel_ += travel;
  wall_unseen_ += travel;
  if (options_.corrections && progress_.lane == 0 && spec_.guide == FirstLaneGuide::kWall &&
      ++since_range_ >= filter_.options().range_correction_interval) {
    since_range_ = 0;
    const double before = filter_.Estimate().theta;
    filter_.CorrectRange(WallSideBeams(robot_.ReadRanges()), wall_, filter_.step());
    if (wall_bend_.Add(lane_travel_, AngleDiff(filter_.Estimate().theta, before))) {
      // The wall bends: the straight lane along it ends here, before the corrections drag the
      // estimate (and with it the body) round the bend.
      FinishLane();
      return false;
    }
  }
  if (since_node_ >= options_.node_distance - 1e-9) {
    since_node_ -= options_.node_distance;
    CaptureNode(PreviousLane().has_value());
    const double along = line_.Along(filter_.Estimate().position());
    if (!planned() &&
        (progress_.lane_nodes >= options_.max_snapshots || along + options_.node_distance > lane_limit_ + tolerance))
      FinishLane();
  }
  return true;
}

void MeanderPart::CaptureNode(bool correct) {
  PendingCorrection p;
  p.capture = filter_.step();
  p.add_node = true;
  p.lane_index = lanes_.size() - 1;
  p.node.part_id = spec_.part_id;
  p.node.lane_id = progress_.lane;
  p.node.view = robot_.CaptureView();
  p.node.ranges = robot_.ReadRanges();
  p.node.stamp = p.node.view.stamp;
  if (spec_.before_node) spec_.before_node(p.node.ranges);
  const auto prev = PreviousLane();
  const Pose2 est = filter_.Estimate();
  if (correct && options_.corrections && prev) {
    for (const topomap::LandmarkChoice& c : landmarks_.OnLane(map_, *prev, est))
      AddHoming(p, c.node_id, p.node.view, est, c.cue);
  } else if (options_.corrections && !prev && progress_.lane == 0 && spec_.guide == FirstLaneGuide::kMapNodes &&
             spec_.nearby_landmark_radius > 0.0) {
    // No border lane (a first lane across lane ends, from a frontier or on free floor): home
    // against earlier parts' nodes around the robot, one per sector, so that the first lane is
    // not on odometry alone (§10.1: "referring to nearby landmark views").
    if (spec_.landmark_in_sight) {
      const auto usable = [&](const topomap::MapNode& n) {
        return n.part_id != spec_.part_id && spec_.landmark_in_sight(est.position(), n.estimate.position());
      };
      for (int id : map_.NodesAround(est.position(), spec_.nearby_landmark_radius, 4, usable))
        AddHoming(p, id, p.node.view, est, localization::HomingCue::kBoth);
    } else {
      for (int id : map_.NodesAround(est.position(), spec_.nearby_landmark_radius, 4))
        if (map_.node(id).part_id != spec_.part_id) AddHoming(p, id, p.node.view, est, localization::HomingCue::kBoth);
    }
  }
  if (options_.corrections && spec_.cross_landmark_radius > 0.0) {
    // Earlier parts' nodes around the robot that are not landmarks already (PartSpec). The
    // search finishes before AddHoming extends landmark_ids.
    const std::vector<int>& chosen = p.landmark_ids;
    const auto other = [&](const topomap::MapNode& n) {
      return n.part_id != spec_.part_id && std::find(chosen.begin(), chosen.end(), n.id) == chosen.end() &&
             (!spec_.landmark_in_sight || spec_.landmark_in_sight(est.position(), n.estimate.position()));
    };
    for (int id : map_.NodesAround(est.position(), spec_.cross_landmark_radius, spec_.cross_landmark_sectors, other))
      AddHoming(p, id, p.node.view, est, localization::HomingCue::kBoth);
  }
  ++progress_.lane_nodes;
  pending_.push_back(std::move(p));
  ProcessPending(false);
}

void MeanderPart::AddHoming(PendingCorrection& p, int node_id, const homing::View& view, const Pose2& est,
                            localization::HomingCue cue) {
  const topomap::MapNode& lm = map_.node(node_id);
  p.measurements.push_back(homing_.Home(lm.view, view, Predict(lm.estimate, est)));
  p.landmark_ids.push_back(node_id);
  p.cues.push_back(cue);
  ++progress_.homing_calls;
}

void MeanderPart::CompassCorrection() {
  if (!options_.corrections || lanes_.empty()) return;
  const topomap::LaneKey finished = lanes_.back().key;
  const auto choices = landmarks_.InTurn(map_, finished);
  if (choices.empty()) return;
  PendingCorrection p;
  p.capture = filter_.step();
  const homing::View view = robot_.CaptureView();
  const Pose2 est = filter_.Estimate();
  for (const topomap::LandmarkChoice& c : choices) AddHoming(p, c.node_id, view, est, c.cue);
  pending_.push_back(std::move(p));
  ProcessPending(false);
}

void MeanderPart::ProcessPending(bool flush) {
  const int delay = filter_.options().delay_steps;
  size_t applied = 0;
  for (PendingCorrection& p : pending_) {
    if (!flush && filter_.step() - p.capture < delay) break;  // in capture order: later ones wait too
    if (!p.measurements.empty()) {
      std::vector<localization::LandmarkMeasurement> ms;
      for (size_t i = 0; i < p.measurements.size(); ++i)
        ms.push_back({p.measurements[i], &map_.node(p.landmark_ids[i]).cloud, p.cues[i]});
      filter_.CorrectHoming(ms, p.capture);
    }
    if (p.add_node) {
      p.node.cloud = filter_.CloudAt(p.capture);
      p.node.estimate = p.node.cloud.Estimate();
      const int id = map_.AddNode(std::move(p.node));
      lanes_[p.lane_index].node_ids.push_back(id);
      ++progress_.nodes;
    }
    ++applied;
  }
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(applied));
}

void MeanderPart::FinishLane() {
  ++progress_.lanes_done;
  if (planned()) {
    if (size_t(progress_.lanes_done) >= spec_.planned_lanes.size()) {
      Finish(PartEnd::kPlanDone);
      return;
    }
    PlanSwitch();
    return;
  }
  if (progress_.lane_nodes < 2) {
    Finish(PartEnd::kNoSpace);  // the lane did not fit
    return;
  }
  if (progress_.lanes_done >= options_.max_lanes) {
    Finish(PartEnd::kMaxLanes);
    return;
  }
  // Toward the side of the part, which is fixed relative to lane 0: from the odd lanes (driven
  // the other way) this is a right turn when lane 0's was a left one.
  target_heading_ = WrapAngle(lanes_.front().line.angle + SideSign(side_) * kPi / 2);
  since_compass_ = 0.0;
  progress_.phase = PartPhase::kTurnToSwitch;
}

void MeanderPart::PlanSwitch() {
  // Straight from here to the next lane's start (the paper's perpendicular switch where the lanes'
  // ends line up, as in the yardstick run): turn toward it, drive, turn onto the lane.
  next_line_ = PlannedLine(size_t(progress_.lanes_done));
  const Eigen::Vector2d to = next_line_.start - filter_.Estimate().position();
  since_compass_ = 0.0;
  steering_.Reset();
  if (to.norm() < options_.planned_switch_min) {
    target_heading_ = next_line_.angle;
    progress_.phase = PartPhase::kTurnToLane;
    return;
  }
  target_heading_ = std::atan2(to.y(), to.x());
  progress_.phase = PartPhase::kTurnToSwitch;
}

bool MeanderPart::Turn() {
  const Pose2 est = filter_.Estimate();
  if (std::abs(AngleDiff(target_heading_, est.theta)) < options_.turn_tolerance) {
    if (progress_.phase == PartPhase::kTurnToSwitch) {
      AfterTurnToSwitch();
    } else {
      ++progress_.lane;
      StartLane(next_line_);
    }
    return false;
  }
  const WheelOdometry odo = Move(control::TurnOnSpot(target_heading_, est, controller_options_.turn_speed,
                                                     geometry_.half_axle, robot_.CycleTime()),
                                 KOdo());
  since_compass_ += 0.5 * (std::abs(odo.ds_left) + std::abs(odo.ds_right));
  if (since_compass_ >= options_.turn_correction_distance - 1e-9) {
    since_compass_ = 0.0;
    CompassCorrection();
  }
  return true;
}

void MeanderPart::AfterTurnToSwitch() {
  if (planned()) {
    // The next lane's start must be reachable without touching what the front beams see.
    const double need = (next_line_.start - filter_.Estimate().position()).norm();
    if (FrontClearance(robot_.ReadRanges()) < need) {
      Finish(PartEnd::kNoSpace);
      return;
    }
    steering_.Reset();
    progress_.phase = PartPhase::kSwitch;
    return;
  }
  // Facing the side of the next lane: it fits when the body, one lane distance further, still
  // keeps side_clearance from whatever the front beams see.
  const double free = FrontClearance(robot_.ReadRanges());
  double shift = options_.lane_distance;
  if (free < options_.lane_distance + options_.side_clearance) {
    if (progress_.lane == 0 && spec_.flip_side_when_blocked && !side_flipped_) {
      // The planner guessed the side of further lanes on a map that had not seen this obstacle
      // beside the first lane: step to the other side instead (once).
      side_flipped_ = true;
      side_ = side_ == Side::kLeft ? Side::kRight : Side::kLeft;
      target_heading_ = WrapAngle(lanes_.front().line.angle + SideSign(side_) * kPi / 2);
      progress_.phase = PartPhase::kTurnToSwitch;
      return;
    }
    // A last lane closer than the lane distance cleans the strip along the wall that a full step
    // cannot reach (whole-apartment runs; the paper's part ends here).
    shift = free - (spec_.wall_clearance > 0.0 ? spec_.wall_clearance : options_.side_clearance);
    if (!spec_.partial_last_lane || partial_done_ || shift < options_.min_partial_shift) {
      Finish(PartEnd::kNoSpace);
      return;
    }
    partial_done_ = true;
  }
  // Every lane is a parallel of lane 0 (not of the previous lane as driven), so that the ideal
  // geometry does not drift from lane to lane; only the belief can.
  const int next = progress_.lane + 1;
  offset_ += shift;
  next_line_ = lanes_.front().line.Parallel(SideSign(side_) * offset_, next % 2 == 1, filter_.Estimate().position());
  steering_.Reset();
  progress_.phase = PartPhase::kSwitch;
}

bool MeanderPart::Switch() {
  const Pose2 est = filter_.Estimate();
  const Eigen::Vector2d dir(std::cos(target_heading_), std::sin(target_heading_));
  if (dir.dot(next_line_.start - est.position()) <= 0.0) {
    target_heading_ = next_line_.angle;
    since_compass_ = 0.0;
    progress_.phase = PartPhase::kTurnToLane;
    return false;
  }
  const WheelOdometry odo = Move(steering_.FollowHeading(target_heading_, est, robot_.CycleTime()), KOdo());
  if (robot_.Bumped()) {
    Finish(PartEnd::kBlocked);
    return true;
  }
  since_compass_ += 0.5 * (std::abs(odo.ds_left) + std::abs(odo.ds_right));
  if (since_compass_ >= options_.turn_correction_distance - 1e-9) {
    since_compass_ = 0.0;
    CompassCorrection();
  }
  return true;
}

void MeanderPart::Finish(PartEnd why) {
  ProcessPending(true);
  end_ = why;
  progress_.phase = PartPhase::kDone;
}

}  // namespace meander::meander
