#pragma once
// How far the body can drive straight on, from the range beams alone (robot side): lanes end and
// the wall follower turns at corners by it.

#include "meander/core/sensor_data.hpp"

namespace meander::control {

// Of the beams within ±40° of the heading whose hit lies in the body's path (lateral offset at
// most body_radius + lateral_margin), the least free distance ahead of the body's front [m];
// +infinity when none hits there.
double FrontClearance(const RangeScan& scan, double body_radius, double lateral_margin);

}  // namespace meander::control
