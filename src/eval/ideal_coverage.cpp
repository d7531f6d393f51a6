#include "meander/eval/ideal_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "meander/core/angles.hpp"
#include "meander/occupancy/wall_axis.hpp"
#include "meander/planner/cell_tour.hpp"
#include "meander/planner/grid_ways.hpp"

namespace meander::eval {
namespace {

constexpr double kInf = planner::GridWays::kUnreachable;
constexpr size_t kNone = planner::GridWays::kNoCell;

// The true path as it is driven: turns on the spot, straight stretches, every pose swept by the
// port and kept in the current owner's stretch.
class Driver {
 public:
  Driver(const IdealCoverageOptions& o, occupancy::PortCoverage& cleaned, std::vector<PathStretch>& path,
         const Pose2& start)
      : o_(o), cleaned_(cleaned), path_(path), pose_(start) {
    cleaned_.AddPose(pose_);
  }

  void SetOwner(int part) {
    if (!path_.empty() && path_.back().part == part) return;
    path_.push_back({part, {pose_}});
  }

  void TurnTo(double heading) {
    const double delta = WrapAngle(heading - pose_.theta);
    const int n = int(std::ceil(std::abs(delta) / DegToRad(o_.turn_step_deg) - 1e-9));
    const double start = pose_.theta;
    for (int s = 1; s <= n; ++s) Add(Pose2(pose_.x, pose_.y, WrapAngle(start + delta * s / n)));
    turn_ += std::abs(delta);
  }

  void DriveTo(const Eigen::Vector2d& p) {
    const Eigen::Vector2d from = pose_.position(), v = p - from;
    const double len = v.norm();
    if (len < 1e-9) return;
    TurnTo(std::atan2(v.y(), v.x()));
    const int n = int(std::ceil(len / o_.step - 1e-9));
    const double heading = pose_.theta;
    for (int s = 1; s <= n; ++s) {
      const Eigen::Vector2d q = from + v * (double(s) / n);
      Add(Pose2(q.x(), q.y(), heading));
    }
    length_ += len;
    if (!path_.empty() && path_.back().part == kTransitStretch) transit_ += len;
  }

  // Half a circle round `pivot` from the current position to the point opposite, bulging along
  // the current heading (a U-turn whose port's inner end stays at the pivot).
  void HalfCircle(const Eigen::Vector2d& pivot) {
    const Eigen::Vector2d r0 = pose_.position() - pivot;
    const double radius = r0.norm();
    if (radius < 1e-9) return;
    const Eigen::Vector2d h(std::cos(pose_.theta), std::sin(pose_.theta)), left(-r0.y(), r0.x());
    const double sign = left.dot(h) >= 0.0 ? 1.0 : -1.0;
    const int n = std::max(2, int(std::ceil(kPi * radius / o_.step)));
    const double theta0 = pose_.theta;
    for (int s = 1; s <= n; ++s) {
      const double phi = sign * kPi * s / n;
      const Eigen::Vector2d q = pivot + Eigen::Vector2d(std::cos(phi) * r0.x() - std::sin(phi) * r0.y(),
                                                        std::sin(phi) * r0.x() + std::cos(phi) * r0.y());
      Add(Pose2(q.x(), q.y(), WrapAngle(theta0 + phi)));
    }
    length_ += kPi * radius;
    turn_ += kPi;
  }

  const Pose2& pose() const { return pose_; }
  double length() const { return length_; }
  double transit() const { return transit_; }
  double turn() const { return turn_; }

 private:
  void Add(const Pose2& p) {
    pose_ = p;
    cleaned_.AddPose(p);
    if (!path_.empty()) path_.back().poses.push_back(p);
  }

