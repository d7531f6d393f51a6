#include "meander/planner/apartment_cleaner.hpp"
#include "meander/planner/boustrophedon_cells.hpp"
#include "meander/planner/cell_tour.hpp"
#include "meander/planner/grid_ways.hpp"
#include "meander/occupancy/distance_transform.hpp"
#include "meander/planner/wall_islands.hpp"
#include "meander/planner/exploration_goal.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <limits>

#include "meander/core/angles.hpp"
#include "meander/occupancy/sight_line.hpp"
#include "meander/planner/axis_wall_tracker.hpp"
#include "meander/planner/backing_out.hpp"
#include "meander/planner/edge_band.hpp"
#include "meander/planner/uncleaned_slivers.hpp"
#include "meander/planner/footprint_checker.hpp"
#include "meander/planner/loop_correction.hpp"
#include "meander/planner/map_likelihood_field.hpp"
#include "meander/planner/part_ranking.hpp"
#include "meander/planner/transit_cost_map.hpp"
#include "meander/planner/wedge_escape.hpp"
#include "meander/planner/repeat_share_field.hpp"

namespace meander::planner {
namespace {

// Whether every point lies within radius of the points' mean.
bool WithinRadiusOfMean(const std::deque<Eigen::Vector2d>& points, double radius) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) mean += p;
  mean /= double(points.size());
  return std::all_of(points.begin(), points.end(), [&](const Eigen::Vector2d& p) { return (p - mean).norm() <= radius; });
}

homing::HomingPrediction Predict(const Pose2& landmark, const Pose2& current) {
  homing::HomingPrediction p;
  p.home_angle = WrapAngle(std::atan2(landmark.y - current.y, landmark.x - current.x) - current.theta);
  p.compass = WrapAngle(landmark.theta - current.theta);
  return p;
}

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

const char* ToString(CleanerMode m) {
  switch (m) {
    case CleanerMode::kPart: return "part";
    case CleanerMode::kTransit: return "transit";
    case CleanerMode::kEdge: return "edge";
    case CleanerMode::kSweep: return "sweep";
    case CleanerMode::kReturn: return "return";
    case CleanerMode::kDone: return "done";
  }
  return "?";
}

const char* ToString(PlanDeviation d) {
  switch (d) {
    case PlanDeviation::kNone: return "none";
    case PlanDeviation::kTransitFailed: return "transit_failed";
    case PlanDeviation::kPartCut: return "part_cut";
    case PlanDeviation::kShortLanes: return "short_lanes";
  }
  return "?";
}

const char* ToString(TransitPurpose p) {
  switch (p) {
    case TransitPurpose::kNone: return "none";
    case TransitPurpose::kToPart: return "to_part";
    case TransitPurpose::kToSweep: return "to_sweep";
    case TransitPurpose::kExploration: return "exploration";
    case TransitPurpose::kBackup: return "backup";
    case TransitPurpose::kToEdgePass: return "to_edge_pass";
    case TransitPurpose::kRetreat: return "retreat";
  }
  return "?";
}

ApartmentCleaner::ApartmentCleaner(const ApartmentCleanerConfig& config, control::RobotInterface& robot,
                                   localization::ParticleFilter& filter, topomap::TopoMetricMap& map,
                                   topomap::LandmarkSelector& landmarks, homing::HomingMethod& homing,
                                   uint64_t seed)
    : config_(config), robot_(robot), filter_(filter), map_(map), landmarks_(landmarks), homing_(homing),
      rng_(Rng::ForPurpose(seed, "planner")), occupancy_(config.occupancy),
      homing_validity_(config.relocalization.window),
      search_spacing_now_(config.relocalization.search_spacing) {
  config_.part.max_snapshots = config.cleaner.lane_snapshots;
  config_.part.max_lanes = config.cleaner.part_lanes;
  config_.part.front_stop = config.cleaner.front_stop;
  config_.part.wall_bend_limit = config.cleaner.wall_bend_limit;
  config_.part.lane_distance = config.cleaner.lane_distance;
  time_limit_ = config.cleaner.max_sim_time;
  if (config.cleaner.calibrate_wheels) filter_.EnableWheelCalibration(config.wheel_calibration);
  // Sweeps and the way back are followed closely (they hug walls, lead between chair legs).
  close_follower_ = config.follower;
  close_follower_.lookahead = config.cleaner.sweep_lookahead;
  config_.candidates.lane_distance = config_.part.lane_distance;
  dock_ = filter_.Estimate();
  occupancy::GridGeometry g;
  const double e = config.cleaner.belief_extent, res = config.cleaner.belief_resolution;
  g.resolution = res;
  g.origin_x = std::floor((dock_.x - e) / res) * res;
  g.origin_y = std::floor((dock_.y - e) / res) * res;
  g.width = g.height = int(std::ceil(2 * e / res));
  cleaned_ = std::make_unique<occupancy::PortCoverage>(g, config.cleaner.port_width);
  occupancy::GridGeometry fine = g;
  fine.resolution = config.cleaner.fine_cleaned_resolution;
  fine.width = fine.height = int(std::ceil(2 * e / fine.resolution));
  fine_cleaned_ = std::make_unique<occupancy::PortCoverage>(fine, config.cleaner.port_width);
}

ApartmentCleaner::~ApartmentCleaner() = default;

bool ApartmentCleaner::OutOfTime() const { return robot_.Now() >= time_limit_; }

void ApartmentCleaner::NoteEstimate() {
  const Pose2 est = filter_.Estimate();
  estimated_path_.push_back(est);
  cleaned_->AddPose(est);
  fine_cleaned_->AddPose(est);
  if (estimated_path_.size() == 1 || est.DistanceTo(last_mark_) >= config_.cleaner.scan_spacing) {
    // The body was here and felt no bump: its disk is free space (at the estimate).
    occupancy_.MarkTraversed(est.position(), config_.robot.radius());
    if (pass_log_)
      pass_log_->drawings.push_back({PassDrawing::Kind::kTraversed, estimated_path_.size() - 1, est, {}});
    last_mark_ = est;
  }
}

void ApartmentCleaner::AbsorbNewNodes() {
  // §10.1: the obstacle map holds the range readings relative to each map node.
  for (; absorbed_nodes_ < map_.size(); ++absorbed_nodes_) {
    const topomap::MapNode& n = map_.node(absorbed_nodes_);
    if (n.part_id == kWallTrailPart) continue;  // the wall loop inserted its scans on the way
    occupancy_.InsertScan(n.estimate, n.ranges);
  }
}

void ApartmentCleaner::Cycle(const std::function<void(const CleanerStatus&)>& on_cycle) {
  if (robot_.Bumped() && config_.cleaner.contacts_in_candidates) {
    // Where the bumper fired (the rim ahead: parts and transits drive forward, and a leg hit
    // off-centre is somewhere within +-25 degrees of it): remembered for the candidates only.
    const Pose2 est = filter_.Estimate();
    const double r = config_.robot.radius() + 0.5 * config_.cleaner.belief_resolution;
    for (double db : {0.0, DegToRad(25.0), -DegToRad(25.0)}) {
      contacts_.push_back(est.position() + r * Eigen::Vector2d(std::cos(est.theta + db), std::sin(est.theta + db)));
      if (pass_log_) pass_log_->contact_path_index.push_back(estimated_path_.size());  // NoteEstimate's pose below
    }
  }
  NoteEstimate();
  AbsorbNewNodes();
  status_.time = robot_.Now();
  status_.belief_cleaned_m2 = cleaned_->CleanedArea();
  if (on_cycle) on_cycle(status_);
}

occupancy::ProjectionOptions ApartmentCleaner::BeliefProjection() const {
  occupancy::ProjectionOptions po;
  po.resolution = config_.cleaner.belief_resolution;
  po.z_min = 0.0;
  po.z_max = config_.robot.height;
  return po;
}

occupancy::OccupancyGrid2D ApartmentCleaner::BeliefGrid() const {
  occupancy::OccupancyGrid2D grid = occupancy::FillUnknownPinholes(occupancy_.Project(BeliefProjection()));
  // The dock is free by definition (the robot started there); later scans at drifted estimates
  // must not wall it in, or the robot could never plan its way home.
  const auto& g = grid.geometry;
  const double rad = config_.robot.radius() + g.resolution;
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c)
      if ((g.CellCenter(c, r) - dock_.position()).norm() <= rad) grid.cells[g.Index(c, r)] = occupancy::CellState::kFree;
  return grid;
}

std::vector<PlannerPart> ApartmentCleaner::PlannerParts() const {
  std::vector<PlannerPart> parts;
  for (const topomap::LaneKey& key : map_.Lanes()) {
    if (parts.empty() || parts.back().part_id != key.part_id) parts.push_back({key.part_id, {}});
    PlannerLane lane;
    lane.lane_id = key.lane_id;
    for (int id : map_.LaneNodes(key)) lane.nodes.push_back({id, map_.node(id).estimate.position()});
    parts.back().lanes.push_back(std::move(lane));
  }
  return parts;
}

bool ApartmentCleaner::Dropped(const PartCandidate& c, bool from_here) const {
  // A start the robot could not reach from here is not tried again from here, and after
  // max_drops failures (from anywhere) not at all; a part that ran and cleaned nothing counts
  // as max_drops at once (issue 5: "an unreachable candidate is dropped, not retried forever").
  const Eigen::Vector2d here = filter_.Estimate().position();
  int strikes = 0;
  for (const DroppedStart& d : dropped_) {
    if (d.start.DistanceTo(c.start) >= config_.cleaner.drop_radius || std::abs(AngleDiff(d.start.theta, c.start.theta)) >= 0.3)
      continue;
    if (from_here && (d.from - here).norm() < config_.cleaner.retry_distance) return true;
    strikes += d.strikes;
  }
  // Transits that bumped near this start count too: among a table's and chairs' legs the beams do
  // not see, every start around the table would otherwise be tried max_drops times on its own.
  for (const Eigen::Vector2d& b : bumped_transits_) strikes += (b - c.start.position()).norm() < config_.cleaner.bump_strike_radius;
  return strikes >= config_.cleaner.max_drops;
}

void ApartmentCleaner::Drop(const Pose2& start, int strikes) {
  dropped_.push_back({start, filter_.Estimate().position(), strikes});
}

