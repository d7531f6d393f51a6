#include "meander/planner/cell_tour.hpp"

#include <vector>

#include "meander/planner/mode_tour.hpp"

namespace meander::planner {
namespace {
constexpr double kInf = GridWays::kUnreachable;
constexpr size_t kNone = GridWays::kNoCell;
}  // namespace

CellTour PlanCellTour(GridWays& ways, const std::vector<BoustrophedonCell>& cells, const Eigen::Vector2d& start,
                      const Eigen::Vector2d& end, const std::function<void(double)>& progress,
                      const std::function<double(size_t cell, int corner)>& entry_cost) {
  std::vector<size_t> items;
  for (size_t c = 0; c < cells.size(); ++c)
    if (!cells[c].lanes.empty()) items.push_back(c);
  const size_t n = items.size(), states = 4 * n;
  std::vector<size_t> entry_cell(states), exit_cell(states);
  for (size_t i = 0; i < n; ++i) {
    for (int m = 0; m < 4; ++m) {
      const auto seq = DrivenLanes(cells[items[i]], m);
      entry_cell[i * 4 + size_t(m)] = ways.CellAt(seq.front().first);
      exit_cell[i * 4 + size_t(m)] = ways.CellAt(seq.back().second);
    }
  }
  // dist[e][x]: from exit state e (then the start, row `states`) to entry state x; home[e] from
  // exit state e to the end (ways are symmetric: a search from the end gives it).
  std::vector<std::vector<double>> dist(states + 1, std::vector<double>(states, kInf));
  std::vector<double> home(states, kInf);
  auto fill = [&](size_t row, size_t from) {
    if (from == kNone) return;
    ways.Search(from);
    for (size_t x = 0; x < states; ++x)
      if (entry_cell[x] != kNone) dist[row][x] = ways.Dist(entry_cell[x]);
  };
  auto fill_home = [&](size_t from) {
    if (from == kNone) return;
    ways.Search(from);
    for (size_t x = 0; x < states; ++x)
      if (exit_cell[x] != kNone) home[x] = ways.Dist(exit_cell[x]);
  };
  // One search when start and end are the same cell (the ideal run: dock to dock).
  // A start or end off the allowed centres (a dock closer to its wall than the mask allows) is
  // taken at the nearest allowed one within half a metre.
  auto anchor = [&](const Eigen::Vector2d& p) {
    const size_t c = ways.CellAt(p);
    return c != kNone ? c : ways.NearestFree(p, 0.5);
  };
  const size_t start_cell = anchor(start), end_cell = anchor(end);
  if (start_cell == end_cell && start_cell != kNone) {
    ways.Search(start_cell);
    for (size_t x = 0; x < states; ++x) {
      if (entry_cell[x] != kNone) dist[states][x] = ways.Dist(entry_cell[x]);
      if (exit_cell[x] != kNone) home[x] = ways.Dist(exit_cell[x]);
    }
  } else {
    fill(states, start_cell);
    fill_home(end_cell);
  }
  for (size_t e = 0; e < states; ++e) {
    // Exits of one cell often share a corner: search each corner once.
    size_t same = e;
    for (size_t f = e - e % 4; f < e; ++f)
      if (exit_cell[f] == exit_cell[e]) same = f;
    if (same != e) dist[e] = dist[same];
    else fill(e, exit_cell[e]);
    if (progress) progress(double(e + 1) / double(states));
  }
  std::vector<size_t> reach;
  for (size_t i = 0; i < n; ++i) {
    bool any = false;
    for (int m = 0; m < 4; ++m) any = any || dist[states][i * 4 + size_t(m)] < kInf;
    if (any) reach.push_back(i);
  }
  if (entry_cost) {
    for (size_t x = 0; x < states; ++x) {
      const double extra = entry_cost(items[x / 4], int(x % 4));
      for (size_t row = 0; row <= states; ++row)
        if (dist[row][x] < kInf) dist[row][x] += extra;
    }
  }
  constexpr double kNoWay = 1e9;  // [m] between cells no way joins: keeps the sums finite
  auto finite = [](double v) { return v < kInf ? v : kNoWay; };
  ModeTourProblem problem;
  problem.items = int(reach.size());
  problem.modes = 4;
  problem.start_cost = [&](int i, int m) { return finite(dist[states][reach[size_t(i)] * 4 + size_t(m)]); };
  problem.cost = [&](int i, int mi, int j, int mj) {
    return finite(dist[reach[size_t(i)] * 4 + size_t(mi)][reach[size_t(j)] * 4 + size_t(mj)]);
  };
  problem.end_cost = [&](int i, int m) { return finite(home[reach[size_t(i)] * 4 + size_t(m)]); };
  const ModeTour tour = SolveModeTour(problem);
  CellTour out;
  out.length_m = tour.cost;
  out.greedy_length_m = tour.greedy_cost;
  for (const ModeTourStep& st : tour.steps) out.steps.push_back({items[reach[size_t(st.item)]], st.mode});
  return out;
}

}  // namespace meander::planner
