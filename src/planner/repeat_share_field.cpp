#include "meander/planner/repeat_share_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "meander/occupancy/summed_area.hpp"

namespace meander::planner {

std::vector<float> OncePassedShare(const occupancy::GridGeometry& planning, const occupancy::PortCoverage& cleaned,
                                   double port_width, bool uncleaned_too) {
  const int w = planning.width, h = planning.height;
  std::vector<float> share(planning.size(), 0.0f);
  if (w <= 0 || h <= 0) return share;
  const occupancy::SummedArea once(planning, [&](int c, int r) {
    const uint16_t passes = cleaned.PassesAt(planning.CellCenter(c, r));
    return passes == 1 || (uncleaned_too && passes == 0);
  });
  const int k = std::max(0, int(std::lround(0.5 * port_width / planning.resolution)));
  for (int r = 0; r < h; ++r) {
    const int r0 = std::max(0, r - k), r1 = std::min(h, r + k + 1);
    for (int c = 0; c < w; ++c) {
      const int c0 = std::max(0, c - k), c1 = std::min(w, c + k + 1);
      const int32_t n = once.Count(c0, r0, c1, r1);
      // Cells beyond the grid count as not once-passed: the window's full area is the denominator.
      share[planning.Index(c, r)] = float(n) / float((2 * k + 1) * (2 * k + 1));
    }
  }
  return share;
}

}  // namespace meander::planner