bool ApartmentCleaner::RunPart(const meander::PartSpec& spec, const std::function<void(const CleanerStatus&)>& on_cycle,
                               PartRecord record, int max_lanes) {
  SetMode(CleanerMode::kPart);
  status_.part = spec.part_id;
  const double before = cleaned_->CleanedArea();
  meander::MeanderPartOptions part_options = config_.part;
  if (max_lanes > 0) part_options.max_lanes = std::min(part_options.max_lanes, max_lanes);
  meander::PartSpec with_hook = spec;
  if (config_.cleaner.corrections && config_.cleaner.map_correction && config_.cleaner.map_correction_parts)
    with_hook.before_node = [this](const RangeScan& scan) {
      since_map_correction_ += config_.part.node_distance;
      CorrectAgainstMap(scan);
    };
  meander::MeanderPart part(part_options, config_.controller, config_.robot, with_hook, robot_, filter_, map_,
                            landmarks_, homing_);
  while (part.Step()) {
    Cycle(on_cycle);
    if (OutOfTime()) break;
  }
  Cycle(on_cycle);
  record.part_id = spec.part_id;
  record.end = meander::PartEndName(part.end_reason());
  record.why = part.end_reason();
  record.short_lanes = part.progress().short_lanes;
  bumped_ = part.end_reason() == meander::PartEnd::kBlocked || part.progress().bumps > 0;
  if (part.end_reason() == meander::PartEnd::kBlocked) MarkContact(0.0);
  record.lanes = int(part.lanes().size());
  record.nodes = part.progress().nodes;
  record.belief_gain_m2 = cleaned_->CleanedArea() - before;
  parts_.push_back(record);
  ++status_.parts_done;
  return record.belief_gain_m2 >= config_.cleaner.min_part_gain;
}

bool ApartmentCleaner::Follow(const std::vector<Eigen::Vector2d>& path, std::optional<double> heading,
                              const std::function<void(const CleanerStatus&)>& on_cycle,
                              const PathFollowerOptions* options, bool is_transit, bool hug_edges) {
  PathFollower follower(options ? *options : config_.follower, path, heading, config_.robot.half_axle);
  double since_scan = 0.0, since_correction = 0.0;
  // A generous cycle limit: the path at speed, three times over, plus turns.
  const int limit = int(3.0 * PathLength(path) / (config_.follower.speed * robot_.CycleTime())) + 2000;
  int recoveries = 0, hold = 0;  // bumps against a hugged wall gone on from; cycles the shift is held
  double held_shift = 0.0;
  for (int cycle = 0; !follower.done(); ++cycle) {
    if (OutOfTime() || cycle > limit) return false;
    if (hug_edges) {
      // Only while tracking: a shift carried through a turn on the spot would point elsewhere.
      if (!follower.tracking()) {
        follower.SetLateralShift(0.0);
      } else if (hold > 0) {
        --hold;
        follower.SetLateralShift(held_shift);
      } else {
        follower.SetLateralShift(EdgeShift(robot_.ReadRanges(), follower.lateral_shift(), follower.lateral_offset()));
      }
    }
    const WheelOdometry odo = robot_.Step(follower.Step(filter_.Estimate()));
    filter_.Predict(odo, filter_.options().k_odo);
    const double moved = 0.5 * (std::abs(odo.ds_left) + std::abs(odo.ds_right));
    if (is_transit) transit_length_ += std::abs(0.5 * (odo.ds_left + odo.ds_right));
    if (robot_.Bumped()) {
      ++transit_bumps_;
      bumped_ = true;
      MarkContact(odo.ds_left + odo.ds_right >= 0.0 ? 0.0 : kPi);
      occupancy_.InsertScan(filter_.Estimate(), robot_.ReadRanges());
      Cycle(on_cycle);
      const double shift = follower.lateral_shift();
      if (hug_edges && follower.tracking() && std::abs(shift) > 0.005 && recoveries < config_.cleaner.hug_recoveries) {
        // The body touched the wall it was pulled toward (beam noise, a skirting the beams
        // miss): step back and go on a few centimetres further off, instead of giving up the sweep.
        ++recoveries;
        BackOff(on_cycle);
        held_shift = shift - std::copysign(std::min(std::abs(shift), 0.03), shift);
        hold = 30;
        continue;
      }
      return false;
    }
    UpdateOnTheWay(moved, &since_scan, &since_correction);
    Cycle(on_cycle);
  }
  return true;
}

void ApartmentCleaner::UpdateOnTheWay(double moved, double* since_scan, double* since_correction) {
  way_travelled_ += moved;
  *since_scan += moved;
  *since_correction += moved;
  since_field_ += moved;
  since_map_correction_ += moved;
  if (*since_scan >= config_.cleaner.scan_spacing) {
    *since_scan = 0.0;
    const RangeScan scan = robot_.ReadRanges();
    // Against the map as it was before this scan: a scan matched against itself says nothing.
    if (config_.cleaner.corrections && config_.cleaner.map_correction &&
        (config_.cleaner.edge_map_correction || status_.mode != CleanerMode::kEdge))
      CorrectAgainstMap(scan);
    if (config_.cleaner.edge_map_updates || status_.mode != CleanerMode::kEdge) {
      occupancy_.InsertScan(filter_.Estimate(), scan);
      if (pass_log_)
        pass_log_->drawings.push_back({PassDrawing::Kind::kScan, estimated_path_.size(), filter_.Estimate(), scan});
    }
  }
  if (config_.cleaner.corrections && *since_correction >= config_.cleaner.transit_correction_distance) {
    *since_correction = 0.0;
    const Pose2 est = filter_.Estimate();
    const std::vector<int> ids =
        config_.cleaner.landmark_sight_lines
            ? LandmarksInSight(est.position(), config_.cleaner.sight_landmark_radius,
                               config_.cleaner.transit_landmark_sectors)
            : map_.NodesAround(est.position(), config_.cleaner.transit_landmark_radius,
                               config_.cleaner.transit_landmark_sectors);
    if (!ids.empty()) {
      const homing::View view = robot_.CaptureView();
      std::vector<localization::LandmarkMeasurement> ms;
      for (int id : ids) {
        const topomap::MapNode& lm = map_.node(id);
        const homing::HomingPrediction predicted = Predict(lm.estimate, est);
        ms.push_back({homing_.Home(lm.view, view, predicted), &lm.cloud, localization::HomingCue::kBoth});
        homing_validity_.Add(way_travelled_, ms.back().measurement.valid);
        if (ms.back().measurement.valid) {
          // How far the compass disagrees with the estimate: small while the estimate and the
          // map agree, large when the robot has lost its place in its own map. Clipped at 0.5 rad
          // and with a long memory (about 100 landmarks, 2.5 m): min-warping's outliers (16 %
          // beyond 0.3 rad along walls) and a stretch of poor views are not a lost estimate.
          const double d = std::abs(AngleDiff(ms.back().measurement.compass, predicted.compass));
          compass_disagreement_ += 0.01 * (std::min(d, 0.5) - compass_disagreement_);
        }
      }
      if (config_.cleaner.edge_homing || status_.mode != CleanerMode::kEdge) filter_.CorrectHoming(ms, filter_.step());
    }
    MaybeRelocalize();
  }
}

bool ApartmentCleaner::LandmarkInSight(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  if (!sight_grid_ || way_travelled_ - sight_grid_travel_ >= 1.0 || size_t(map_.size()) >= sight_grid_nodes_ + 10) {
    sight_grid_ = std::make_unique<occupancy::OccupancyGrid2D>(occupancy_.Project(BeliefProjection()));
    sight_grid_travel_ = way_travelled_;
    sight_grid_nodes_ = size_t(map_.size());
  }
  return occupancy::SightLineClear(*sight_grid_, from, to);
}

std::vector<int> ApartmentCleaner::LandmarksInSight(const Eigen::Vector2d& position, double radius, int sectors) {
  return map_.NodesAround(position, radius, sectors,
                          [&](const topomap::MapNode& n) { return LandmarkInSight(position, n.estimate.position()); });
}

void ApartmentCleaner::MaybeRelocalize() {
  const RelocalizationOptions& o = config_.relocalization;
  // Without a match ratio (the noise model) a search could not tell one place from another.
  if (!o.enabled || !homing_.HasMatchRatio()) return;
  const std::optional<double> share = homing_validity_.ValidShare(way_travelled_, o.min_attempts);
  if (share && *share >= o.lost_valid_share) search_spacing_now_ = o.search_spacing;  // homing works again
  if (way_travelled_ - last_search_at_ < search_spacing_now_) return;
  if (!share || *share >= o.lost_valid_share) return;
  last_search_at_ = way_travelled_;
  const homing::View view = robot_.CaptureView();
  const std::vector<int> nodes = ShortlistBySignature(map_, view, SpacedNodes(map_, o.node_spacing), o.shortlist);
  const std::vector<PlaceMatch> matches = MatchPlaces(map_, homing_, view, nodes);
  RelocalizationRecord rec;
  rec.time_s = robot_.Now();
  rec.valid_share = *share;
  rec.decision = DecideRelocalization(map_, matches, filter_.Estimate(), o);
  relocalization_records_.push_back(rec);
  // Nothing distinct anywhere: the views here match nothing (under a table, say), whether or not
  // the estimate is right; searching again every few metres would find nothing again.
  search_spacing_now_ = rec.decision.best_ratio > o.max_ratio ? std::min(2.0 * search_spacing_now_, o.max_spacing)
                                                              : o.search_spacing;
  if (!rec.decision.pose) return;
  filter_.SetCloud(CloudAround(*rec.decision.pose, filter_.cloud().size(), o, rng_));
  homing_validity_.Clear();
}

void ApartmentCleaner::CorrectAgainstMap(const RangeScan& scan) {
  if (since_map_correction_ < config_.cleaner.map_correction_spacing) return;
  since_map_correction_ = 0.0;
  if (field_ == nullptr || since_field_ >= config_.cleaner.map_field_refresh || field_parts_ != parts_.size()) {
    field_ = std::make_shared<const localization::LikelihoodField>(MapLikelihoodField(occupancy_.Project(BeliefProjection())));
    since_field_ = 0.0;
    field_parts_ = parts_.size();
  }
  filter_.CorrectMapRange(scan, field_, filter_.step());
}

void ApartmentCleaner::EdgePass(
    const PlanTo& plan_to,
    const std::function<void(const CleanerStatus&)>& on_cycle, bool reverse) {
  if (OutOfTime()) return;
  std::string& end = reverse ? edge_pass_.reverse_end : edge_pass_.end;
  // To the dock, facing the way it faced at the start: beside the wall part 0 followed. The
  // pass the other way round turns about there: the same wall, now on the other side.
  SetTransit(TransitPurpose::kToEdgePass);
  if (bumped_) BackOff(on_cycle);
  if (DriveToDock(plan_to, on_cycle) != "arrived") {
    end = "no_way_to_dock";
    return;
  }
  if (reverse) TurnOnSpotTo(WrapAngle(dock_.theta + kPi), 0.03, 400, true, on_cycle);
  // The wall is on the side the beams see it nearer.
  const RangeScan scan = robot_.ReadRanges();
  double left = std::numeric_limits<double>::infinity(), right = left;
  for (const RangeReading& r : scan.readings) {
    if (!r.hit) continue;
    if (std::abs(AngleDiff(r.bearing, kPi / 2)) < 0.05) left = r.range;
    if (std::abs(AngleDiff(r.bearing, -kPi / 2)) < 0.05) right = r.range;
  }
  if (!std::isfinite(std::min(left, right))) {
    end = "no_wall";
    return;
  }
  const WallSide side = left <= right ? WallSide::kLeft : WallSide::kRight;

  SetMode(CleanerMode::kEdge);
  const Eigen::Vector2d start = filter_.Estimate().position();
  if (!reverse) edge_trail_.assign(1, start);
  // The first pass's trail where the way back meets it: not near the dock, where both begin.
  std::vector<Eigen::Vector2d> meet;
  if (reverse)
    for (const Eigen::Vector2d& p : edge_trail_)
      if ((p - start).norm() > config_.cleaner.edge_loop_departure) meet.push_back(p);
  std::vector<Eigen::Vector2d> reverse_trail(1, start);
  const WallLoopResult loop = FollowWallLoop(side, config_.cleaner.edge_loop_departure,
                                             config_.cleaner.edge_pass_length, meet,
                                             reverse ? &reverse_trail : &edge_trail_, on_cycle,
                                             !reverse && config_.cleaner.edge_loop_closure);
  if (!reverse) edge_pass_.loop_closure = loop.loop_closure;
  const std::vector<Eigen::Vector2d>& trail = reverse ? reverse_trail : edge_trail_;
  wall_trails_.insert(wall_trails_.end(), trail.begin(), trail.end());
  (reverse ? edge_pass_.reverse_length_m : edge_pass_.length_m) = loop.travelled;
  (reverse ? edge_pass_.reverse_bumps : edge_pass_.bumps) = loop.bumps;
  (reverse ? edge_pass_.reverse_wedges : edge_pass_.wedges) = loop.wedges;
  end = loop.end;
}

