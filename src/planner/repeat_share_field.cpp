#include "meander/planner/repeat_share_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace meander::planner {

std::vector<float> OncePassedShare(const occupancy::GridGeometry& planning, const occupancy::PortCoverage& cleaned,
                                   double port_width, bool uncleaned_too) {
  const int w = planning.width, h = planning.height;
  std::vector<float> share(planning.size(), 0.0f);
  if (w <= 0 || h <= 0) return share;
  // Summed-area table of the once-passed indicator, (w+1) x (h+1) with a zero border.
  const size_t stride = size_t(w) + 1;
  std::vector<int32_t> sum(stride * (size_t(h) + 1), 0);
  for (int r = 0; r < h; ++r) {
    int32_t row = 0;
    for (int c = 0; c < w; ++c) {
      const uint16_t passes = cleaned.PassesAt(planning.CellCenter(c, r));
      row += passes == 1 || (uncleaned_too && passes == 0) ? 1 : 0;
      sum[size_t(r + 1) * stride + size_t(c + 1)] = sum[size_t(r) * stride + size_t(c + 1)] + row;
    }
  }
  const int k = std::max(0, int(std::lround(0.5 * port_width / planning.resolution)));
  for (int r = 0; r < h; ++r) {
    const int r0 = std::max(0, r - k), r1 = std::min(h, r + k + 1);
    for (int c = 0; c < w; ++c) {
      const int c0 = std::max(0, c - k), c1 = std::min(w, c + k + 1);
      const int32_t n = sum[size_t(r1) * stride + size_t(c1)] - sum[size_t(r0) * stride + size_t(c1)] -
                        sum[size_t(r1) * stride + size_t(c0)] + sum[size_t(r0) * stride + size_t(c0)];
      // Cells beyond the grid count as not once-passed: the window's full area is the denominator.
      share[planning.Index(c, r)] = float(n) / float((2 * k + 1) * (2 * k + 1));
    }
  }
  return share;
}

}  // namespace meander::planner
