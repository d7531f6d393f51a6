#pragma once
// The first lane along a wall is corrected by the side beams against a straight wall (§3.4). A
// wall that bends (an outer corner, a round or slanted piece of furniture) drags the estimate
// round with it: the corrections keep it "parallel" while the lane controller, steering toward
// the straight lane in the estimate, turns the body along the bend. The body may then circle an
// island while the estimate runs straight on (measured: aws_small_house, a dock chosen beside a
// block, 2π of true turn on lane 0 and the whole run lost). A straight wall needs corrections of
// the odometry's heading drift only; corrections that turn the estimate by much more within a
// short stretch mean the wall is not straight there.

#include <deque>

namespace meander::meander {

class WallBendDetector {
 public:
  // limit [rad]: largest net heading change the wall corrections may make within window [m] of
  // lane travel; limit 0 never reports a bend.
  WallBendDetector(double limit, double window) : limit_(limit), window_(window) {}

  // A wall correction at lane travel `travel` [m] (non-decreasing) that turned the estimate by
  // `turn` [rad]. Returns whether the wall bends: the turns within the last window add up to
  // more than the limit.
  bool Add(double travel, double turn);

  void Reset() { turns_.clear(); }

 private:
  struct Turn {
    double travel;
    double turn;
  };
  double limit_;
  double window_;
  std::deque<Turn> turns_;
};

}  // namespace meander::meander