ApartmentCleaner::WallLoopResult ApartmentCleaner::FollowWallLoop(
    WallSide side, double departure, double max_length, const std::vector<Eigen::Vector2d>& meet,
    std::vector<Eigen::Vector2d>* trail, const std::function<void(const CleanerStatus&)>& on_cycle,
    bool close_by_views) {
  WallFollower follower(config_.wall_follower, config_.robot.radius(), config_.robot.half_axle, robot_.CycleTime(), side);
  const Eigen::Vector2d start = filter_.Estimate().position();
  double travelled = 0.0, since_scan = 0.0, since_correction = 0.0;
  bool departed = false, bumped = false;
  double closed_at = -1.0;  // [m] travelled when the loop closed
  int bumps = 0, wedges = 0;
  bool stuck = false, lost = false, met_trail = false;
  compass_disagreement_ = 0.0;
  std::deque<double> recent_bumps;  // travelled [m] at each bump
  std::deque<Eigen::Vector2d> bump_places;  // the estimate at the last edge_cage_bumps bumps
  AxisWallOptions axis_options;
  axis_options.heading_tolerance = config_.cleaner.edge_axes_tolerance;
  AxisWallTracker axis_walls(axis_options, dock_.theta, side);
  int since_axis_correction = 0;
  std::optional<StartStretchMatcher> matcher;
  WallLoopResult r;
  if (close_by_views) {
    matcher.emplace(config_.loop_closure);
    BeginPassLog();
  }
  const size_t trail_begin = trail ? trail->size() : 0;
  const int loop_lane = wall_loops_++;
  double since_node = config_.part.node_distance;  // a node where the loop begins
  pass_nodes_.clear();
  while (!OutOfTime() && travelled < max_length && bumps <= config_.cleaner.edge_pass_bumps) {
    const RangeScan scan = robot_.ReadRanges();
    const WheelOdometry odo = robot_.Step(follower.Step(scan, bumped));
    filter_.Predict(odo, config_.cleaner.edge_k_odo >= 0.0 ? config_.cleaner.edge_k_odo : filter_.options().k_odo);
    if (config_.cleaner.edge_wall_axes && config_.cleaner.corrections &&
        ++since_axis_correction >= filter_.options().range_correction_interval) {
      since_axis_correction = 0;
      if (const auto line = axis_walls.Update(filter_.Estimate(), scan, travelled))
        filter_.CorrectRange(axis_walls.WallSideBeams(scan), *line, filter_.step());
    }
    bumped = robot_.Bumped();
    if (bumped) {
      ++bumps;
      ++transit_bumps_;
      recent_bumps.push_back(travelled);
      // Wedged (between a wall and a chair leg, say: bump after bump within a few centimetres):
      // back out the way it came and go round, or, at the last wedge, end the pass here.
      while (!recent_bumps.empty() && recent_bumps.front() < travelled - config_.cleaner.edge_stuck_distance)
        recent_bumps.pop_front();
      bump_places.push_back(filter_.Estimate().position());
      if (int(bump_places.size()) > config_.cleaner.edge_cage_bumps) bump_places.pop_front();
      const bool caged = config_.cleaner.edge_cage_bumps > 0 && int(bump_places.size()) == config_.cleaner.edge_cage_bumps &&
                         WithinRadiusOfMean(bump_places, config_.cleaner.edge_cage_radius);
      if (int(recent_bumps.size()) >= config_.cleaner.edge_stuck_bumps || caged) {
        if (++wedges >= config_.cleaner.edge_wedges) {
          stuck = true;
          break;
        }
        recent_bumps.clear();
        bump_places.clear();
        SetTransit(TransitPurpose::kRetreat);
        if (caged) {
          // The way it came leads through a gap between legs it cannot aim at from here.
          Escape(on_cycle);
        } else {
          const RetracePath back = Retrace(config_.cleaner.edge_wedge_retreat);
          if (back.points.size() >= 2) FollowRetrace(back, on_cycle, &close_follower_);
        }
        SetMode(CleanerMode::kEdge);
        follower.Bypass(config_.cleaner.edge_bypass_offset, config_.cleaner.edge_bypass_length);
        bumped = robot_.Bumped();
        continue;
      }
    }
    const double moved = 0.5 * (std::abs(odo.ds_left) + std::abs(odo.ds_right));
    travelled += std::abs(0.5 * (odo.ds_left + odo.ds_right));
    UpdateOnTheWay(moved, &since_scan, &since_correction);
    since_node += std::abs(0.5 * (odo.ds_left + odo.ds_right));
    if (config_.cleaner.edge_nodes && since_node >= config_.part.node_distance - 1e-9) {
      since_node = 0.0;
      topomap::MapNode node;
      node.part_id = kWallTrailPart;
      node.lane_id = loop_lane;
      node.view = robot_.CaptureView();
      node.ranges = scan;
      node.stamp = node.view.stamp;
      node.cloud = filter_.cloud();
      node.estimate = node.cloud.Estimate();
      pass_nodes_.push_back({map_.AddNode(std::move(node)), estimated_path_.size()});
    }
    Cycle(on_cycle);
    const double from_start = (filter_.Estimate().position() - start).norm();
    departed = departed || from_start > departure;
    // Round the loop: back near the start, then on past it by edge_loop_overlap (the stretch
    // just before the start, a corner usually, is cleaned too).
    if (departed && from_start < config_.cleaner.edge_loop_radius && closed_at < 0.0) closed_at = travelled;
    if (matcher && matcher->WantsView(travelled, filter_.Estimate())) {
      const homing::View view = robot_.CaptureView();
      const Pose2 before = filter_.Estimate();
      if (view.image)
        if (const std::optional<StretchMatch> m =
                matcher->Add(*view.image, before, travelled, estimated_path_.size() - 1)) {
          CloseLoopAt(*m, trail, trail_begin);
          const Pose2 after = filter_.Estimate();
          r.loop_closure.matched = true;
          r.loop_closure.match_travel_m = m->travelled;
          r.loop_closure.correction_m = before.DistanceTo(after);
          r.loop_closure.correction_rad = std::abs(AngleDiff(after.theta, before.theta));
          // Back at the start, truly: on by edge_loop_overlap from the match.
          closed_at = travelled;
        }
    }
    // The estimate back at the start while the views have not seen it yet: the estimate may be
    // ahead of the body by as much as the drift's reach, so the pass goes on that much further.
    const double wait = matcher && !matcher->matched() && matcher->references() >= 2
                            ? std::min(matcher->Reach(closed_at), matcher->max_wait())
                            : 0.0;
    if (closed_at >= 0.0 && travelled > closed_at + config_.cleaner.edge_loop_overlap + wait) break;
    const Eigen::Vector2d here = filter_.Estimate().position();
    if (trail && (trail->empty() || (here - trail->back()).norm() >= 0.1)) trail->push_back(here);
    if (departed && std::any_of(meet.begin(), meet.end(), [&](const Eigen::Vector2d& p) {
          return (p - here).norm() < config_.cleaner.edge_loop_radius;
        })) {
      met_trail = true;  // the walls from here on were followed the other way round
      break;
    }
    if (travelled > 2.0 && compass_disagreement_ > config_.cleaner.edge_lost_disagreement) {
      lost = true;  // a pass with a lost estimate would never see its start again
      break;
    }
  }
  bumped_ = bumped;
  pass_log_.reset();
  if (matcher) {
    r.loop_closure.references = matcher->references();
    r.loop_closure.best_share = matcher->best_share();
  }
  r.travelled = travelled;
  r.bumps = bumps;
  r.wedges = wedges;
  r.end = closed_at >= 0.0                                  ? "loop_closed"
          : met_trail                                       ? "met_trail"
          : lost                                            ? "lost"
          : stuck                                           ? "wedged"
          : bumps > config_.cleaner.edge_pass_bumps         ? "bumps"
          : travelled >= max_length                         ? "length"
                                                            : "time";
  if (stuck || bumps > config_.cleaner.edge_pass_bumps) {
    const RetracePath back = Retrace(1.0);
    SetTransit(TransitPurpose::kRetreat);
    if (back.points.size() >= 2) FollowRetrace(back, on_cycle, &close_follower_);
  }
  return r;
}

