#pragma once
// How far the robot's estimate was from the truth during a cleaning run, over simulated time
// (world side: it reads the true pose). Coverage and the final error say THAT a run went wrong;
// the trace says WHEN and in which motion: a collapse of the particle filter shows as a step.
//
//   localization.png  two panels against simulated time: position error [m], heading error [rad],
//                     the background shaded by what the robot was doing (part, transit, sweep, edge)
//   localization.csv  time_s, position_error_m, heading_error_rad, motion, part, and both poses

#include <string>
#include <vector>

#include "meander/core/angles.hpp"
#include "meander/core/pose2.hpp"
#include "meander/io/canvas.hpp"

namespace meander::eval {

// An estimate further than this from the truth is "lost" [m]: the lane distance, beyond which a
// part's next lane cannot be placed beside the previous one and a transit aims at the wrong door.
constexpr double kLostPositionError = 0.3;
// A heading further off than this is "lost" [rad]: the lane controller steers the robot after the
// estimate, so beyond it lanes cross each other and scans go into the map turned (about 17°).
constexpr double kLostHeadingError = 0.3;

struct LocalizationSample {
  double time_s = 0.0;
  int stretch = 0;  // the motion: part id >= 0, or kTransitStretch, kSweepStretch, kEdgeStretch
  Pose2 truth, estimate;

  double PositionError() const { return estimate.DistanceTo(truth); }                  // [m]
  double HeadingError() const { return AngleDiff(estimate.theta, truth.theta); }      // [rad] estimate − truth, wrapped
};

struct LocalizationSummary {
  double mean_position_error_m = 0.0;
  double max_position_error_m = 0.0;
  double max_abs_heading_error_rad = 0.0;
  double lost_share = 0.0;         // share of the samples with position error > kLostPositionError
  double first_lost_time_s = -1.0; // time of the first such sample, −1 when none
  double heading_lost_share = 0.0;         // share of the samples with |heading error| > kLostHeadingError
  double first_heading_lost_time_s = -1.0; // time of the first such sample, −1 when none
};

// Samples are taken at a fixed interval, so shares of samples are shares of time.
LocalizationSummary SummarizeLocalization(const std::vector<LocalizationSample>& trace);

std::string LocalizationCsv(const std::vector<LocalizationSample>& trace);

// Throws std::invalid_argument on an empty trace.
io::Canvas DrawLocalizationError(const std::vector<LocalizationSample>& trace, const std::string& title);

}  // namespace meander::eval
