#pragma once
// What is valid for the robot's body on its own belief map (STYLE.md: OMPL's split — this is the
// StateValidityChecker part): the disk of the robot, inflated by a margin, must lie over cells the
// robot KNOWS are free. Unknown space is as bad as an obstacle: a transit path never gambles on
// space no range beam has seen (issue 5: "only known-free space").
//
// Conservative by construction: the clearance of a point is taken from its cell's centre to the
// centres of the nearest non-free cells, less one cell diagonal (the point may sit anywhere in its
// cell, the obstacle anywhere in its square). Const and thread-safe after construction.

#include <Eigen/Core>
#include <vector>

#include "meander/occupancy/grid_2d.hpp"

namespace meander::planner {

class FootprintChecker {
 public:
  // radius [m]: the robot body (§5.1: 0.165 m).
  FootprintChecker(const occupancy::OccupancyGrid2D& belief, double radius);

  const occupancy::GridGeometry& geometry() const { return geometry_; }
  double radius() const { return radius_; }

  // A lower bound of the distance [m] from p to the nearest non-free (occupied or unknown) space;
  // 0 outside the grid.
  double Clearance(const Eigen::Vector2d& p) const;
  // The body disk plus margin lies over known-free space.
  bool IsValid(const Eigen::Vector2d& p, double margin) const { return Clearance(p) >= radius_ + margin; }
  // Every cell the segment passes through is valid (exact traversal; a piece of a valid segment
  // is valid).
  bool IsSegmentValid(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double margin) const;

  // Exact: the disk of radius + margin overlaps no non-free cell's square (nor leaves the grid).
  // Slower (it visits every cell under the disk); for the few points near start and goal that
  // the conservative test rejects although the body fits.
  bool IsValidExact(const Eigen::Vector2d& p, double margin) const;
  bool IsSegmentValidExact(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double margin) const;

 private:
  occupancy::GridGeometry geometry_;
  double radius_;
  std::vector<float> clearance_;  // per cell, already reduced by the cell diagonal
  std::vector<uint8_t> blocked_;  // per cell: not known free
};

}  // namespace meander::planner
