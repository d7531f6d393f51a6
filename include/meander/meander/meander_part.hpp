#pragma once
// One meander part (paper §4.1; Fig. 4): parallel lanes, driven back and forth, kept straight by
// the particle filter.
//
//   lane 0     along a wall with the range correction (§3.4, k_odo of the first lane), or along
//              the border lane of an earlier part with homing corrections against its nodes;
//   each lane  the lane controller (§4.2) drives the estimate along the ideal lane line; every
//              D = 0.1 m a view is captured, corrected by homing against the landmarks of the
//              chosen regime on the previous lane (§8.2), and stored as a map node together with
//              the particle cloud and the range readings;
//   lane end   the obstacle ahead is closer than 0.3 m to the front, or the lane has its snapshots
//              (20), or it would run beyond the end of the previous lane (§10.1), or the bumper;
//   switch     turn 90° on the spot toward the next lane, drive across to the next lane line,
//              turn 90° again (§4.1); compass-only corrections against the last node of the lane
//              just finished;
//   part end   no further lane fits beside the last one (range sensors), or max_lanes lanes.
//
// Robot side: it sees the robot only through control::RobotInterface, the belief only through
// the ParticleFilter and its own TopoMetricMap, and homing only through homing::HomingMethod.
// It runs cycle by cycle (Step), so that a caller can drive it, draw it and show progress; the
// filter and the map belong to the caller and live on after the part (the next part continues
// with them).

#include <optional>
#include <string>
#include <vector>

#include "meander/control/lane.hpp"
#include "meander/control/lane_controller.hpp"
#include "meander/control/robot_interface.hpp"
#include "meander/core/robot_geometry.hpp"
#include "meander/homing/homing_method.hpp"
#include "meander/localization/particle_filter.hpp"
#include "meander/meander/meander_part_options.hpp"
#include "meander/meander/wall_bend_detector.hpp"
#include "meander/meander/part_spec.hpp"
#include "meander/topomap/landmark_selector.hpp"
#include "meander/topomap/topo_metric_map.hpp"

namespace meander::meander {

enum class PartPhase { kStart, kLane, kTurnToSwitch, kSwitch, kTurnToLane, kDone };
const char* PhaseName(PartPhase phase);

// Why a part ended.
// kPlanDone: every lane of PartSpec::planned_lanes was driven.
enum class PartEnd { kNone, kMaxLanes, kNoSpace, kBlocked, kCycleLimit, kCleaned, kPlanDone };
const char* PartEndName(PartEnd end);

struct PartProgress {
  PartPhase phase = PartPhase::kStart;
  int lane = 0;            // current lane index (0 = first)
  int lanes_done = 0;      // completed lanes
  int lane_nodes = 0;      // nodes stored on the current lane
  int nodes = 0;           // nodes stored by this part
  int cycles = 0;          // control cycles so far
  int homing_calls = 0;    // homing method invocations
  int bumps = 0;           // bumper events seen
  int short_lanes = 0;     // planned lanes ended more than planned_short_tolerance before their planned end
};

// One lane as the part drove it: the ideal line it followed and the ids of its nodes.
struct DrivenLane {
  topomap::LaneKey key;
  control::Lane line;
  std::vector<int> node_ids;
};

class MeanderPart {
 public:
  // All references must outlive the part. The filter holds the current belief (e.g. the dock
  // pose, §3.1); lane 0 starts from the filter's estimate.
  MeanderPart(const MeanderPartOptions& options, const control::LaneControllerOptions& controller,
              const RobotGeometry& geometry, const PartSpec& spec, control::RobotInterface& robot,
              localization::ParticleFilter& filter, topomap::TopoMetricMap& map,
              topomap::LandmarkSelector& landmarks, homing::HomingMethod& homing);
  MeanderPart(const MeanderPart&) = delete;
  MeanderPart& operator=(const MeanderPart&) = delete;

  // One control cycle (one robot.Step). Returns false once the part is done.
  bool Step();
  // Runs to the end; `on_cycle` (may be empty) is called after every cycle.
  template <class F>
  void Run(F&& on_cycle) {
    while (Step()) on_cycle(progress_);
  }
  void Run() {
    while (Step()) {
    }
  }

