#pragma once
// Differential-drive kinematics (paper §5.1, Siegwart & Nourbakhsh §5.2.4): the exact motion of
// a body whose wheels cover ds_left and ds_right at constant speed within one cycle — a circular
// arc (a straight segment when the two are equal, a turn on the spot when they are opposite).
// World side: the simulator moves the TRUE pose with it; the filter has its own prediction.

#include "meander/core/pose2.hpp"

namespace meander::sim {

// The pose after the wheels covered ds_left, ds_right [m]; axle = distance between the wheels [m].
Pose2 IntegrateArc(const Pose2& pose, double ds_left, double ds_right, double axle);

}  // namespace meander::sim
