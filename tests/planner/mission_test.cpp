// The mission's stages (planner/mission.hpp): the order a run takes follows from the cleaner's
// options; the paper's adjoining parts, the planned tour and a run without the edge pass each
// get their stages in the order the run drives them.

#include "meander/planner/mission.hpp"

#include <gtest/gtest.h>

#include "meander/planner/apartment_cleaner.hpp"

namespace meander::planner {
namespace {

using S = MissionStage;

TEST(PlanMission, TheDefaultsRunThePartsBeforeTheEdgePass) {
  const ApartmentCleanerOptions o;
  const std::vector<S> expected = {S::kDockPart, S::kParts,  S::kEdgePassAfterParts, S::kPartsAfterEdgePass,
                                   S::kSweeps,   S::kEdgePassRetry, S::kHome};
  EXPECT_EQ(PlanMission(o), expected);
}

TEST(PlanMission, ThePlannedTourRunsAfterTheEdgePassAndBeforeTheLeftovers) {
  ApartmentCleanerOptions o;
  o.edge_pass_first = true;
  o.cell_tour = true;
  const std::vector<S> planned = {S::kDockPart, S::kEdgePass, S::kCellTour, S::kParts, S::kSweeps, S::kEdgePassRetry, S::kHome};
  EXPECT_EQ(PlanMission(o), planned);
  o.parts_after_cells = false;
  const std::vector<S> without_parts = {S::kDockPart, S::kEdgePass, S::kCellTour, S::kSweeps, S::kEdgePassRetry, S::kHome};
  EXPECT_EQ(PlanMission(o), without_parts);
  // Without the edge pass there is no pass to plan after: the cell tour needs it.
  o.edge_pass = false;
  const std::vector<S> no_pass = {S::kDockPart, S::kParts, S::kSweeps, S::kHome};
  EXPECT_EQ(PlanMission(o), no_pass);
}

TEST(PlanMission, EveryStageHasAName) {
  for (S s : {S::kDockPart, S::kEdgePass, S::kCellTour, S::kParts, S::kEdgePassAfterParts, S::kPartsAfterEdgePass,
              S::kSweeps, S::kEdgePassRetry, S::kHome})
    EXPECT_STRNE(ToString(s), "?");
  EXPECT_STREQ(ToString(StageOutcome::kOutOfTime), "out_of_time");
}

}  // namespace
}  // namespace meander::planner
