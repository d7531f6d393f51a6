#pragma once
// What the suction port swept (DESIGN.md §5): a segment of width w_port across the robot through
// its centre. A cell is cleaned in a step when the area the segment sweeps between two consecutive
// poses covers the cell's centre. Counts are PASSES: a pass is a maximal run of consecutive steps
// covering the cell, so a cell is counted once while the port slides over it and again when the
// robot comes back.
//
// The same code serves both sides: fed with the true poses (evaluation, world side) it is what the
// floor saw; fed with the estimated poses (robot side) it is the robot's belief of what it cleaned.

#include <cstdint>
#include <vector>

#include "meander/core/pose2.hpp"
#include "meander/occupancy/grid_2d.hpp"

namespace meander::occupancy {

class PortCoverage {
 public:
  // port_width [m] (DESIGN.md §5: 0.3 m, the lane distance).
  PortCoverage(const GridGeometry& geometry, double port_width);

  // Appends the next pose of the trajectory; the sweep from the previous pose is one step.
  void AddPose(const Pose2& pose);
  // Ends the trajectory: the next AddPose starts afresh without sweeping across the gap.
  void Break() { has_last_ = false; }

  const GridGeometry& geometry() const { return geometry_; }
  double port_width() const { return port_width_; }
  // Passes per cell (saturating at 65535).
  const std::vector<uint16_t>& passes() const { return passes_; }
  uint16_t PassesAt(const Eigen::Vector2d& p) const;
  // Share [0, 1] of the strip of the given width [m] along the segment a-b that has >= 1 pass.
  double CleanedShare(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width) const;
  size_t CleanedCells() const { return cleaned_cells_; }    // cells with >= 1 pass
  size_t RepeatedCells() const { return repeated_cells_; }  // cells with >= 2 passes
  double CleanedArea() const { return CleanedCells() * geometry_.cell_area(); }  // [m^2]
  // Share of cleaned cells covered in two or more separate passes (0 when nothing is cleaned).
  double RepeatedShare() const;
  int64_t steps() const { return step_; }

 private:
  void SweepQuad(const Eigen::Vector2d& a1, const Eigen::Vector2d& b1, const Eigen::Vector2d& b2,
                 const Eigen::Vector2d& a2);
  void Touch(size_t cell);

  GridGeometry geometry_;
  double port_width_;
  std::vector<uint16_t> passes_;
  std::vector<int64_t> last_step_;  // step that last covered the cell, -2 = never
  int64_t step_ = 0;
  size_t cleaned_cells_ = 0, repeated_cells_ = 0;
  bool has_last_ = false;
  Pose2 last_;
};

}  // namespace meander::occupancy
