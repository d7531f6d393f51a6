#include "meander/planner/boustrophedon_cells.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace meander::planner {
namespace {

struct LaneInterval {
  int j0 = 0, j1 = 0;  // inclusive sample range along the line
  int cell = -1;
};

void AddNeighbour(std::vector<int>& list, int cell) {
  if (std::find(list.begin(), list.end(), cell) == list.end()) list.push_back(cell);
}

// Where an extra lane is wanted, at one sample along the lines.
struct Request {
  int kind = 0;    // 0: a strip below the lane it belongs to, 1: above it, 2: a pocket between lines
  int owner = -1;  // kinds 0, 1: the global lane (line m, interval) as m * 65536 + index; 2: line m below
  int j = 0, k = 0;
};

}  // namespace

std::vector<BoustrophedonCell> DecomposeBoustrophedon(const occupancy::GridGeometry& g, const std::vector<uint8_t>& free,
                                                      double direction, const BoustrophedonOptions& o) {
  const Eigen::Vector2d u(std::cos(direction), std::sin(direction)), n(-std::sin(direction), std::cos(direction));
  double smin = std::numeric_limits<double>::infinity(), smax = -smin, tmin = smin, tmax = -smin;
  for (size_t i = 0; i < g.size() && i < free.size(); ++i) {
    if (!free[i]) continue;
    const Eigen::Vector2d p = g.CellCenter(i);
    smin = std::min(smin, p.dot(n)), smax = std::max(smax, p.dot(n));
    tmin = std::min(tmin, p.dot(u)), tmax = std::max(tmax, p.dot(u));
  }
  if (!(smin <= smax)) return {};
  // Fine lines and samples one cell apart from the extreme free centres (for a sweep in the
  // grid's axes the samples are the cell centres themselves).
  const double h = g.resolution;
  const int lines = int(std::floor((smax - smin) / h + 1e-6)) + 1;
  const int samples = int(std::floor((tmax - tmin) / h + 1e-6)) + 1;
  auto point = [&](int k, int j) -> Eigen::Vector2d { return (smin + k * h) * n + (tmin + j * h) * u; };
  std::vector<uint8_t> sample_free(size_t(lines) * size_t(samples), 0);
  for (int k = 0; k < lines; ++k) {
    for (int j = 0; j < samples; ++j) {
      const Eigen::Vector2d p = point(k, j);
      int c = 0, r = 0;
      g.CellOf(p.x(), p.y(), &c, &r);
      sample_free[size_t(k) * size_t(samples) + size_t(j)] = g.Contains(c, r) && free[g.Index(c, r)] != 0;
    }
  }
  auto is_free = [&](int k, int j) {
    return k >= 0 && k < lines && j >= 0 && j < samples && sample_free[size_t(k) * size_t(samples) + size_t(j)];
  };
  auto intervals_on = [&](int k) {
    std::vector<LaneInterval> out;
    for (int j = 0; j < samples;) {
      if (!is_free(k, j)) {
        ++j;
        continue;
      }
      LaneInterval iv;
      iv.j0 = j;
      while (j < samples && is_free(k, j)) ++j;
      iv.j1 = j - 1;
      out.push_back(iv);
    }
    return out;
  };

  // The lanes' lines: a lane distance apart from the first free line.
  const double d = o.lane_distance;
  std::vector<int> line_k;
  for (int m = 0;; ++m) {
    const int k = int(std::lround(m * d / h));
    if (k >= lines) break;
    if (line_k.empty() || line_k.back() != k) line_k.push_back(k);
  }
  const int line_count = int(line_k.size());
  std::vector<std::vector<LaneInterval>> lanes(static_cast<size_t>(line_count));
  for (int m = 0; m < line_count; ++m) lanes[size_t(m)] = intervals_on(line_k[size_t(m)]);

  // Two lanes on neighbouring lines are joined when the robot can step straight across from one
  // to the other somewhere along both.
  auto joined = [&](int m, const LaneInterval& a, const LaneInterval& b) {
    for (int j = std::max(a.j0, b.j0); j <= std::min(a.j1, b.j1); ++j) {
      bool clear = true;
      for (int k = line_k[size_t(m)]; k <= line_k[size_t(m) + 1] && clear; ++k) clear = is_free(k, j);
      if (clear) return true;
    }
    return false;
  };
  // A cell goes on across a line when its lane joins exactly one lane there and that one joins
  // only it; every split or merge starts new cells.
  std::vector<BoustrophedonCell> cells;
  for (int m = 0; m < line_count; ++m) {
    std::vector<LaneInterval>& cur = lanes[size_t(m)];
    for (LaneInterval& b : cur) {
      int joins = 0, only = -1;
      if (m > 0) {
        const std::vector<LaneInterval>& prev = lanes[size_t(m) - 1];
        for (size_t a = 0; a < prev.size(); ++a)
          if (joined(m - 1, prev[a], b)) ++joins, only = int(a);
        if (joins == 1) {
          int back = 0;
          for (const LaneInterval& other : cur) back += joined(m - 1, prev[size_t(only)], other);
          if (back == 1) b.cell = prev[size_t(only)].cell;
        }
        for (const LaneInterval& a : prev) {
          if (b.cell >= 0 && a.cell == b.cell) continue;
          if (!joined(m - 1, a, b)) continue;
          if (b.cell < 0) {
            b.cell = int(cells.size());
            cells.emplace_back();
          }
          AddNeighbour(cells[size_t(b.cell)].neighbours, a.cell);
          AddNeighbour(cells[size_t(a.cell)].neighbours, b.cell);
        }
      }
      if (b.cell < 0) {
        b.cell = int(cells.size());
        cells.emplace_back();
      }
      const int k = line_k[size_t(m)];
      cells[size_t(b.cell)].lanes.push_back({point(k, b.j0), point(k, b.j1), smin + k * h});
    }
  }

  // Extra lanes: along each sample's run of free lines across, the strip a lane leaves between
  // itself and the run's end (an obstacle beside it), or the whole run where no lane crosses it.
  auto lane_at = [&](int m, int j) {
    const std::vector<LaneInterval>& on = lanes[size_t(m)];
    for (size_t i = 0; i < on.size(); ++i)
      if (on[i].j0 <= j && j <= on[i].j1) return int(i);
    return -1;
  };
  const int strip = int(std::ceil(o.edge_strip / h - 1e-6));
  std::vector<Request> requests;
  for (int j = 0; j < samples; ++j) {
    for (int k = 0; k < lines;) {
      if (!is_free(k, j)) {
        ++k;
        continue;
      }
      const int ka = k;
      while (k < lines && is_free(k, j)) ++k;
      const int kb = k - 1;
      const auto first = std::lower_bound(line_k.begin(), line_k.end(), ka);
      const auto past = std::upper_bound(line_k.begin(), line_k.end(), kb);
      if (first != past) {
        const int m_bot = int(first - line_k.begin()), m_top = int(past - line_k.begin()) - 1;
        if (line_k[size_t(m_bot)] - ka >= strip)
          requests.push_back({0, m_bot * 65536 + lane_at(m_bot, j), j, ka});
        if (kb - line_k[size_t(m_top)] >= strip)
          requests.push_back({1, m_top * 65536 + lane_at(m_top, j), j, kb});
      } else {
        const int below = int(first - line_k.begin()) - 1;
        if (kb - ka < strip) {
          requests.push_back({2, below, j, (ka + kb) / 2});
        } else {
          requests.push_back({2, below, j, ka});
          requests.push_back({2, below, j, kb});
        }
      }
    }
  }
  std::stable_sort(requests.begin(), requests.end(), [](const Request& a, const Request& b) {
    return std::tie(a.kind, a.owner, a.k, a.j) < std::tie(b.kind, b.owner, b.k, b.j);
  });
  // Requests of one owner at neighbouring samples and nearly the same line make one lane, on the
  // line free at all of them (the innermost); split wherever that line is blocked.
  const int min_samples = std::max(1, int(std::ceil(o.edge_min_length / h - 1e-6)) + 1);
  auto emit = [&](const Request& head, int line, int j0, int j1) {
    for (int j = j0; j <= j1;) {
      if (!is_free(line, j)) {
        ++j;
        continue;
      }
      const int a = j;
      while (j <= j1 && is_free(line, j)) ++j;
      if (j - a < min_samples) continue;
      int cell = -1;
      if (head.kind != 2) {
        const int m = head.owner / 65536, i = head.owner % 65536;
        if (i >= 0) cell = lanes[size_t(m)][size_t(i)].cell;
      }
      if (cell < 0) {
        cell = int(cells.size());
        cells.emplace_back();
      }
      cells[size_t(cell)].lanes.push_back({point(line, a), point(line, j - 1), smin + line * h});
    }
  };
  std::vector<uint8_t> used(requests.size(), 0);
  for (size_t s = 0; s < requests.size(); ++s) {
    if (used[s]) continue;
    // Grow along the samples from s: same kind and owner, the next sample, a line within 2 cells.
    const Request head = requests[s];
    used[s] = 1;
    int line = head.k, j0 = head.j, j1 = head.j;
    bool grew = true;
    while (grew) {
      grew = false;
      for (size_t t = s + 1; t < requests.size(); ++t) {
        const Request& r = requests[t];
        if (r.kind != head.kind || r.owner != head.owner) break;
        if (used[t] || r.j != j1 + 1 || std::abs(r.k - line) > 2) continue;
        used[t] = 1;
        j1 = r.j;
        line = head.kind == 0 ? std::max(line, r.k) : std::min(line, r.k);
        grew = true;
      }
    }
    emit(head, line, j0, j1);
  }
  for (BoustrophedonCell& c : cells)
    std::stable_sort(c.lanes.begin(), c.lanes.end(),
                     [](const SweepLane& a, const SweepLane& b) { return a.offset < b.offset; });
  // A pocket lane made its own cell may be empty after the length filter; drop none (indices
  // are neighbours' references), the caller skips cells without lanes.
  return cells;
}

std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> DrivenLanes(const BoustrophedonCell& c, int corner) {
  const bool reverse = corner & 1, flip = corner & 2;
  const size_t m = c.lanes.size();
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> seq;
  for (size_t idx = 0; idx < m; ++idx) {
    const SweepLane& lane = c.lanes[reverse ? m - 1 - idx : idx];
    std::pair<Eigen::Vector2d, Eigen::Vector2d> ab = flip ? std::pair{lane.b, lane.a} : std::pair{lane.a, lane.b};
    if (idx > 0 && (ab.second - seq.back().second).norm() < (ab.first - seq.back().second).norm())
      std::swap(ab.first, ab.second);
    seq.push_back(ab);
  }
  return seq;
}

}  // namespace meander::planner
