#include "meander/control/front_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "meander/core/angles.hpp"

namespace meander::control {

double FrontClearance(const RangeScan& scan, double body_radius, double lateral_margin) {
  double clearance = std::numeric_limits<double>::infinity();
  for (const RangeReading& r : scan.readings) {
    const double b = WrapAngle(r.bearing);
    if (!r.hit || std::abs(b) > DegToRad(40.0)) continue;
    if (r.range * std::abs(std::sin(b)) > body_radius + lateral_margin) continue;
    clearance = std::min(clearance, r.range * std::cos(b) - body_radius);
  }
  return clearance;
}

}  // namespace meander::control