void ApartmentCleaner::IslandPasses(const PlanTo& plan_to, const std::function<void(const CleanerStatus&)>& on_cycle) {
  WallIslandOptions io;
  io.min_rim = config_.cleaner.island_min_rim;
  std::vector<Eigen::Vector2d> tried;  // centroids of the islands tried (each once)
  edge_pass_.islands = 0;
  for (int k = 0; k < config_.cleaner.island_passes && !OutOfTime(); ++k) {
    const occupancy::OccupancyGrid2D grid = BeliefGrid();
    const FootprintChecker checker(grid, config_.robot.radius());
    const Pose2 est = filter_.Estimate();
    const TransitCostMap costs(checker, est.position(), config_.transit.margin, config_.transit.end_search_radius);
    // The cheapest approach, over every island not tried yet, where the body fits.
    const WallIsland* best_island = nullptr;
    Pose2 best;
    double best_cost = std::numeric_limits<double>::infinity();
    const std::vector<WallIsland> islands = UnfollowedWallIslands(grid, wall_trails_, io);
    for (const WallIsland& island : islands) {
      if (std::any_of(tried.begin(), tried.end(),
                      [&](const Eigen::Vector2d& c) { return (c - island.centroid).norm() < 0.5; }))
        continue;
      for (const Pose2& a : island.approaches) {
        // Out from the rim (the heading turned clockwise) until the body fits: the belief's rim
        // is ragged by a cell or two.
        const Eigen::Vector2d out(std::sin(a.theta), -std::cos(a.theta));
        for (double d = 0.0; d <= 0.15 + 1e-9; d += 0.03) {
          const Eigen::Vector2d q = a.position() + d * out;
          if (!checker.IsValid(q, 0.0)) continue;
          const double cost = costs.CostTo(q);
          if (cost < best_cost) {
            best_cost = cost;
            best = Pose2(q.x(), q.y(), a.theta);
            best_island = &island;
          }
          break;
        }
      }
    }
    if (!best_island) break;
    tried.push_back(best_island->centroid);
    // Off whatever the last loop ended against, only when there is an island to drive to: the
    // step after the island passes backs off itself.
    if (bumped_) BackOff(on_cycle);
    SetTransit(TransitPurpose::kToEdgePass);
    const TransitResult path = plan_to(checker, filter_.Estimate().position(), best.position());
    if (!path.ok() || !Follow(path.path, best.theta, on_cycle)) continue;
    // Round the island, its rim on the left. The body's centre runs round the rim 0.17 m off it,
    // about the rim plus 2 pi 0.17 m; a loop whose start the estimate does not find again (with
    // min-warping, mostly) ends a fifth of the rim and the overlap later.
    SetMode(CleanerMode::kEdge);
    std::vector<Eigen::Vector2d> trail(1, filter_.Estimate().position());
    const double rim = best_island->rim_m;
    const double loop_length = 1.2 * rim + 2.0 * kPi * config_.robot.radius() + config_.cleaner.edge_loop_overlap;
    const WallLoopResult loop =
        FollowWallLoop(WallSide::kLeft, std::min(config_.cleaner.edge_loop_departure, 0.3 * rim),
                       std::min(config_.cleaner.edge_pass_length, loop_length), {}, &trail, on_cycle);
    wall_trails_.insert(wall_trails_.end(), trail.begin(), trail.end());
    ++edge_pass_.islands;
    edge_pass_.island_length_m += loop.travelled;
    edge_pass_.island_bumps += loop.bumps;
    edge_pass_.island_closed += loop.end == "loop_closed";
  }
}

double ApartmentCleaner::EdgeShift(const RangeScan& scan, double shift, double offset) const {
  // A wall beside the body, parallel to the heading: the ±90° beam reads d, the ±60° beam about
  // d / sin 60°. Then the body should be edge_clearance from it: offset + (d - radius - clearance)
  // toward that side. The nearer of two such walls wins; without one the shift fades out.
  const double target = config_.robot.radius() + config_.cleaner.edge_clearance;
  const double reach = config_.cleaner.edge_reach;
  double best = std::numeric_limits<double>::infinity(), desired = 0.0;
  for (const double side : {1.0, -1.0}) {
    const RangeReading* beside = nullptr;
    const RangeReading* ahead = nullptr;
    for (const RangeReading& r : scan.readings) {
      if (std::abs(AngleDiff(r.bearing, side * kPi / 2)) < 0.05) beside = &r;
      if (std::abs(AngleDiff(r.bearing, side * kPi / 3)) < 0.05) ahead = &r;
    }
    if (!beside || !ahead || !beside->hit || !ahead->hit) continue;
    const double d = beside->range;
    if (d - target > reach + std::abs(shift) || std::abs(ahead->range * std::sin(kPi / 3) - d) > 0.04) continue;
    if (d < best) {
      best = d;
      desired = std::clamp(offset + side * (d - target), -reach, reach);
    }
  }
  if (!std::isfinite(best)) return 0.9 * shift;
  return 0.7 * shift + 0.3 * desired;
}

void ApartmentCleaner::MarkContact(double bearing) {
  if (!config_.cleaner.mark_contacts) return;
  // The contact lies on the body's rim, ahead in the direction of motion; which side is unknown,
  // so the front and +-25 degrees are marked (a leg hit off-centre still ends up in the map).
  const Pose2 est = filter_.Estimate();
  const double r = config_.robot.radius() + 0.5 * config_.occupancy.resolution;
  for (double db : {0.0, DegToRad(25.0), -DegToRad(25.0)}) {
    const double a = est.theta + bearing + db;
    const Eigen::Vector2d point = est.position() + r * Eigen::Vector2d(std::cos(a), std::sin(a));
    occupancy_.MarkContact(point);
    if (pass_log_)
      pass_log_->drawings.push_back({PassDrawing::Kind::kContact, estimated_path_.size(), Pose2(point.x(), point.y(), 0.0), {}});
  }
}

void ApartmentCleaner::BeginPassLog() {
  pass_log_ = std::make_unique<PassLog>();
  pass_log_->path_begin = estimated_path_.size();
  pass_log_->contacts_begin = contacts_.size();
  pass_log_->occupancy_before = occupancy_.Clone();
  pass_log_->cleaned_before = std::make_unique<occupancy::PortCoverage>(*cleaned_);
  pass_log_->fine_cleaned_before = std::make_unique<occupancy::PortCoverage>(*fine_cleaned_);
}

void ApartmentCleaner::CloseLoopAt(const StretchMatch& match, std::vector<Eigen::Vector2d>* trail, size_t trail_begin) {
  PassLog& log = *pass_log_;
  if (match.record < log.path_begin || estimated_path_.size() <= log.path_begin) return;
  const std::vector<Pose2> drawn(estimated_path_.begin() + std::ptrdiff_t(log.path_begin), estimated_path_.end());
  const std::vector<Pose2> corrected =
      SpreadLoopCorrection(drawn, match.record - log.path_begin, match.pose, config_.robot.half_axle);
  // The rigid move of each pose, for what was drawn with it.
  std::vector<Pose2> move(drawn.size());
  for (size_t i = 0; i < drawn.size(); ++i) move[i] = corrected[i] * drawn[i].inverse();
  const auto move_of = [&](size_t path_index) -> const Pose2& {
    return move[std::min(path_index < log.path_begin ? 0 : path_index - log.path_begin, move.size() - 1)];
  };
  // The maps as they were at the pass's start, and the pass drawn again in its order.
  occupancy_ = log.occupancy_before.Clone();
  cleaned_ = std::make_unique<occupancy::PortCoverage>(*log.cleaned_before);
  fine_cleaned_ = std::make_unique<occupancy::PortCoverage>(*log.fine_cleaned_before);
  for (size_t i = 0; i < drawn.size(); ++i) {
    estimated_path_[log.path_begin + i] = corrected[i];
    cleaned_->AddPose(corrected[i]);
    fine_cleaned_->AddPose(corrected[i]);
  }
  for (const PassDrawing& d : log.drawings) {
    const Pose2& m = move_of(d.path_index);
    switch (d.kind) {
      case PassDrawing::Kind::kScan: occupancy_.InsertScan(m * d.pose, d.scan); break;
      case PassDrawing::Kind::kTraversed: occupancy_.MarkTraversed(m.Transform(d.pose.position()), config_.robot.radius()); break;
      case PassDrawing::Kind::kContact: occupancy_.MarkContact(m.Transform(d.pose.position())); break;
    }
  }
  for (size_t k = log.contacts_begin; k < contacts_.size(); ++k)
    contacts_[k] = move_of(log.contact_path_index[k - log.contacts_begin]).Transform(contacts_[k]);
  // The pass's own map nodes move with the poses they were stored at, clouds and all.
  for (const auto& [id, path_index] : pass_nodes_) {
    if (path_index < log.path_begin) continue;
    const Pose2& m = move_of(path_index);
    topomap::MapNode& n = map_.mutable_node(id);
    for (localization::Particle& p : n.cloud.mutable_particles()) {
      const Pose2 q = m * p.pose();
      p.x = q.x;
      p.y = q.y;
      p.theta = q.theta;
    }
    n.estimate = n.cloud.Estimate();
  }
  if (trail) {
    trail->resize(std::min(trail->size(), trail_begin));
    for (const Pose2& p : corrected)
      if (trail->empty() || (p.position() - trail->back()).norm() >= 0.1) trail->push_back(p.position());
  }
  last_mark_ = move.back() * last_mark_;
  // The cloud moved with the last pose, and drawn in to the match's precision.
  const Pose2 now = move.back() * filter_.Estimate();
  RelocalizationOptions spread = config_.relocalization;
  spread.position_spread = config_.loop_closure.position_spread;
  spread.heading_spread = config_.loop_closure.heading_spread;
  filter_.SetCloud(CloudAround(now, filter_.cloud().size(), spread, rng_));
  field_ = nullptr;
  sight_grid_.reset();
  // Logged on: a later match cannot come (the matcher matches once), but the drawings go on
  // being logged until the pass ends, harmlessly.
}

occupancy::OccupancyGrid2D ApartmentCleaner::WithContacts(occupancy::OccupancyGrid2D grid, size_t first) const {
  for (size_t k = first; k < contacts_.size(); ++k) {
    int c = 0, r = 0;
    grid.geometry.CellOf(contacts_[k].x(), contacts_[k].y(), &c, &r);
    if (grid.geometry.Contains(c, r)) grid.cells[grid.geometry.Index(c, r)] = occupancy::CellState::kOccupied;
  }
  return grid;
}

std::vector<Eigen::Vector2d> ApartmentCleaner::TrailBack(double length) const {
  std::vector<Eigen::Vector2d> back = TrailHome();
  double len = 0.0;
  size_t n = 1;
  for (; n < back.size() && len < length; ++n) len += (back[n] - back[n - 1]).norm();
  back.resize(std::min(n, back.size()));
  return back;
}

RetracePath ApartmentCleaner::Retrace(double length) const {
  return RetraceTrail(estimated_path_, retrace_spans_, length);
}

bool ApartmentCleaner::FollowRetrace(const RetracePath& back, const std::function<void(const CleanerStatus&)>& on_cycle,
                                     const PathFollowerOptions* options) {
  const size_t first = estimated_path_.size();
  const bool done = Follow(back.points, std::nullopt, on_cycle, options);
  retrace_spans_.push_back({first, estimated_path_.size(), back.to});
  return done;
}

std::optional<Eigen::Vector2d> ApartmentCleaner::ExplorationGoal(const occupancy::OccupancyGrid2D& grid,
                                                                  const FootprintChecker& checker,
                                                                  const TransitCostMap& costs,
                                                                  const Eigen::Vector2d& from) const {
  ExplorationGoalOptions o;
  o.reach = config_.cleaner.exploration_reach;
  o.min_opening = config_.cleaner.exploration_opening;
  o.min_unknown_width = config_.cleaner.exploration_min_unknown;
  return ChooseExplorationGoal(
      grid, from, explored_, [&](const Eigen::Vector2d& p) { return checker.IsValid(p, config_.transit.margin); },
      [&](const Eigen::Vector2d& p) { return costs.CostTo(p); }, o);
}

