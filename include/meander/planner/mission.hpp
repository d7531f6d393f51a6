#pragma once
// A whole-apartment run as a mission: an ordered list of stages (issue 36, after Fields2Cover's
// stages and Nav2's behaviour tree), each with a typed outcome and a record of what it took.
// Robot side. Which stages a run has, and in which order, is a pure function of the cleaner's
// options (PlanMission), so that a reader sees the run's shape in one place and a test can pin it;
// what each stage does lives in ApartmentCleaner.

#include <string>
#include <vector>

namespace meander::planner {

struct ApartmentCleanerOptions;

enum class MissionStage {
  kDockPart,            // part 0 from the dock along its wall (§4.1)
  kEdgePass,            // round the walls, the loop closed by the start's views (edge_pass_first)
  kCellTour,            // the coverage plan's cells in one tour, replanned on discrepancies (cell_tour)
  kParts,               // adjoining parts chosen one at a time (§10.1)
  kEdgePassAfterParts,  // the edge pass after the parts (edge_pass, not edge_pass_first)
  kPartsAfterEdgePass,  // parts again on the floor the pass scanned (parts_after_edge_pass)
  kSweeps,              // the floor the parts left, swept up (sweeps)
  kEdgePassRetry,       // the pass again when it found no way to the dock before (edge_pass)
  kHome,                // back to the dock (§10.1)
};
const char* ToString(MissionStage s);

enum class StageOutcome {
  kCompleted,  // ran to its own end
  kSkipped,    // not run: time was up, or what it needs was not there (the retry without a failed pass)
  kOutOfTime,  // ended by the run's time limit
};
const char* ToString(StageOutcome o);

// What a stage took, robot side (the robot's own clock, path and account of the cleaned floor).
struct StageRecord {
  MissionStage stage = MissionStage::kDockPart;
  StageOutcome outcome = StageOutcome::kSkipped;
  double start_s = 0.0, end_s = 0.0;  // [s] simulated
  double path_m = 0.0;                // [m] the estimated path driven in it
  int parts = 0;                      // parts it ran
  double cleaned_m2 = 0.0;            // [m^2] floor it added to the robot's cleaned map
};

// The stages of a run with these options, in order.
std::vector<MissionStage> PlanMission(const ApartmentCleanerOptions& options);

}  // namespace meander::planner
