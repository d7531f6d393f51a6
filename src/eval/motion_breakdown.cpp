#include "meander/eval/motion_breakdown.hpp"

#include "meander/occupancy/port_coverage.hpp"

namespace meander::eval {
namespace {

int MotionIndex(int stretch_part) {
  if (stretch_part >= 0) return 0;
  if (stretch_part == kTransitStretch) return 1;
  if (stretch_part == kSweepStretch) return 2;
  return 3;  // kEdgeStretch
}

}  // namespace

std::vector<MotionShare> CoverageByMotion(const CleanableFloor& floor, const std::vector<PathStretch>& path,
                                          double port_width) {
  std::vector<MotionShare> out = {{"parts"}, {"transit"}, {"sweeps"}, {"edge_pass"}};
  for (size_t k = 0; k < out.size(); ++k) {
    occupancy::PortCoverage swept(floor.geometry, port_width);
    for (const PathStretch& s : path) {
      if (MotionIndex(s.part) != int(k)) continue;
      // Stretches of one motion are not joined across the motions between them.
      swept.Break();
      for (size_t i = 0; i < s.poses.size(); ++i) {
        swept.AddPose(s.poses[i]);
        if (i > 0) out[k].length_m += s.poses[i].DistanceTo(s.poses[i - 1]);
      }
    }
    const CoverageReport rep = EvaluateCoverage(floor, swept);
    out[k].cleaned_m2 = rep.cleaned_m2;
    out[k].repeated = rep.repeated;
  }
  return out;
}

}  // namespace meander::eval
