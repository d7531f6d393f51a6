#include "meander/planner/uncleaned_slivers.hpp"

#include <cmath>

namespace meander::planner {
namespace {

// Erosion (min) or dilation (max) of a 0/1 mask by an n × n square, the square's cells
// [-lo, n-1-lo] about the cell: separable, a row pass then a column pass.
std::vector<uint8_t> SquareFilter(const std::vector<uint8_t>& in, int width, int height, int n, bool erode) {
  const int lo = (n - 1) / 2, hi = n - 1 - lo;
  // Dilation is erosion's mirror: the square reflected about the cell.
  const int a = erode ? lo : hi, b = erode ? hi : lo;
  auto pass = [&](const std::vector<uint8_t>& src, bool rows) {
    std::vector<uint8_t> dst(src.size());
    for (int r = 0; r < height; ++r)
      for (int c = 0; c < width; ++c) {
        uint8_t v = erode ? 1 : 0;
        for (int k = -a; k <= b; ++k) {
          const int cc = rows ? c + k : c, rr = rows ? r : r + k;
          // Outside the grid counts as not uncleaned: the belief ends there.
          const uint8_t s = (cc < 0 || rr < 0 || cc >= width || rr >= height) ? 0 : src[size_t(rr) * width + cc];
          if (erode ? s == 0 : s != 0) {
            v = erode ? 0 : 1;
            break;
          }
        }
        dst[size_t(r) * width + c] = v;
      }
    return dst;
  };
  return pass(pass(in, true), false);
}

}  // namespace

std::vector<uint8_t> UncleanedSlivers(const occupancy::OccupancyGrid2D& belief, const occupancy::PortCoverage& cleaned,
                                      double min_width) {
  const occupancy::GridGeometry& g = belief.geometry;
  std::vector<uint8_t> slivers(g.size(), 0);
  const int n = int(std::lround(min_width / g.resolution));
  if (n < 2) return slivers;
  std::vector<uint8_t> uncleaned(g.size(), 0);
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) {
      const size_t i = g.Index(c, r);
      uncleaned[i] = belief.cells[i] != occupancy::CellState::kOccupied && cleaned.PassesAt(g.CellCenter(c, r)) == 0;
    }
  const std::vector<uint8_t> opened =
      SquareFilter(SquareFilter(uncleaned, g.width, g.height, n, true), g.width, g.height, n, false);
  for (size_t i = 0; i < g.size(); ++i) slivers[i] = uncleaned[i] && !opened[i];
  return slivers;
}

}  // namespace meander::planner