std::vector<Eigen::Vector2d> ApartmentCleaner::TrailHome() const {
  // The estimated path backwards, a point every 0.1 m, loops cut short: from each point jump to
  // the earliest (nearest the dock) point of the path within 0.15 m of it.
  std::vector<Eigen::Vector2d> pts;
  for (const Pose2& p : estimated_path_)
    if (pts.empty() || (p.position() - pts.back()).norm() >= 0.1) pts.push_back(p.position());
  std::vector<Eigen::Vector2d> out;
  if (pts.empty()) return out;
  out.push_back(filter_.Estimate().position());
  for (int i = int(pts.size()) - 1; i > 0;) {
    int j = i - 1;
    for (int k = 0; k < i - 1; ++k)
      if ((pts[size_t(k)] - pts[size_t(i)]).norm() < 0.15) {
        j = k;
        break;
      }
    out.push_back(pts[size_t(j)]);
    i = j;
  }
  out.push_back(dock_.position());
  return out;
}

void ApartmentCleaner::Escape(const std::function<void(const CleanerStatus&)>& on_cycle) {
  WedgeEscapeOptions o;
  o.tries = config_.cleaner.escape_tries;
  o.run = config_.cleaner.escape_run;
  o.recentre_every = config_.cleaner.escape_recentre;
  o.speed = config_.follower.speed;
  o.turn_speed = config_.follower.turn_speed;
  const auto cycle = [&](const WheelOdometry& odo, bool driving) {
    if (driving) transit_length_ += std::abs(0.5 * (odo.ds_left + odo.ds_right));
    Cycle(on_cycle);
  };
  bumped_ = !EscapeWedge(o, robot_, filter_, config_.robot.half_axle, cycle, [this] { return OutOfTime(); });
}

void ApartmentCleaner::TurnOnSpotTo(double heading, double tolerance, int max_cycles, bool stop_at_time_limit,
                                    const std::function<void(const CleanerStatus&)>& on_cycle) {
  for (int i = 0; i < max_cycles && !(stop_at_time_limit && OutOfTime()) &&
                  std::abs(AngleDiff(heading, filter_.Estimate().theta)) > tolerance;
       ++i) {
    const WheelOdometry odo = robot_.Step(control::TurnOnSpot(heading, filter_.Estimate(), config_.follower.turn_speed,
                                                              config_.robot.half_axle, robot_.CycleTime()));
    filter_.Predict(odo, filter_.options().k_odo);
    Cycle(on_cycle);
  }
}

void ApartmentCleaner::BackOff(const std::function<void(const CleanerStatus&)>& on_cycle) {
  const double v = config_.follower.speed;
  const int n = int(std::ceil(config_.cleaner.backoff / (v * robot_.CycleTime())));
  for (int i = 0; i < n; ++i) {
    const WheelOdometry odo = robot_.Step({-v, -v});
    filter_.Predict(odo, filter_.options().k_odo);
    transit_length_ += std::abs(0.5 * (odo.ds_left + odo.ds_right));
    Cycle(on_cycle);
    if (robot_.Bumped()) break;
  }
  bumped_ = false;
}

void ApartmentCleaner::Run(const std::function<void(const CleanerStatus&)>& on_cycle) {
  Cycle(on_cycle);
  const TransitPlanner transit(config_.transit);
  TransitPlannerOptions tight = config_.transit;
  tight.margin = std::min(tight.margin, config_.cleaner.tight_margin);
  const TransitPlanner tight_transit(tight);
  // A path with the full margin if there is one, else with the tight margin.
  // With transit.repeat_weight, paths are weighed by the floor they would sweep a second time by
  // the robot's belief of what it cleaned.
  auto plan_to = [&](const FootprintChecker& c, const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
    std::vector<float> share;
    if (config_.transit.repeat_weight > 0.0)
      share = OncePassedShare(c.geometry(), *cleaned_, config_.cleaner.port_width, config_.transit.repeat_uncleaned);
    const std::vector<float>* repeat_share = share.empty() ? nullptr : &share;
    TransitResult p = transit.Plan(c, from, to, uint32_t(rng_.NextU64()), {}, repeat_share);
    if (!p.ok()) p = tight_transit.Plan(c, from, to, uint32_t(rng_.NextU64()), {}, repeat_share);
    return p;
  };
  const bool split_rounds = config_.cleaner.edge_pass && config_.cleaner.parts_after_edge_pass &&
                            config_.cleaner.first_round_min_gain > config_.objective.min_gain;
  const double first_band = config_.cleaner.edge_pass ? std::max(config_.cleaner.edge_defer_band,
                                                                  config_.cleaner.first_round_defer_band)
                                                     : 0.0;
  // Islands are what the pass did not go round: without a pass (no way to the dock) every wall is.
  auto island_passes = [&] {
    if (config_.cleaner.island_passes > 0 && edge_pass_.end != "no_way_to_dock" && !OutOfTime())
      IslandPasses(plan_to, on_cycle);
  };
  auto edge_passes = [&] {
    EdgePass(plan_to, on_cycle);
    if (config_.cleaner.edge_reverse && (edge_pass_.end == "wedged" || edge_pass_.end == "bumps") && !OutOfTime())
      EdgePass(plan_to, on_cycle, true);
    island_passes();
  };
  // The parts from parts_[first] on ran after the edge pass.
  auto note_parts_after_pass = [&](size_t first) {
    edge_pass_.parts_after = int(parts_.size() - first);
    for (size_t i = first; i < parts_.size(); ++i) edge_pass_.parts_after_gain_m2 += parts_[i].belief_gain_m2;
  };
  const bool pass_first = config_.cleaner.edge_pass && config_.cleaner.edge_pass_first;
  const std::vector<MissionStage> mission = PlanMission(config_.cleaner);
  // The parts counted as after the pass (pass first): those of the cell tour and the parts stage.
  const MissionStage parts_counted_after =
      std::find(mission.begin(), mission.end(), MissionStage::kParts) != mission.end() ? MissionStage::kParts
                                                                                        : MissionStage::kCellTour;
  size_t parts_before_round = parts_.size();
  stage_records_.clear();
  for (const MissionStage stage : mission) {
    StageRecord record;
    record.stage = stage;
    record.start_s = robot_.Now();
    const size_t path_begin = estimated_path_.size(), parts_begin = parts_.size();
    const double cleaned_begin = cleaned_->CleanedArea();
    bool ran = true;
    switch (stage) {
      case MissionStage::kDockPart: {
        // Part 0 from the dock along its wall (§4.1, §3.4).
        meander::PartSpec first;
        first.part_id = 0;
        first.lane_angle = dock_.theta;
        first.guide = meander::FirstLaneGuide::kWall;
        first.partial_last_lane = true;
        first.wall_clearance = config_.cleaner.wall_clearance;
        first.wall_lost_distance = config_.cleaner.wall_lost_distance;
        RunPart(first, on_cycle, PartRecord{}, config_.cleaner.first_part_lanes);
        parts_before_round = parts_.size();
        break;
      }
      case MissionStage::kEdgePass:
        edge_passes();
        parts_before_round = parts_.size();
        break;
      case MissionStage::kCellTour:
        ran = !OutOfTime();
        if (ran) CleanCells(plan_to, on_cycle);
        break;
      case MissionStage::kParts:
        CleanParts(transit, tight_transit, plan_to, on_cycle,
                   split_rounds && !pass_first ? config_.cleaner.first_round_min_gain : config_.objective.min_gain,
                   pass_first ? config_.cleaner.edge_defer_band : first_band);
        break;
      case MissionStage::kEdgePassAfterParts: edge_passes(); break;
      case MissionStage::kPartsAfterEdgePass: {
        ran = !OutOfTime();
        if (!ran) break;
        // The edge pass has scanned the floor along every wall it followed, rooms and corners the
        // parts never reached among them: parts again on what the belief knows now (measured:
        // family apartment, min-warping, 10 seeds: coverage +0.0 ... +0.6 points, none lower). The
        // exploration budget starts afresh; starts dropped for good stay dropped.
        explored_.clear();
        explorations_ = 0;
        stuck_ = 0;
        fresh_starts_ = 0;
        const size_t parts_before = parts_.size();
        CleanParts(transit, tight_transit, plan_to, on_cycle, config_.objective.min_gain, config_.cleaner.edge_defer_band);
        note_parts_after_pass(parts_before);
        break;
      }
      case MissionStage::kSweeps: SweepUp(plan_to, on_cycle); break;
      case MissionStage::kEdgePassRetry:
        // The sweeps have taken the body elsewhere (a way to the dock that bumped into the same
        // chair twenty times may open from there): the pass again, and the sweeps after it.
        ran = edge_pass_.end == "no_way_to_dock" && !OutOfTime();
        if (!ran) break;
        EdgePass(plan_to, on_cycle);
        island_passes();
        if (config_.cleaner.sweeps && edge_pass_.end != "no_way_to_dock") SweepUp(plan_to, on_cycle);
        break;
      case MissionStage::kHome:
        // Home to the dock (§10.1: "the robot can then use the map to return to its starting point").
        SetMode(CleanerMode::kReturn);
        // The way home may take longer than what is left of max_sim_time.
        time_limit_ = std::max(time_limit_, robot_.Now()) + config_.cleaner.return_time;
        return_end_ = DriveToDock(plan_to, on_cycle);
        if (config_.cleaner.dock_homing) HomeToDockView(on_cycle);
        break;
    }
    if (pass_first && stage == parts_counted_after) note_parts_after_pass(parts_before_round);  // every part but part 0
    record.outcome = !ran ? StageOutcome::kSkipped : OutOfTime() ? StageOutcome::kOutOfTime : StageOutcome::kCompleted;
    record.end_s = robot_.Now();
    for (size_t i = path_begin + 1; i < estimated_path_.size(); ++i)
      record.path_m += (estimated_path_[i].position() - estimated_path_[i - 1].position()).norm();
    record.parts = int(parts_.size() - parts_begin);
    record.cleaned_m2 = cleaned_->CleanedArea() - cleaned_begin;
    stage_records_.push_back(record);
  }
  SetMode(CleanerMode::kDone);
  Cycle(on_cycle);
}

