#pragma once
// The world side's memory of every camera capture: capture id -> true pose and time. The robot
// side only ever holds the id (inside a homing::View); the homing noise model (§5.4) and the
// evaluation (§7) look the truth up here.

#include <cstdint>
#include <vector>

#include "meander/core/pose2.hpp"
#include "meander/core/sensor_data.hpp"

namespace meander::sim {

struct CaptureRecord {
  int64_t capture_id = -1;
  SimTime stamp = 0.0;
  Pose2 true_pose;
};

class CaptureLog {
 public:
  // Records a capture and returns its id (0, 1, 2, ... in capture order).
  int64_t Add(SimTime stamp, const Pose2& true_pose);
  // The record of an id. Throws std::out_of_range for an unknown id (a wiring bug, not input).
  const CaptureRecord& Get(int64_t capture_id) const;
  size_t size() const { return records_.size(); }

 private:
  std::vector<CaptureRecord> records_;
};

}  // namespace meander::sim