  const IdealCoverageOptions& o_;
  occupancy::PortCoverage& cleaned_;
  std::vector<PathStretch>& path_;
  Pose2 pose_;
  double length_ = 0.0, transit_ = 0.0, turn_ = 0.0;
};

using LaneSequence = std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>;

// Half-circle switches (IdealCoverageOptions::lane_switch): where the next lane starts right
// beside this one's end, both are cut short by half a lane distance and joined by a half circle
// round the point between them, if it fits the floor. The pivots, per lane (after it).
std::vector<std::optional<Eigen::Vector2d>> HalfCircles(LaneSequence& seq, double d, double tol, const planner::GridWays& ways) {
  std::vector<std::optional<Eigen::Vector2d>> pivot(seq.size());
  for (size_t i = 0; i + 1 < seq.size(); ++i) {
    const auto& [a, b] = seq[i];
    const Eigen::Vector2d a2 = seq[i + 1].first;
    const double len = (b - a).norm(), len2 = (seq[i + 1].second - a2).norm();
    if (len < 0.5 * d + tol || len2 < 0.5 * d + tol) continue;
    const Eigen::Vector2d u = (b - a) / len, across = a2 - b;
    if (std::abs(across.norm() - d) > tol || std::abs(across.dot(u)) > tol) continue;
    const Eigen::Vector2d b2 = b - 0.5 * d * u, start2 = a2 - 0.5 * d * u, p = 0.5 * (b2 + start2);
    if (i > 0 && pivot[i - 1] && (b2 - seq[i].first).dot(u) < tol) continue;  // cut at both ends to nothing
    bool fits = true;
    for (int k = 0; k <= 16 && fits; ++k) {
      const double phi = kPi * k / 16;
      const Eigen::Vector2d q = p - 0.5 * across * std::cos(phi) + 0.5 * d * u * std::sin(phi);
      fits = ways.Straight(q, q);
    }
    if (!fits) continue;
    seq[i].second = b2;
    seq[i + 1].first = start2;
    pivot[i] = p;
  }
  return pivot;
}

IdealCoverageRun RunOnce(const world::FloorPlan& plan, const Pose2& dock, const CoverageOptions& coverage,
                         const IdealCoverageOptions& o, double direction, const std::function<void(double)>& progress) {
  IdealCoverageRun run;
  run.floor = ComputeCleanableFloor(plan, dock, coverage);
  run.direction = direction;
  const occupancy::GridGeometry& g = run.floor.geometry;
  run.cleaned = std::make_unique<occupancy::PortCoverage>(g, coverage.port_width);
  const std::vector<planner::BoustrophedonCell> cells =
      planner::DecomposeBoustrophedon(g, run.floor.centre_reachable, direction, o.cells);
  run.cells = int(cells.size());
  for (const auto& c : cells) run.lanes += int(c.lanes.size());

  planner::GridWays ways(g, run.floor.centre_reachable, coverage.port_width, o.transit_repeat_weight);
  Driver drive(o, *run.cleaned, run.path, dock);
  // Along a way found from the current pose; false when there is none.
  auto go = [&](const Eigen::Vector2d& to) {
    if (ways.Straight(drive.pose().position(), to)) {
      drive.DriveTo(to);
      return true;
    }
    const size_t from = ways.CellAt(drive.pose().position()), goal = ways.CellAt(to);
    if (from == kNone || goal == kNone) return false;
    ways.Update(*run.cleaned);
    ways.Search(from, goal);
    if (ways.Dist(goal) == kInf) return false;
    for (const Eigen::Vector2d& p : ways.Way(drive.pose().position(), goal)) drive.DriveTo(p);
    drive.DriveTo(to);
    return true;
  };
  auto clean_cell = [&](size_t c, int mode) {
    LaneSequence seq = planner::DrivenLanes(cells[c], mode);
    std::vector<std::optional<Eigen::Vector2d>> pivot(seq.size());
    if (o.lane_switch == "half_circle") pivot = HalfCircles(seq, o.cells.lane_distance, 0.5 * g.resolution, ways);
    drive.SetOwner(kTransitStretch);
    go(seq.front().first);
    drive.SetOwner(int(c));
    for (size_t i = 0; i < seq.size(); ++i) {
      const auto& [a, b] = seq[i];
      if (!(i > 0 && pivot[i - 1]) && !go(a)) break;
      drive.DriveTo(b);
      run.lane_length_m += (b - a).norm();
      if (pivot[i]) drive.HalfCircle(*pivot[i]);
    }
  };

  size_t total = 0;
  for (const auto& c : cells) total += !c.lanes.empty();
  size_t done_count = 0;
  if (o.tour_cells > 0 && total <= size_t(o.tour_cells)) {
    const planner::CellTour tour = planner::PlanCellTour(ways, cells, dock.position(), dock.position(), [&](double share) {
      if (progress) progress(0.5 * share);
    });
    run.tour_length_m = tour.length_m;
    run.greedy_tour_length_m = tour.greedy_length_m;
    for (const auto& [c, mode] : tour.steps) {
      clean_cell(c, mode);
      ++done_count;
      if (progress) progress(0.5 + 0.5 * double(done_count) / double(total));
    }
  } else {
    // Nearest first: from where the last cell ended, the cell whose corner is cheapest to reach.
    std::vector<uint8_t> done(cells.size(), 0);
    std::vector<size_t> entry_cell(cells.size() * 4, kNone);  // per cell and corner, fixed by the mask
    for (size_t c = 0; c < cells.size(); ++c) {
      done[c] = cells[c].lanes.empty();
      if (done[c]) continue;
      for (int e = 0; e < 4; ++e) entry_cell[c * 4 + size_t(e)] = ways.CellAt(planner::DrivenLanes(cells[c], e).front().first);
    }
    while (done_count < total) {
      const size_t from = ways.CellAt(drive.pose().position());
      if (from == kNone) break;
      ways.Update(*run.cleaned);
      ways.Search(from);
      double best = kInf;
      size_t best_cell = kNone;
      int best_entry = 0;
      for (size_t c = 0; c < cells.size(); ++c) {
        if (done[c]) continue;
        for (int e = 0; e < 4; ++e) {
          const size_t at = entry_cell[c * 4 + size_t(e)];
          const double d = at == kNone ? kInf : ways.Dist(at);
          if (d < best) best = d, best_cell = c, best_entry = e;
        }
      }
      if (best_cell == kNone) break;
      clean_cell(best_cell, best_entry);
      done[best_cell] = 1;
      ++done_count;
      if (progress) progress(double(done_count) / double(total));
    }
  }
  run.cells_unreached = int(total - done_count);
  drive.SetOwner(kTransitStretch);
  go(dock.position());
  drive.TurnTo(dock.theta);

  run.report = EvaluateCoverage(run.floor, *run.cleaned);
  run.repeat_causes = AttributeRepeats(run.floor, *run.cleaned, run.path, coverage.port_width);
  run.path_length_m = drive.length();
  run.transit_length_m = drive.transit();
  run.turn_angle_rad = drive.turn();
  run.time_s = run.path_length_m / o.speed + run.turn_angle_rad / o.turn_rate;
  return run;
}

}  // namespace

IdealCoverageRun RunIdealCoverage(const world::FloorPlan& plan, const Pose2& dock, const CoverageOptions& coverage,
                                  const IdealCoverageOptions& o, const std::function<void(double)>& progress) {
  if (o.direction_deg >= 0.0) return RunOnce(plan, dock, coverage, o, DegToRad(o.direction_deg), progress);
  const occupancy::GridGeometry g = ToOccupancyGeometry(plan.grid);
  std::vector<uint8_t> blocked(g.size());
  for (size_t i = 0; i < blocked.size(); ++i) blocked[i] = plan.BlocksBelow(i, coverage.robot_height);
  const double axis = occupancy::DominantWallDirection(g, blocked).value_or(0.0);
  auto half = [&](double offset) {
    return [&progress, offset](double share) {
      if (progress) progress(offset + 0.5 * share);
    };
  };
  IdealCoverageRun along = RunOnce(plan, dock, coverage, o, axis, half(0.0));
  IdealCoverageRun across = RunOnce(plan, dock, coverage, o, axis + 0.5 * kPi, half(0.5));
  // The fewer repeats wins (the yardstick is for repeated coverage), then the shorter path.
  const bool take_across = across.report.repeated < along.report.repeated - 1e-9 ||
                           (std::abs(across.report.repeated - along.report.repeated) <= 1e-9 &&
                            across.path_length_m < along.path_length_m);
  return take_across ? std::move(across) : std::move(along);
}

}  // namespace meander::eval