  bool done() const { return progress_.phase == PartPhase::kDone; }
  PartEnd end_reason() const { return end_; }
  const PartProgress& progress() const { return progress_; }
  const std::vector<DrivenLane>& lanes() const { return lanes_; }
  // The filter's estimate after every cycle (the robot's belief of its path), from the start.
  const std::vector<Pose2>& estimated_path() const { return estimated_path_; }

 private:
  // A homing result (or just a node to store) waiting for its capture step to be old enough
  // (§3.6 delayed correction; with delay 0 it is applied at once).
  struct PendingCorrection {
    localization::StepId capture = 0;
    std::vector<int> landmark_ids;
    std::vector<homing::HomingMeasurement> measurements;
    std::vector<localization::HomingCue> cues;  // per measurement
    bool add_node = false;
    topomap::MapNode node;  // id, cloud and estimate filled in when applied
    size_t lane_index = 0;  // into lanes_
  };
  void Begin();
  void StartLane(const control::Lane& line);
  // Each returns true when it moved the robot this cycle, false after a mere phase change.
  bool DriveLane();
  // The strip ahead on the lane is already cleaned (PartSpec::cleaned_share).
  bool AheadCleaned(const Pose2& est) const;
  bool Turn();
  bool Switch();
  void AfterTurnToSwitch();
  std::optional<topomap::LaneKey> PreviousLane() const;
  void FinishLane();
  void Finish(PartEnd why);
  WheelOdometry Move(const control::WheelCommand& command, double k_odo);
  void CaptureNode(bool correct);
  // Homes `view` against `node_id`'s view and queues the result in `p`.
  void AddHoming(PendingCorrection& p, int node_id, const homing::View& view, const Pose2& est,
                 localization::HomingCue cue);
  void CompassCorrection();
  void ProcessPending(bool flush);
  double FrontClearance(const RangeScan& scan) const;
  RangeScan WallSideBeams(const RangeScan& scan) const;
  // kWall guide: whether a wall-side beam of `scan` sees the followed wall where the estimate
  // expects it (MeanderPartOptions::wall_lost_gate).
  bool SeesWall(const RangeScan& scan, const Pose2& est) const;
  double LaneLimit() const;  // along-lane limit of the current lane [m]
  double KOdo() const;
  bool planned() const { return !spec_.planned_lanes.empty(); }
  control::Lane PlannedLine(size_t i) const;  // the line of planned lane i, from its start
  void PlanSwitch();                          // after a planned lane: toward the next lane's start

  MeanderPartOptions options_;
  control::LaneControllerOptions controller_options_;
  RobotGeometry geometry_;
  PartSpec spec_;
  control::RobotInterface& robot_;
  localization::ParticleFilter& filter_;
  topomap::TopoMetricMap& map_;
  topomap::LandmarkSelector& landmarks_;
  homing::HomingMethod& homing_;
  control::SteeringController steering_;

  PartProgress progress_;
  PartEnd end_ = PartEnd::kNone;
  std::vector<DrivenLane> lanes_;
  std::vector<Pose2> estimated_path_;
  Side side_ = Side::kLeft;            // where further lanes go
  bool side_flipped_ = false;          // PartSpec::flip_side_when_blocked used
  bool partial_done_ = false;          // the closer last lane (PartSpec::partial_last_lane) was started
  double offset_ = 0.0;                // [m] of the current lane from lane 0, toward side_
  Side wall_side_ = Side::kRight;      // kWall guide: where the wall is
  localization::WallLine wall_;
  control::Lane line_;                 // current lane line
  control::Lane next_line_;            // during a switch: the lane to reach
  double target_heading_ = 0.0;        // turns and switches
  double lane_limit_ = 0.0;            // along-lane limit of the current lane
  double since_node_ = 0.0;            // [m] centre travel since the last node
  double since_compass_ = 0.0;         // [m] wheel travel since the last compass correction
  int since_range_ = 0;                // predictions since the last range correction
  double lane_travel_ = 0.0;           // [m] centre travel on the current lane
  WallBendDetector wall_bend_;         // kWall guide: whether the followed wall bends
  double wall_unseen_ = 0.0;           // [m] kWall guide: lane travel since a side beam last saw the wall
  std::vector<PendingCorrection> pending_;
};

}  // namespace meander::meander
