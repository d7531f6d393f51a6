#include "meander/sim/capture_log.hpp"

#include <stdexcept>
#include <string>

namespace meander::sim {

int64_t CaptureLog::Add(SimTime stamp, const Pose2& true_pose) {
  const int64_t id = static_cast<int64_t>(records_.size());
  records_.push_back({id, stamp, true_pose});
  return id;
}

const CaptureRecord& CaptureLog::Get(int64_t capture_id) const {
  if (capture_id < 0 || capture_id >= static_cast<int64_t>(records_.size()))
    throw std::out_of_range("CaptureLog: unknown capture id " + std::to_string(capture_id));
  return records_[static_cast<size_t>(capture_id)];
}

}  // namespace meander::sim
