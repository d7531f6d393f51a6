// The map nodes against the truth (eval/map_node_error.hpp): the mean, the nearest-rank 95th
// percentile, the share beyond 0.3 m and the heading percentile of known errors.

#include "meander/eval/map_node_error.hpp"

#include <gtest/gtest.h>

namespace meander::eval {
namespace {

TEST(SummarizeMapNodeErrors, KnownErrorsGiveTheirMeanPercentileAndFarShare) {
  // 20 nodes: 18 off by 0.1 m, one by 0.5 m, one by 1.0 m (and 0.2 rad turned).
  std::vector<std::pair<Pose2, Pose2>> nodes;
  for (int i = 0; i < 18; ++i) nodes.push_back({Pose2(i + 0.1, 0.0, 0.0), Pose2(i, 0.0, 0.0)});
  nodes.push_back({Pose2(0.0, 5.5, 0.0), Pose2(0.0, 5.0, 0.0)});
  nodes.push_back({Pose2(0.0, 7.0, 0.2), Pose2(0.0, 6.0, 0.0)});
  const MapNodeErrorSummary s = SummarizeMapNodeErrors(nodes);
  EXPECT_EQ(s.nodes, 20);
  EXPECT_NEAR(s.mean_m, (18 * 0.1 + 0.5 + 1.0) / 20, 1e-9);
  EXPECT_NEAR(s.p95_m, 0.5, 1e-9);  // rank 19 of 20
  EXPECT_NEAR(s.max_m, 1.0, 1e-9);
  EXPECT_NEAR(s.far_share, 0.1, 1e-12);
  EXPECT_NEAR(s.heading_p95_rad, 0.0, 1e-12);  // one node of 20 turned: beyond the 95th
  EXPECT_EQ(SummarizeMapNodeErrors({}).nodes, 0);
}

}  // namespace
}  // namespace meander::eval