void ApartmentCleaner::CleanParts(const TransitPlanner& transit, const TransitPlanner& tight_transit,
                                  const PlanTo& plan_to, const std::function<void(const CleanerStatus&)>& on_cycle,
                                  double min_gain, double defer_band) {
  const PartCandidateGenerator generator(config_.candidates);
  AreaVsTransitOptions objective_options = config_.objective;
  objective_options.min_gain = min_gain;
  int& next_id = next_part_id_;
  while (next_id < config_.cleaner.max_parts && !OutOfTime()) {
    if (bumped_) BackOff(on_cycle);
    const auto t0 = std::chrono::steady_clock::now();
    DecisionRecord decision;
    const GainTrust trust(outcomes_, config_.gain_trust);
    const AreaVsTransitObjective objective(objective_options, trust);
    const occupancy::OccupancyGrid2D grid = BeliefGrid();
    const FootprintChecker checker(grid, config_.robot.radius());
    // The candidates see the bumper contacts as obstacles (lanes are not proposed through a leg
    // the beams missed again and again); transit paths do not, for a contact marked at a drifted
    // estimate would close a passage that is really open.
    const occupancy::OccupancyGrid2D cand_grid = WithContacts(grid, 0);
    const FootprintChecker cand_checker(cand_grid, config_.robot.radius());
    PlanningView view;
    view.belief = &cand_grid;
    view.checker = &cand_checker;
    view.cleaned = cleaned_.get();
    view.parts = PlannerParts();
    view.cleaned_stop.lookahead = config_.part.cleaned_lookahead;
    view.cleaned_stop.strip = config_.part.cleaned_strip;
    view.cleaned_stop.share = config_.part.cleaned_stop_share;
    view.cleaned_stop.min_lane = 2 * config_.part.node_distance;
    std::vector<uint8_t> deferred;
    if (config_.cleaner.edge_pass && defer_band > 0.0) {
      deferred = EdgePassBand(grid, defer_band);
      view.deferred = &deferred;
    }
    if (config_.cleaner.min_uncleaned_width > 0.0) {
      const std::vector<uint8_t> slivers = UncleanedSlivers(grid, *cleaned_, config_.cleaner.min_uncleaned_width);
      if (deferred.empty()) deferred.assign(slivers.size(), 0);
      for (size_t i = 0; i < slivers.size(); ++i) deferred[i] |= slivers[i];
      view.deferred = &deferred;
    }
    std::vector<PartCandidate> cands = generator.Generate(view);
    // The starts of candidates worth a part that are not dropped for good (tried from here or
    // not): while one is left that backing out could bring within reach, the robot backs out.
    std::vector<Eigen::Vector2d> worthwhile_starts;
    auto note_worthwhile = [&](const std::vector<PartCandidate>& cs) {
      for (const PartCandidate& c : cs)
        if (objective.Worthwhile(c) && !Dropped(c, false)) worthwhile_starts.push_back(c.start.position());
    };
    note_worthwhile(cands);
    std::erase_if(cands, [this](const PartCandidate& c) { return Dropped(c); });
    decision.candidates = int(cands.size());

    const Pose2 est = filter_.Estimate();
    const std::vector<PartCandidate> border_cands = std::move(cands);
    // Finish the room first: the candidates starting in the robot's room go first, each group in
    // the objective's order (choose() takes the first it can plan a way to).
    std::optional<RoomMap> rooms;
    if (config_.cleaner.room_first) rooms = SegmentRooms(grid, config_.rooms);
    auto room_first = [&](std::vector<RankedCandidate>& r) {
      if (rooms) PutRobotsRoomFirst(r, *rooms, est.position());
    };
    std::vector<RankedCandidate> ranked;
    const RankedCandidate* chosen = nullptr;
    TransitResult plan;
    std::optional<TransitCostMap> costs;
    // The full margin first; when nothing can be reached with it (the robot stands where a lane
    // left it, in a tight corner of known-free floor), the tight one.
    for (const TransitPlanner* tp : {&transit, &tight_transit}) {
      costs.emplace(checker, est.position(), tp->options().margin, config_.transit.end_search_radius);
      auto choose = [&] {
        int attempts = 0;
        for (const RankedCandidate& r : ranked) {
          // A failed OMPL query spends its whole iteration budget: a bounded number per margin
          // keeps a decision in a walled-in belief from taking seconds.
          if (++attempts > config_.cleaner.max_plan_attempts) return;
          const auto q0 = std::chrono::steady_clock::now();
          plan = tp->Plan(checker, est.position(), r.candidate.start.position(), uint32_t(rng_.NextU64()));
          decision.ompl_seconds += Seconds(q0);
          if (plan.ok()) {
            chosen = &r;
            return;
          }
          ++decision.plans_failed;
          Drop(r.candidate.start, 1);  // unreachable from here
        }
      };
      std::vector<PartCandidate> all = border_cands;
      if (config_.cleaner.free_floor_always) {
        std::vector<PartCandidate> ff = generator.GenerateFreeFloor(view);
        note_worthwhile(ff);
        std::erase_if(ff, [this](const PartCandidate& c) { return Dropped(c); });
        decision.candidates += int(ff.size());
        all.insert(all.end(), ff.begin(), ff.end());
      }
      ranked = RankCandidates(all, *costs, objective);
      room_first(ranked);
      decision.ranked += int(ranked.size());
      choose();
      if (!chosen && config_.cleaner.free_floor_fallback && !config_.cleaner.free_floor_always) {
        // No border candidate is worth a part (a tiny part beside furniture, say), but reachable
        // known-free floor may remain: do not give up while it does (issue 5).
        std::vector<PartCandidate> ff = generator.GenerateFreeFloor(view);
        note_worthwhile(ff);
        std::erase_if(ff, [this](const PartCandidate& c) { return Dropped(c); });
        decision.candidates += int(ff.size());
        ranked = RankCandidates(ff, *costs, objective);
        room_first(ranked);
        decision.ranked += int(ranked.size());
        choose();
      }
      if (chosen) break;
    }
    decision.chosen = chosen != nullptr;

    decision.wall_seconds = Seconds(t0);
    decisions_.push_back(decision);
    if (observer_) {
      DecisionSnapshot snap;
      snap.index = int(decisions_.size()) - 1;
      snap.time = robot_.Now();
      snap.estimate = est;
      snap.belief = &grid;
      snap.cleaned = cleaned_.get();
      snap.ranked = &ranked;
      snap.chosen = chosen;
      snap.path = chosen ? &plan.path : nullptr;
      observer_(snap);
    }
    if (!chosen && explorations_ < config_.cleaner.max_explorations) {
      // Nothing worth a part in what the robot knows; 8 beams of 1 m see little beyond where the
      // body has been, so drive to the nearest reachable edge of the known-free floor (scanning
      // on the way) and decide again there.
      if (const auto goal = ExplorationGoal(grid, checker, *costs, est.position())) {
        ++explorations_;
        explored_.push_back(*goal);
        SetTransit(TransitPurpose::kExploration);
        const TransitResult p = plan_to(checker, est.position(), *goal);
        if (p.ok()) {
          Follow(p.path, std::nullopt, on_cycle);
        } else if (config_.cleaner.trail_home) {
          // Walled in by its own belief: back along the trail the body drove, a metre or so.
          const std::vector<Eigen::Vector2d> back = TrailBack(1.0);
          if (back.size() >= 2) Follow(back, std::nullopt, on_cycle);
        }
        continue;
      }
    }
    // Backing out only helps when something worth a part is left that could not be reached from
    // here, and when the belief does not cut it off from wherever backing out leads (measured:
    // family apartment, perfect localisation, seed 3: 104 m of backups, each with every
    // worthwhile start unreachable in the cost map and the dock reachable); otherwise the
    // backups (up to 63 m) would only sweep cleaned floor again.
    if (!chosen && BackingOutCanHelp(worthwhile_starts, *costs, dock_.position()) &&
        stuck_ < config_.cleaner.max_stuck_backups && config_.cleaner.trail_home) {
      // Nothing reachable from here (a lane or a bump left the body in a corner of its own
      // belief, among the legs of a chair, say): back out the way it came, 1 m, then 2 (the
      // exact way, loops and all: a trail with loops cut may cut through the legs), then along
      // the trail toward the dock, 4, 8, ... m, and decide again from there.
      const double backup = std::ldexp(1.0, stuck_);
      ++stuck_;
      const bool retrace = stuck_ <= 2;
      const RetracePath back = retrace ? Retrace(backup) : RetracePath{TrailBack(backup), 0};
      if (back.points.size() >= 2) {
        SetTransit(TransitPurpose::kBackup);
        if (retrace)
          FollowRetrace(back, on_cycle, &close_follower_);
        else
          Follow(back.points, std::nullopt, on_cycle);
        continue;
      }
    }
    if (!chosen && fresh_starts_ < config_.cleaner.fresh_starts) {
      // Everything here failed: every candidate dropped after bumps, every exploration goal
      // used, the backups along the trail driven (measured: apartment_a's living room, table and
      // four chairs, transit after transit bumping legs the beams miss, the door 1.5 m away and
      // known free, the run over at 20 %). The backups have brought the body elsewhere, so the
      // failures are forgotten once and everything is tried again from here.
      ++fresh_starts_;
      dropped_.clear();
      bumped_transits_.clear();
      explored_.clear();
      explorations_ = 0;
      stuck_ = 0;
      continue;
    }
    if (!chosen) break;

    GoAndRunPart(chosen->candidate, plan, plan_to, trust.For(chosen->candidate.border), on_cycle);
  }
}

