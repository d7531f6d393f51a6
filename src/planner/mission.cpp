#include "meander/planner/mission.hpp"

#include "meander/planner/apartment_cleaner.hpp"

namespace meander::planner {

const char* ToString(MissionStage s) {
  switch (s) {
    case MissionStage::kDockPart: return "dock_part";
    case MissionStage::kEdgePass: return "edge_pass";
    case MissionStage::kCellTour: return "cell_tour";
    case MissionStage::kParts: return "parts";
    case MissionStage::kEdgePassAfterParts: return "edge_pass_after_parts";
    case MissionStage::kPartsAfterEdgePass: return "parts_after_edge_pass";
    case MissionStage::kSweeps: return "sweeps";
    case MissionStage::kEdgePassRetry: return "edge_pass_retry";
    case MissionStage::kHome: return "home";
  }
  return "?";
}

const char* ToString(StageOutcome o) {
  switch (o) {
    case StageOutcome::kCompleted: return "completed";
    case StageOutcome::kSkipped: return "skipped";
    case StageOutcome::kOutOfTime: return "out_of_time";
  }
  return "?";
}

std::vector<MissionStage> PlanMission(const ApartmentCleanerOptions& o) {
  std::vector<MissionStage> m = {MissionStage::kDockPart};
  const bool pass_first = o.edge_pass && o.edge_pass_first;
  if (pass_first) m.push_back(MissionStage::kEdgePass);
  if (pass_first && o.cell_tour) m.push_back(MissionStage::kCellTour);
  // The plan's tour may leave the rest to no one (parts_after_cells off).
  if (!(pass_first && o.cell_tour && !o.parts_after_cells)) m.push_back(MissionStage::kParts);
  if (o.edge_pass && !pass_first) {
    m.push_back(MissionStage::kEdgePassAfterParts);
    if (o.parts_after_edge_pass) m.push_back(MissionStage::kPartsAfterEdgePass);
  }
  if (o.sweeps) m.push_back(MissionStage::kSweeps);
  if (o.edge_pass) m.push_back(MissionStage::kEdgePassRetry);
  m.push_back(MissionStage::kHome);
  return m;
}

}  // namespace meander::planner
