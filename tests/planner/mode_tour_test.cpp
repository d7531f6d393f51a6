#include "meander/planner/mode_tour.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace meander::planner {
namespace {

// Segments on a line, item i from x = 2i to 2i + 1; mode 0 enters at the left end and leaves at
// the right, mode 1 the other way round. From 0 and back to 0.
struct Segments {
  std::vector<int> position;  // item i lies at 2 * position[i]
  double Enter(int i, int m) const { return 2.0 * position[size_t(i)] + (m == 0 ? 0.0 : 1.0); }
  double Leave(int i, int m) const { return 2.0 * position[size_t(i)] + (m == 0 ? 1.0 : 0.0); }
  ModeTourProblem Problem() const {
    ModeTourProblem p;
    p.items = int(position.size());
    p.modes = 2;
    p.start_cost = [this](int i, int m) { return std::abs(Enter(i, m)); };
    p.cost = [this](int i, int mi, int j, int mj) { return std::abs(Enter(j, mj) - Leave(i, mi)); };
    p.end_cost = [this](int i, int m) { return std::abs(Leave(i, m)); };
    return p;
  }
};

TEST(ModeTour, SegmentsOnALineAreVisitedOutAndBackAtTheLeastCost) {
  // Out along the line and back: twice the far end (x = 11) less the six segments driven, whatever
  // the shuffled numbering; each segment is entered at its end nearer the way it is driven.
  Segments s{{3, 0, 5, 1, 4, 2}};
  const ModeTour t = SolveModeTour(s.Problem());
  ASSERT_EQ(t.steps.size(), 6u);
  EXPECT_NEAR(t.cost, 2.0 * 11.0 - 6.0, 1e-9);
  std::vector<int> seen(6, 0);
  for (const ModeTourStep& st : t.steps) ++seen[size_t(st.item)];
  for (int k : seen) EXPECT_EQ(k, 1);
}

TEST(ModeTour, TheMovesImproveABadNearestNeighbourOrder) {
  // Points on a line either side of the start, one mode: nearest-first zig-zags 0, 1, 3, -1.5,
  // -4.5, 9 and back (33); out to 9 and back to -4.5 then home is 27.
  const std::vector<double> x = {1.0, -1.5, 3.0, -4.5, 9.0};
  ModeTourProblem p;
  p.items = int(x.size());
  p.modes = 1;
  p.start_cost = [&](int i, int) { return std::abs(x[size_t(i)]); };
  p.cost = [&](int i, int, int j, int) { return std::abs(x[size_t(j)] - x[size_t(i)]); };
  p.end_cost = [&](int i, int) { return std::abs(x[size_t(i)]); };
  const ModeTour t = SolveModeTour(p);
  EXPECT_NEAR(t.greedy_cost, 33.0, 1e-9);
  EXPECT_NEAR(t.cost, 27.0, 1e-9);
}

TEST(ModeTour, WithoutABudgetTheNearestNeighbourOrderIsKept) {
  Segments s{{2, 0, 1}};
  ModeTourOptions o;
  o.max_evaluations = 0;
  const ModeTour t = SolveModeTour(s.Problem(), o);
  EXPECT_NEAR(t.cost, t.greedy_cost, 1e-12);
  ASSERT_EQ(t.steps.size(), 3u);
  EXPECT_EQ(t.steps[0].item, 1);  // at 0, the nearest
}

}  // namespace
}  // namespace meander::planner
