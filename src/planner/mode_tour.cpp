#include "meander/planner/mode_tour.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace meander::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The cheapest modes for a fixed order, and that cost (Viterbi).
double BestModes(const ModeTourProblem& p, const std::vector<int>& order, std::vector<int>* modes) {
  const int n = int(order.size()), k = p.modes;
  if (n == 0) return 0.0;
  std::vector<double> f(size_t(n) * size_t(k), kInf);
  std::vector<int> back(size_t(n) * size_t(k), 0);
  for (int m = 0; m < k; ++m) f[size_t(m)] = p.start_cost(order[0], m);
  for (int i = 1; i < n; ++i) {
    for (int m = 0; m < k; ++m) {
      double best = kInf;
      int arg = 0;
      for (int q = 0; q < k; ++q) {
        const double v = f[size_t(i - 1) * size_t(k) + size_t(q)] + p.cost(order[size_t(i - 1)], q, order[size_t(i)], m);
        if (v < best) best = v, arg = q;
      }
      f[size_t(i) * size_t(k) + size_t(m)] = best;
      back[size_t(i) * size_t(k) + size_t(m)] = arg;
    }
  }
  double best = kInf;
  int arg = 0;
  for (int m = 0; m < k; ++m) {
    const double v = f[size_t(n - 1) * size_t(k) + size_t(m)] + p.end_cost(order[size_t(n - 1)], m);
    if (v < best) best = v, arg = m;
  }
  if (modes) {
    modes->assign(size_t(n), 0);
    for (int i = n - 1; i >= 0; --i) {
      (*modes)[size_t(i)] = arg;
      arg = back[size_t(i) * size_t(k) + size_t(arg)];
    }
  }
  return best;
}

}  // namespace

ModeTour SolveModeTour(const ModeTourProblem& p, const ModeTourOptions& o) {
  ModeTour tour;
  if (p.items <= 0) return tour;
  // Nearest neighbour: from where the last item was left, the cheapest (item, mode) next.
  std::vector<int> order;
  std::vector<uint8_t> used(size_t(p.items), 0);
  int last = -1, last_mode = 0;
  for (int step = 0; step < p.items; ++step) {
    double best = kInf;
    int arg = -1, arg_mode = 0;
    for (int i = 0; i < p.items; ++i) {
      if (used[size_t(i)]) continue;
      for (int m = 0; m < p.modes; ++m) {
        const double v = last < 0 ? p.start_cost(i, m) : p.cost(last, last_mode, i, m);
        if (v < best || arg < 0) best = v, arg = i, arg_mode = m;
      }
    }
    used[size_t(arg)] = 1;
    order.push_back(arg);
    last = arg, last_mode = arg_mode;
  }
  double cost = BestModes(p, order, nullptr);
  tour.greedy_cost = cost;
  // 2-opt (reverse a stretch) and Or-opt (move a stretch of 1-3 items elsewhere), first
  // improvement, until a whole round improves nothing or the budget is spent.
  long budget = o.max_evaluations;
  const int n = int(order.size());
  bool improved = true;
  std::vector<int> trial;
  while (improved && budget > 0) {
    improved = false;
    for (int i = 0; i + 1 < n && budget > 0; ++i) {
      for (int j = i + 1; j < n && budget > 0; ++j) {
        trial = order;
        std::reverse(trial.begin() + i, trial.begin() + j + 1);
        --budget;
        const double c = BestModes(p, trial, nullptr);
        if (c < cost - 1e-9) order.swap(trial), cost = c, improved = true;
      }
    }
    for (int len = 1; len <= 3; ++len) {
      for (int i = 0; i + len <= n && budget > 0; ++i) {
        for (int at = 0; at + len <= n && budget > 0; ++at) {
          if (at == i) continue;
          trial = order;
          std::vector<int> seg(trial.begin() + i, trial.begin() + i + len);
          trial.erase(trial.begin() + i, trial.begin() + i + len);
          trial.insert(trial.begin() + at, seg.begin(), seg.end());
          --budget;
          const double c = BestModes(p, trial, nullptr);
          if (c < cost - 1e-9) order.swap(trial), cost = c, improved = true;
        }
      }
    }
  }
  std::vector<int> modes;
  tour.cost = BestModes(p, order, &modes);
  for (size_t s = 0; s < order.size(); ++s) tour.steps.push_back({order[s], modes[s]});
  return tour;
}

}  // namespace meander::planner