void ApartmentCleaner::CleanCells(const PlanTo& plan_to, const std::function<void(const CleanerStatus&)>& on_cycle) {
  CoveragePlannerOptions plan_options = config_.coverage_plan;
  plan_options.rooms = config_.rooms;
  const double lane_distance = config_.cleaner.lane_distance;
  for (int replan = 0; replan <= config_.cleaner.cell_replans && !OutOfTime(); ++replan) {
    if (bumped_) BackOff(on_cycle);
    // Plan the whole floor still to clean on the belief as it is now.
    const auto t0 = std::chrono::steady_clock::now();
    // The bumper's contacts are obstacles to the plan, as to the candidates: a lane that bumped
    // into what the beams do not see is not planned through it again.
    const occupancy::OccupancyGrid2D grid = WithContacts(BeliefGrid(), 0);
    CoveragePlanInput input;
    input.belief = &grid;
    input.cleaned = cleaned_.get();
    for (int i = 0; i < map_.size(); ++i) input.nodes.push_back(map_.node(i).estimate.position());
    input.start = filter_.Estimate().position();
    input.end = dock_.position();
    if (edge_pass_.end == "loop_closed") input.wall_trail = edge_trail_;
    input.fallback_direction = dock_.theta;
    input.clearance = config_.robot.radius() + config_.candidates.lane_margin + config_.cleaner.cell_clearance_cells * grid.geometry.resolution;
    input.way_clearance = config_.robot.radius() + 0.5 * grid.geometry.resolution;
    input.lane_distance = lane_distance;
    input.port_width = config_.cleaner.port_width;
    input.edge_strip = config_.cleaner.cell_edge_strip;
    input.min_lane_length = config_.cleaner.cell_min_lane;
    CoveragePlan plan = PlanCoverage(input, plan_options);
    PlanRecord record;
    record.time = robot_.Now();
    record.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    record.rooms = int(plan.rooms.size());
    record.cells = int(plan.tour.size());
    record.unreachable_cells = plan.unreachable_cells;
    for (const PlannedRoom& r : plan.rooms) record.open_m2 += r.open_m2;
    for (const PlannedStep& st : plan.tour) record.unadjoined_steps += !st.adjoins_map;
    record.tour_length_m = plan.tour_length_m;
    record.lane_length_m = plan.lane_length_m;
    plan_records_.push_back(record);
    PlanRecord& done = plan_records_.back();
    if (plan.empty()) break;

    for (const PlannedStep& step : plan.tour) {
      if (OutOfTime() || next_part_id_ >= config_.cleaner.max_parts) break;
      if (bumped_) BackOff(on_cycle);
      std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> lanes = StepLanes(plan, step);
      const occupancy::OccupancyGrid2D now = BeliefGrid();
      const FootprintChecker checker(now, config_.robot.radius());
      // The first lane starts where the body is known to fit (a transit ends there), up to a lane
      // distance into the lane; a first lane with no such start is left to the leftovers.
      while (!lanes.empty()) {
        auto& [a, b] = lanes.front();
        const double len = (b - a).norm();
        const Eigen::Vector2d dir = len > 1e-9 ? Eigen::Vector2d((b - a) / len) : Eigen::Vector2d(1, 0);
        double skip = 0.0;
        while (skip <= lane_distance && skip < len && !checker.IsValidExact(a + skip * dir, config_.candidates.lane_margin))
          skip += grid.geometry.resolution;
        if (skip <= lane_distance && len - skip >= 0.5 * lane_distance) {
          a += skip * dir;
          break;
        }
        lanes.erase(lanes.begin());
      }
      if (lanes.empty()) {
        ++done.steps_skipped;
        continue;
      }
      const Eigen::Vector2d a0 = lanes.front().first, b0 = lanes.front().second;
      // A start the body did not get to before is not tried again (the cell may be entered at
      // another corner in a later plan).
      const bool failed_before = std::any_of(failed_cell_starts_.begin(), failed_cell_starts_.end(),
                                             [&](const Eigen::Vector2d& f) { return (f - a0).norm() < lane_distance; });
      if (failed_before) {
        ++done.steps_skipped;
        continue;
      }
      const double len0 = (b0 - a0).norm();
      const Eigen::Vector2d u = len0 > 1e-9 ? Eigen::Vector2d((b0 - a0) / len0) : Eigen::Vector2d(1, 0);
      // Cleaned by then (a transit or a part before ran over it)? Then not worth a part.
      double lane_sum = 0.0, uncleaned = 0.0;
      for (const auto& [a, b] : lanes) {
        const double len = (b - a).norm();
        lane_sum += len;
        uncleaned += len * (1.0 - cleaned_->CleanedShare(a, b, config_.cleaner.port_width));
      }
      if (uncleaned < 0.3 * lane_sum) {
        ++done.steps_skipped;
        continue;
      }
      PartCandidate cand;
      cand.border = BorderKind::kFreeFloor;
      cand.start = Pose2(a0.x(), a0.y(), std::atan2(u.y(), u.x()));
      cand.first_lane_length = (b0 - a0).norm();
      const Eigen::Vector2d left(-u.y(), u.x());
      const Eigen::Vector2d across = lanes.size() > 1 ? Eigen::Vector2d(lanes[1].first - a0) : left;
      cand.side = across.dot(left) >= 0.0 ? +1 : -1;
      const Eigen::Vector2d away = double(cand.side) * left;
      // Its previous lane (§10.1): the map nodes beside the first lane, away from the cell.
      std::vector<std::pair<double, int>> border;
      for (const PlannerPart& part : PlannerParts()) {
        for (const PlannerLane& l : part.lanes) {
          for (const PlannerNode& n : l.nodes) {
            const Eigen::Vector2d q = n.position - a0;
            const double t = q.dot(u), off = -q.dot(away);
            if (t >= -config_.candidates.border_tolerance && t <= cand.first_lane_length + config_.candidates.border_tolerance &&
                off > -config_.candidates.border_tolerance && off <= lane_distance + config_.candidates.border_tolerance) {
              border.push_back({t, n.id});
              if (cand.parent_part < 0) cand.parent_part = part.part_id;
            }
          }
        }
      }
      std::sort(border.begin(), border.end());
      for (const auto& [t, id] : border) cand.border_node_ids.push_back(id);
      cand.predicted_lanes = lanes;
      cand.gain_m2 = uncleaned * config_.cleaner.port_width;
      const TransitResult way = plan_to(checker, filter_.Estimate().position(), cand.start.position());
      if (!way.ok()) {
        ++done.steps_skipped;
        continue;
      }
      const size_t parts_before = parts_.size();
      const bool reached = GoAndRunPart(cand, way, plan_to, 1.0, on_cycle, true);
      ++done.steps_done;
      if (!reached) {
        failed_cell_starts_.push_back(a0);
        done.deviation = PlanDeviation::kTransitFailed;
        break;
      }
      if (parts_.size() > parts_before) {
        const PartRecord& ran = parts_[parts_before];
        if (ran.why != meander::PartEnd::kPlanDone && ran.why != meander::PartEnd::kCycleLimit) {
          done.deviation = PlanDeviation::kPartCut;
          break;
        }
        if (ran.short_lanes > 0) {
          done.deviation = PlanDeviation::kShortLanes;
          break;
        }
      }
    }
    if (!first_plan_) first_plan_ = std::move(plan);
    if (done.deviation == PlanDeviation::kNone) break;
  }
}

bool ApartmentCleaner::GoAndRunPart(const PartCandidate& cand, const TransitResult& plan, const PlanTo& plan_to,
                                    double gain_trust, const std::function<void(const CleanerStatus&)>& on_cycle,
                                    bool planned) {
  SetTransit(TransitPurpose::kToPart);
  const size_t contacts_before = contacts_.size();
  bool arrived = Follow(plan.path, cand.start.theta, on_cycle);
  for (int replan = 0; !arrived && replan < config_.cleaner.max_replans && !OutOfTime(); ++replan) {
    if (bumped_) BackOff(on_cycle);
    // The re-plan goes around what this transit bumped into (marked at the estimate of a few
    // seconds ago, so well placed); older contacts stay out of transit planning.
    const occupancy::OccupancyGrid2D g2 = WithContacts(BeliefGrid(), contacts_before);
    const FootprintChecker c2(g2, config_.robot.radius());
    const TransitResult p2 = plan_to(c2, filter_.Estimate().position(), cand.start.position());
    if (!p2.ok()) break;
    arrived = Follow(p2.path, cand.start.theta, on_cycle);
  }
  if (!arrived) {
    Drop(cand.start, 1);
    if (bumped_) bumped_transits_.push_back(filter_.Estimate().position());
    return false;
  }
  meander::PartSpec spec;
  spec.part_id = next_part_id_++;
  spec.lane_angle = cand.start.theta;
  spec.next_side = cand.side > 0 ? meander::Side::kLeft : meander::Side::kRight;
  spec.guide = meander::FirstLaneGuide::kMapNodes;
  if (cand.border == BorderKind::kAlongWall && config_.cleaner.wall_lanes) {
    // Along a wall: the range sensors keep the first lane straight (§3.4), as on part 0.
    spec.guide = meander::FirstLaneGuide::kWall;
    spec.wall_side = cand.side > 0 ? meander::Side::kRight : meander::Side::kLeft;
  }
  if (cand.border_lane_id) spec.border_lane = topomap::LaneKey{cand.parent_part, *cand.border_lane_id};
  spec.nearby_landmark_radius = config_.cleaner.transit_landmark_radius;  // used only without a border lane
  spec.cross_landmark_radius = config_.cleaner.part_cross_landmark_radius;
  if (config_.cleaner.landmark_sight_lines) {
    spec.nearby_landmark_radius = config_.cleaner.sight_landmark_radius;
    if (spec.cross_landmark_radius > 0.0) spec.cross_landmark_radius = config_.cleaner.sight_landmark_radius;
    spec.landmark_in_sight = [this](const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
      return LandmarkInSight(from, to);
    };
  }
  spec.cross_landmark_sectors = config_.cleaner.transit_landmark_sectors;
  // The part the planner chose, not a different one: its lanes are never longer than the first
  // lane along the border (§10.1), and it has at most a couple of lanes more than predicted, so
  // that it does not run on over floor already cleaned (the part itself knows no cleaned map).
  spec.max_lane_length = cand.first_lane_length + config_.part.node_distance;
  spec.cleaned_share = [this](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double w) {
    return cleaned_->CleanedShare(a, b, w);
  };
  {
    // Where the first lane reaches floor not yet cleaned (the part's own check begins there).
    const Eigen::Vector2d dir(std::cos(cand.start.theta), std::sin(cand.start.theta));
    double skip = 0.0;
    const double step = 0.05;
    while (skip < cand.first_lane_length &&
           cleaned_->CleanedShare(cand.start.position() + (skip + 0.05) * dir,
                                  cand.start.position() + (skip + 0.05 + config_.part.cleaned_lookahead) * dir,
                                  config_.part.cleaned_strip) >= config_.part.cleaned_stop_share)
      skip += step;
    spec.first_lane_cleaned_skip = skip;
  }
  spec.flip_side_when_blocked = true;
  spec.partial_last_lane = true;
  spec.wall_clearance = config_.cleaner.wall_clearance;
  int max_lanes = int(cand.predicted_lanes.size()) + config_.cleaner.extra_lanes;
  if (planned) {
    // The plan's lanes, and only those (the rules above do not apply to them).
    spec.planned_lanes = cand.predicted_lanes;
    spec.cleaned_share = nullptr;
    max_lanes = 0;
  }
  PartRecord rec;
  rec.parent = cand.parent_part;
  rec.border = ToString(cand.border);
  rec.predicted_gain_m2 = cand.gain_m2;
  rec.gain_trust = gain_trust;
  if (!RunPart(spec, on_cycle, rec, max_lanes)) Drop(cand.start, config_.cleaner.max_drops);
  outcomes_.push_back({cand.border, cand.gain_m2, parts_.back().belief_gain_m2});
  stuck_ = 0;
  // The strips this part left along walls and furniture, while the estimate is fresh.
  if (config_.cleaner.local_sweeps > 0) SweepUp(plan_to, on_cycle, true);
  return true;
}

