#pragma once
// What a meander part is asked to do, in the robot's own terms (robot side: estimates and map
// ids, never the truth). The whole-apartment planner (§10.1) builds one of these for every part
// it adds; the paper's experiment (§8) is one part along a wall from the dock.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "meander/core/sensor_data.hpp"
#include "meander/topomap/map_node.hpp"

namespace meander::meander {

enum class Side { kLeft, kRight };

// How the first lane keeps straight (§3.4, §4.1).
enum class FirstLaneGuide {
  kWall,      // along a wall seen by the range sensors (range correction, §3.4)
  kMapNodes,  // along the border lane of an earlier part (homing against its nodes, §10.1)
};

struct PartSpec {
  int part_id = 0;
  // Lane 0 runs along this heading (the start pose estimate's heading by default, see below).
  double lane_angle = 0.0;  // [rad] beta of the first lane, map frame
  // Which side of the first lane the further lanes go to. nullopt: the side away from the wall
  // (kWall), decided from the first range scan.
  std::optional<Side> next_side;
  FirstLaneGuide guide = FirstLaneGuide::kWall;
  // kWall: on which side the followed wall is. nullopt: the side whose beam sees it nearer.
  std::optional<Side> wall_side;
  // kMapNodes: the lane of an earlier part that lane 0 runs next to (its "previous lane").
  std::optional<topomap::LaneKey> border_lane;
  // kMapNodes without a border_lane: lane 0's nodes home against earlier parts' nodes within this
  // radius of the estimate (one per quarter sector) [m]; 0 = lane 0 on odometry alone.
  double nearby_landmark_radius = 0.0;
  // Whole-apartment runs: every map node of every lane also homes against earlier parts' nodes
  // within this radius of the estimate (the nearest in each of cross_landmark_sectors sectors,
  // besides the previous lane's landmarks). A part's lanes otherwise refer only to the lane
  // before them, so each part adds its error to its parent's and the map drifts part by part;
  // nodes of other parts near it tie it to the map around it (§10.1: "referring to nearby
  // landmark views"). 0 = none (the paper's part).
  double cross_landmark_radius = 0.0;
  int cross_landmark_sectors = 4;
  // Whole-apartment runs: whether the robot's own map shows the node at `to` in sight from `from`
  // (both estimates). The nearby and cross-part landmarks above are chosen among those only, so
  // that no homing call goes to a view behind a wall. Empty: every node counts (the paper's part).
  std::function<bool(const Eigen::Vector2d& from, const Eigen::Vector2d& to)> landmark_in_sight;
  // [m] lanes end after this length; 0 = no limit beyond snapshots, obstacles and the previous lane.
  double max_lane_length = 0.0;
  // The robot's belief of what it has already cleaned (whole-apartment runs): the share [0, 1] of
  // the floor already swept on the strip of the given width along the segment from a to b. A lane
  // ends where the strip ahead is already cleaned, and the part ends when a lane would start on
  // such floor — without it a part knows nothing of earlier parts and sweeps their floor again.
  // Empty: no such belief (the paper's single part, §8).
  std::function<double(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width)> cleaned_share;
  // [m] lane 0 ignores cleaned floor for this far from its start: a first lane may begin on
  // cleaned, known-free floor (where a transit can end) and run on into floor not yet cleaned.
  double first_lane_cleaned_skip = 0.0;
  // When the side of further lanes turns out blocked after the first lane, step to the other side
  // (a planned part's side is a guess on a belief map that may not have seen the obstacle).
  bool flip_side_when_blocked = false;
  // When the next lane does not fit at the lane distance, a last lane as close as the obstacle
  // allows (at least MeanderPartOptions::min_partial_shift): it cleans the strip along the wall.
  bool partial_last_lane = false;
  // [m] > 0: a kWall first lane holds the body this far from the wall its side beams see, and the
  // closer last lane keeps this from the obstacle beside it (whole-apartment runs). 0: the paper's
  // part, lane 0 where it starts, further lanes side_clearance from obstacles.
  double wall_clearance = 0.0;
  // [m] > 0: a kWall first lane ends after this much travel in which no wall-side beam saw the
  // wall (within MeanderPartOptions::wall_lost_gate of where the estimate expects it): past the
  // wall's end the lane would run on odometry alone, whose systematic error (η = ∓0.025) curves it
  // by about 0.16 rad a metre before the wheel scale is learned, and every later lane of the part
  // follows it (hrl_house, session 22: a 2.5 m wall beside the dock, then 5 m of first lane
  // curving 0.8 rad away, the estimate lost from the run's first minute). Doors (0.7-0.9 m) are
  // crossed. 0: never (the paper's part, whose walls run the room's length).
  double wall_lost_distance = 0.0;
  // Whole-apartment runs: called with every map node's range scan, at its capture step and before
  // its homing correction (the cleaner corrects against its own occupancy map there). Empty: none
  // (the paper's part).
  std::function<void(const RangeScan&)> before_node;
  // A planned part (the cleaner's coverage plan, planner/coverage_planner): lane i runs from
  // planned_lanes[i].first to .second (map frame) and the part ends after the last one, so that
  // the part cleans what the plan laid out and nothing else: lane ends come from the plan, not
  // from the previous lane's extent, max_lane_length or cleaned_share (which it ignores); a lane
  // switch drives straight from where a lane ended to the next lane's start. Obstacles still end
  // a lane early (PartProgress::short_lanes counts them), and a next lane the body cannot reach
  // ends the part (kNoSpace, kBlocked): the plan's executor replans what is left. Empty: the
  // paper's part, lanes as long as the rules above let them be.
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> planned_lanes;
};

}  // namespace meander::meander
