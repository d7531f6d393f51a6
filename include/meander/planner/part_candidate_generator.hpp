#pragma once
// Where the next adjoining meander part can begin (paper §10.1): "the starting point of the first
// lane is always located at a given distance (usually corresponding to the width of the suction
// port) from an existing map node ... The first lane of the next part is always chosen such that
// it runs adjacent to an existing part, often with lanes running perpendicular to those of the
// predecessor part, such that landmark views at the border of the previous part can be used for
// the position correction step".
//
// For every finished part and each of its four borders (past the last lane, before the first
// lane, and across the two rows of lane ends) the generator lays a straight line at the lane
// distance outside the outermost border nodes, keeps the stretches where the robot fits over
// known-free cells and that do not run beyond the border nodes, and makes two candidates of each
// stretch (driven either way; later lanes step away from the part). For each it predicts the part
// on the belief map — lane k+1 starts where lane k ended and is never longer than lane k (§10.1)
// — and the uncleaned floor it would sweep. Scoring is the PartObjective's job, not this one's.

#include <vector>

#include "meander/occupancy/grid_2d.hpp"
#include "meander/occupancy/port_coverage.hpp"
#include "meander/planner/footprint_checker.hpp"
#include "meander/planner/part_candidate.hpp"

namespace meander::planner {

struct PartCandidateOptions {
  double lane_distance = 0.3;     // [m] distance between lanes and from the border nodes (§4.1, §10.1)
  double port_width = 0.3;        // [m] suction port (DESIGN.md §5)
  double lane_margin = 0.02;      // [m] clearance beyond the body a lane needs on the belief map
  double min_lane_length = 0.6;   // [m] shorter stretches give no candidate
  double border_tolerance = 0.15;  // [m] how far a first lane may START past the outermost border node
  // [m] how far its far end may run past the last border node (odometry and the nearest border
  // nodes carry it; without it a small part in clutter only ever spawns small parts)
  double first_lane_overrun = 0.15;
  double end_group_tolerance = 0.15;  // [m] lane ends further apart (across the border) start a new group
  int max_predicted_lanes = 40;   // lanes predicted per candidate
  double unknown_weight = 0.5;    // gain weight of uncleaned cells no beam has seen yet
  bool frontier_candidates = true;  // also lines a lane distance from single nodes (irregular parts)
  // First lanes straight away from a node (through doors, into corridors): known free for the
  // first lane distance, then anything not seen occupied. Without them a room seen only through a
  // door is never entered.
  bool doorway_candidates = true;
  double max_doorway_lane = 3.0;  // [m] longest first lane of a part started straight away from a node (doors)
  // Free-floor candidates (GenerateFreeFloor): first lanes through known-free, uncleaned floor
  // anywhere, seeded on a lattice of this spacing. The planner asks for them only when no border
  // candidate is worth a part, so that a tiny first part beside furniture does not end the run
  // while reachable floor remains (issue 5).
  double free_floor_spacing = 0.3;  // [m]
  // First lanes along walls seen occupied, the body within wall_gap of them (beyond lane_margin).
  bool wall_candidates = true;
  double wall_gap = 0.06;  // [m]
  // The predicted lanes end where the part's own lanes would, at cleaned floor
  // (PlanningView::cleaned_stop). Off: they run on over cleaned floor to the previous lane's end.
  // Measured with perfect localisation, seeds 1-3 (docs/RESULTS.md, session 12): 12 % fewer
  // parts in the studio and family apartment, 8-12 % shorter paths there, but family coverage
  // 88.3 -> 87.3 % and apartment_a's path 25 % longer. Off.
  bool predict_cleaned_stops = false;