std::string ApartmentCleaner::DriveToDock(const PlanTo& plan_to, const std::function<void(const CleanerStatus&)>& on_cycle) {
  bool there = false;
  const size_t contacts_before = contacts_.size();
  int retraced = 0;
  // A way home (planned or the trail) that bumps before it got anywhere is wedged against
  // something: find a way out before the next attempt (measured: apartment_a, noise model,
  // seed 2: twelve trails home bumping at once at the same place).
  // So is one that bumps where an earlier attempt bumped: the body got partway out and hit the
  // same thing again (measured: family apartment, perfect localisation, seed 1, session 29: under
  // a child's chair, twenty trails home in a row drove 0.35 m into one gap between its legs,
  // bumped there, and the next trail began by driving back under the chair; 1.7 simulated hours).
  std::vector<Eigen::Vector2d> attempt_bumps;
  int plain_plans = 0;  // ways home planned on the belief alone
  auto drive_home = [&](const std::vector<Eigen::Vector2d>& way) {
    const double before = transit_length_;
    const bool arrived = Follow(way, dock_.theta, on_cycle);
    if (!arrived && bumped_) {
      const Eigen::Vector2d here = filter_.Estimate().position();
      const bool again = std::any_of(attempt_bumps.begin(), attempt_bumps.end(), [&](const Eigen::Vector2d& b) {
        return (b - here).norm() < config_.cleaner.escape_repeat_radius;
      });
      attempt_bumps.push_back(here);
      if (transit_length_ - before < config_.cleaner.escape_distance || again) Escape(on_cycle);
    }
    return arrived;
  };
  // Attempts that end where they began (within kNoProgress) in a row: the body is caged (between
  // the legs of a chair a sweep led it under, 5 mm to spare each side: studio, perfect
  // localisation, seed 7, session 22), and every further attempt is another 150 escape tries,
  // 13 simulated minutes, at the same place: 14 of them spent 3 hours there.
  constexpr double kNoProgress = 0.1;  // [m]
  int stuck_attempts = 0;
  Eigen::Vector2d attempt_start = filter_.Estimate().position();
  auto progressed = [&] {
    const Eigen::Vector2d here = filter_.Estimate().position();
    stuck_attempts = (here - attempt_start).norm() < kNoProgress ? stuck_attempts + 1 : 0;
    attempt_start = here;
    return stuck_attempts < config_.cleaner.return_stuck_attempts;
  };
  for (int attempt = 0; attempt < config_.cleaner.return_attempts && !there && !OutOfTime(); ++attempt) {
    if (bumped_) BackOff(on_cycle);
    // A planned path on the belief, around what the way home has bumped into so far ...
    const occupancy::OccupancyGrid2D grid = WithContacts(BeliefGrid(), contacts_before);
    const FootprintChecker checker(grid, config_.robot.radius());
    TransitResult plan = plan_to(checker, filter_.Estimate().position(), dock_.position());
    if (!plan.ok() && plain_plans < config_.cleaner.return_plain_plans && contacts_.size() > contacts_before) {
      ++plain_plans;
      // ... or, when those contacts close the way, on the belief alone: a contact is marked on
      // the rim ahead +-25 degrees, and bumps on a door's jamb mark cells in the door (measured:
      // apartment_a, perfect localisation, seed 3 with low_repeat.yaml, session 29: no plan
      // through the hall door, and every trail home cut the jamb's corner; the run ended 4.9 m
      // from the dock). Once or so: where the contacts mark a real obstacle the belief lacks (a
      // chair's leg), every such plan drives into it again (apartment_a, min-warping, seed 2: the
      // twenty attempts spent, 3.6 m from the dock).
      const FootprintChecker plain(BeliefGrid(), config_.robot.radius());
      plan = plan_to(plain, filter_.Estimate().position(), dock_.position());
    }
    if (plan.ok()) {
      there = drive_home(plan.path);
      if (!there && !progressed()) return "stuck";
      continue;
    }
    // ... or, when the belief walls the robot in (scans at drifted estimates), its own trail,
    // which the body has driven (§10.1: "use the map to return to its starting point"): first
    // the way it just came, 0.5, 1, 2, ... m (out of a passage too tight for a planned path; the
    // trail home cuts loops and may cut a corner there), then the whole trail home.
    if (!config_.cleaner.trail_home) return "no_path";
    if (retraced < config_.cleaner.return_retraces) {
      const RetracePath back = Retrace(0.5 * std::ldexp(1.0, retraced++));
      if (back.points.size() >= 2) {
        FollowRetrace(back, on_cycle, &close_follower_);
        --attempt;  // a retrace is not an attempt at the way home
        continue;
      }
    }
    const std::vector<Eigen::Vector2d> trail = TrailHome();
    if (trail.size() < 2) return "no_path";
    there = drive_home(trail);
    if (!there && !progressed()) return "stuck";
  }
  return there ? "arrived" : OutOfTime() ? "time" : "attempts";
}

void ApartmentCleaner::SweepUp(
    const PlanTo& plan_to,
    const std::function<void(const CleanerStatus&)>& on_cycle, bool local) {
  // No part fits any more: what is left lies along walls and furniture, in corners and passages
  // narrower than a lane. Sweep paths over it (PlanLeftoverSweep on the robot's own maps, bumper
  // contacts as obstacles), each reached by an OMPL transit when it starts beyond a short drive.
  int unstuck = 0, fruitless = 0, no_path = 0;
  // Targets a sweep should have cleaned and did not are left: all of them when it ran to its end
  // (or could not be planned), those near the bump when the bumper stopped it, and all of them
  // when none lies near the bump (every try takes some targets: the loop ends).
  const double res = config_.cleaner.belief_resolution;
  auto abandon = [this, res](const SweepPlan& sp, bool all) {
    const Eigen::Vector2d here = filter_.Estimate().position();
    size_t n = 0;
    for (const Eigen::Vector2d& t : sp.targets)
      if (UncleanedQuarters(*fine_cleaned_, t, res) > 0 && (all || (t - here).norm() <= config_.cleaner.sweep_bump_radius)) {
        abandoned_.push_back(t);
        ++n;
      }
    if (n == 0 && !all)
      for (const Eigen::Vector2d& t : sp.targets)
        if (UncleanedQuarters(*fine_cleaned_, t, res) > 0) abandoned_.push_back(t);
  };
  if (!local && config_.cleaner.edge_trail_reach > 0.0 && edge_trail_.size() > 1) {
    // The wall band beside the edge pass's trail was swept by the pass (EdgeBandAlongTrail).
    const occupancy::OccupancyGrid2D grid = BeliefGrid();
    for (size_t i : EdgeBandAlongTrail(grid, edge_trail_, config_.cleaner.edge_trail_band, config_.cleaner.edge_trail_reach)) {
      const Eigen::Vector2d p = grid.geometry.CellCenter(i);
      if (UncleanedQuarters(*fine_cleaned_, p, grid.geometry.resolution) > 0) abandoned_.push_back(p);
    }
  }
  const int max_sweeps = local ? config_.cleaner.local_sweeps : config_.cleaner.max_sweeps;
  // The record of the final sweeps; the local ones between parts are the parts' business.
  SweepRecord scratch;
  SweepRecord& record = local ? scratch : sweeps_;
  const double cleaned_at_start = fine_cleaned_->CleanedArea();
  const size_t abandoned_at_start = abandoned_.size();
  record.end = "max_sweeps";
  for (int sweep = 0; sweep < max_sweeps && fruitless < config_.cleaner.max_fruitless_sweeps && !OutOfTime();
       ++sweep) {
    if (bumped_) BackOff(on_cycle);
    const occupancy::OccupancyGrid2D grid = WithContacts(BeliefGrid(), 0);
    const FootprintChecker checker(grid, config_.robot.radius());
    const Pose2 est = filter_.Estimate();
    const SweepPlan sp = PlanLeftoverSweep(grid, checker, *fine_cleaned_, est.position(), abandoned_, config_.sweep);
    // Between parts only what lies right here (the next part's choice is the planner's business).
    if (local && (!sp.ok() || sp.approach_m > config_.cleaner.local_sweep_approach ||
                  sp.gain_m2 < config_.cleaner.local_sweep_gain))
      return;
    // No station near the estimate (a bump left the body against something): back the way it
    // came, three times; then the sweep elsewhere by a transit (before, sweeping ended here:
    // family apartment, min-warping, seed 9, an edge pass wedged among chair legs left no sweeps).
    // No plan at all is no reason to back out: the plan's start may lie anywhere, so nothing is left
    // (before, every run ended its sweeps with 3 m of retraces).
    const bool none_near = sp.ok() && !sp.from_near_station;
    if (none_near && unstuck < 3) {
      const RetracePath back = Retrace(0.5 * (unstuck + 1));
      ++unstuck;
      if (back.points.size() >= 2) {
        SetTransit(TransitPurpose::kRetreat);
        FollowRetrace(back, on_cycle, &close_follower_);
        continue;
      }
    }
    if (!sp.ok()) {
      record.end = "nothing_left";
      break;
    }
    unstuck = 0;
    ++record.sweeps;
    record.planned_m2 += sp.gain_m2;
    const double before = fine_cleaned_->CleanedArea();
    const Eigen::Vector2d start = sp.path.front();
    SetTransit(TransitPurpose::kToSweep);
    bool there = true;
    if (sp.approach_m > config_.sweep.max_approach) {
      const TransitResult p = plan_to(checker, est.position(), start);
      if (!p.ok() && no_path < 3) {
        // Perhaps only from here (a corner too tight for the transit margin): back out the way
        // it came and plan again before the targets are given up.
        ++no_path;
        const RetracePath back = Retrace(0.25 * std::ldexp(1.0, no_path));
        if (back.points.size() >= 2) {
          FollowRetrace(back, on_cycle, &close_follower_);
          continue;
        }
      }
      no_path = 0;
      there = p.ok() && Follow(p.path, std::nullopt, on_cycle);
    } else {
      std::vector<Eigen::Vector2d> way{est.position()};
      way.insert(way.end(), sp.approach.begin(), sp.approach.end());
      there = Follow(way, std::nullopt, on_cycle, &close_follower_);
    }
    if (there) {
      SetMode(CleanerMode::kSweep);
      // A single station: a turn on the spot sweeps its disk.
      const std::optional<double> heading =
          sp.path.size() == 1 ? std::optional<double>(WrapAngle(filter_.Estimate().theta + kPi)) : std::nullopt;
      there = Follow(sp.path, heading, on_cycle, &close_follower_, false, config_.cleaner.hug_edges);
    }
    abandon(sp, there || !bumped_);
    const bool in_vain = fine_cleaned_->CleanedArea() - before < config_.sweep.min_gain;
    fruitless = in_vain ? fruitless + 1 : 0;
    record.fruitless += in_vain;
  }
  if (fruitless >= config_.cleaner.max_fruitless_sweeps) record.end = "fruitless";
  else if (OutOfTime()) record.end = "time";
  record.cleaned_m2 += fine_cleaned_->CleanedArea() - cleaned_at_start;
  record.abandoned_m2 += double(abandoned_.size() - abandoned_at_start) * res * res;
}

void ApartmentCleaner::HomeToDockView(const std::function<void(const CleanerStatus&)>& on_cycle) {
  // The last metres by local visual homing on the view the robot stored at the dock (its first
  // map node, §2: homing leads back to where a snapshot was taken): after hours of transit the
  // estimate may be a metre or more off, the view of the dock is not. Steps of dock_homing_step
  // along the home vector until it turns back (the snapshot's place was passed) or the bumper fires.
  if (map_.size() == 0 || OutOfTime()) return;
  const topomap::MapNode& dock_node = map_.node(0);
  if ((filter_.Estimate().position() - dock_.position()).norm() > config_.cleaner.dock_homing_radius) return;
  std::optional<double> previous;
  for (int step = 0; step < config_.cleaner.dock_homing_steps && !OutOfTime(); ++step) {
    const Pose2 est = filter_.Estimate();
    const homing::HomingMeasurement h = homing_.Home(dock_node.view, robot_.CaptureView(), std::nullopt);
    if (!h.valid) break;
    const double direction = WrapAngle(est.theta + h.home_angle);  // in the estimate's frame
    if (previous && std::abs(AngleDiff(direction, *previous)) > kPi / 2) break;
    previous = direction;
    const Eigen::Vector2d to = est.position() + config_.cleaner.dock_homing_step * Eigen::Vector2d(std::cos(direction), std::sin(direction));
    if (!Follow({est.position(), to}, std::nullopt, on_cycle)) break;
  }
}

}  // namespace meander::planner
