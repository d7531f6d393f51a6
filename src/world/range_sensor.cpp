#include "meander/world/range_sensor.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "meander/core/angles.hpp"
#include "meander/core/error.hpp"
#include "meander/world/grid_ray_caster.hpp"

namespace meander::world {

std::vector<double> RangeSensorOptions::BearingsRadians() const {
  std::vector<double> out;
  size_t pos = 0;
  const std::string& s = bearings_deg;
  while (pos <= s.size()) {
    size_t end = s.find(',', pos);
    if (end == std::string::npos) end = s.size();
    std::string item = s.substr(pos, end - pos);
    const size_t a = item.find_first_not_of(" \t"), b = item.find_last_not_of(" \t");
    item = a == std::string::npos ? std::string() : item.substr(a, b - a + 1);
    double deg = 0.0;
    const auto res = std::from_chars(item.data(), item.data() + item.size(), deg);
    if (item.empty() || res.ec != std::errc() || res.ptr != item.data() + item.size() || !(std::abs(deg) <= 360.0))
      throw InputError("", "range.bearings_deg",
                       "'" + item + "' is not a bearing in degrees in [-360, 360] (comma-separated list)");
    out.push_back(WrapAngle(DegToRad(deg)));
    pos = end + 1;
  }
  return out;
}

RangeScan ExpectedRanges(const FloorPlan& plan, const Pose2& pose, const RangeSensorOptions& options) {
  RangeScan scan;
  for (double bearing : options.BearingsRadians()) {
    const RayHit hit =
        CastRayAtHeight(plan, pose.position(), pose.theta + bearing, options.max_range, options.beam_height);
    scan.readings.push_back({bearing, hit.hit ? hit.distance : 0.0, hit.hit});
  }
  return scan;
}

RangeScan SimulateRangeScan(const FloorPlan& plan, const Pose2& true_pose, const RangeSensorOptions& options,
                            Rng& rng) {
  RangeScan scan = ExpectedRanges(plan, true_pose, options);
  for (RangeReading& r : scan.readings) {
    const double noise = rng.Normal(0.0, options.sigma);
    if (!r.hit) continue;
    // A reading cannot be negative; one pushed beyond the range is what a real sensor reports
    // as "nothing" (§5.3 gives the noise model only; the range limit is §10.1's).
    const double d = std::max(0.0, r.range + noise);
    if (d > options.max_range) {
      r.hit = false;
      r.range = 0.0;
    } else {
      r.range = d;
    }
  }
  return scan;
}

}  // namespace meander::world
