#include "meander/meander/wall_bend_detector.hpp"

#include <cmath>

namespace meander::meander {

bool WallBendDetector::Add(double travel, double turn) {
  if (!(limit_ > 0.0)) return false;
  turns_.push_back({travel, turn});
  while (!turns_.empty() && travel - turns_.front().travel > window_) turns_.pop_front();
  double sum = 0.0;
  for (const Turn& t : turns_) sum += t.turn;
  return std::abs(sum) > limit_;
}

}  // namespace meander::meander