  template <class V>
  void Visit(V& v) {
    v("lane_distance", lane_distance, 0.05, 2.0, "lane distance and first-lane offset from border nodes [m] (§4.1, §10.1: 0.3; clean runs: cleaner.lane_distance)");
    v("port_width", port_width, 0.05, 2.0, "suction port width for the gain estimate [m] (DESIGN.md §5: 0.3)");
    v("lane_margin", lane_margin, 0.0, 0.5, "clearance beyond the body a candidate lane needs [m] (0.02)");
    v("min_lane_length", min_lane_length, 0.1, 10.0, "shortest first lane of a candidate [m] (0.6)");
    v("border_tolerance", border_tolerance, 0.0, 1.0, "reach of a first lane past the outermost border node [m] (0.15)");
    v("first_lane_overrun", first_lane_overrun, 0.0, 20.0, "a first lane's far end may run this far past the border nodes [m] (0.15)");
    v("end_group_tolerance", end_group_tolerance, 0.01, 2.0, "lane ends this far apart across the border form separate borders [m] (0.15)");
    v("max_predicted_lanes", max_predicted_lanes, 1, 1000, "lanes predicted per candidate (40)");
    v("unknown_weight", unknown_weight, 0.0, 1.0, "gain weight of unseen uncleaned cells (0.5)");
    v("frontier_candidates", frontier_candidates, "also propose first lanes a lane distance from single nodes");
    v("doorway_candidates", doorway_candidates, "also first lanes straight away from a node, e.g. through doors (on)");
    v("max_doorway_lane", max_doorway_lane, 0.3, 50.0, "longest first lane started straight away from a node, e.g. through a door [m] (3)");
    v("wall_candidates", wall_candidates, "also first lanes along walls of the belief map, close to them (on)");
    v("wall_gap", wall_gap, 0.0, 1.0, "a wall candidate's body is within this of the wall, beyond lane_margin [m] (0.06)");
    v("predict_cleaned_stops", predict_cleaned_stops, "predicted lanes end at cleaned floor where the part's lanes will (off)");
    v("free_floor_spacing", free_floor_spacing, 0.05, 5.0, "lattice spacing of free-floor candidate seeds [m] (0.3)");
  }
};

// Everything the generator reads: the robot's own maps.
struct PlanningView {
  const occupancy::OccupancyGrid2D* belief = nullptr;   // range-sensor occupancy, 2-D view
  const FootprintChecker* checker = nullptr;            // over *belief, the robot's radius
  const occupancy::PortCoverage* cleaned = nullptr;     // port at the estimated poses
  std::vector<PlannerPart> parts;                       // the parts done so far
  // Cells of *belief's grid that are no part's gain (non-zero): left to a later stage (the band
  // along obstacles that the edge pass will clean) or too narrow to count (UncleanedSlivers).
  // nullptr: none.
  const std::vector<uint8_t>* deferred = nullptr;
  // How a part's lane ends at floor already cleaned (meander::MeanderPartOptions::cleaned_*): a
  // lane ends where at least `share` of the strip `lookahead` ahead of the body, `strip` wide, is
  // cleaned, and a lane that ends before two map nodes ends the part. The prediction ends its
  // lanes the same way, so that a border whose lanes would soon run into cleaned floor is not
  // taken for the floor behind it. share <= 0: lanes never end at cleaned floor.
  struct CleanedStop {
    double lookahead = 0.3;  // [m]
    double strip = 0.15;     // [m]
    double share = 0.0;
    double min_lane = 0.2;   // [m] a later lane shorter than this ends the part (two map nodes)
  } cleaned_stop;
};

class PartCandidateGenerator {
 public:
  explicit PartCandidateGenerator(const PartCandidateOptions& options = {});
  // Candidates in a fixed order (part, border, stretch, direction); gain filled in.
  std::vector<PartCandidate> Generate(const PlanningView& view) const;
  // Candidates whose first lane runs through known-free floor not yet cleaned, anywhere on the
  // belief map (kFreeFloor), along the axes of the first part (the map's axes when there is none).
  // Their "previous lane" is whichever nodes lie a lane distance beside the first lane (often
  // none: the first lane then runs on odometry). Reachability is the ranking's business.
  std::vector<PartCandidate> GenerateFreeFloor(const PlanningView& view) const;
  const PartCandidateOptions& options() const { return options_; }

 private:
  std::vector<PartCandidate> GenerateImpl(const PlanningView& view, bool free_floor) const;
  PartCandidateOptions options_;
};

}  // namespace meander::planner
