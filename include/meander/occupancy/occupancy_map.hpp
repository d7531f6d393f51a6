#pragma once
// The robot's range-sensor obstacle map (paper §10.1: "an obstacle map containing range-sensor
// measurements relative to each map node"; DESIGN.md §2 upper layer): an OctoMap octree updated
// from range readings at the ESTIMATED pose (the robot never knows its true pose), with a 2-D view
// of it for planning. OctoMap stays behind this header (STYLE.md: wrap libraries at the edges).
//
// Each beam is horizontal at the sensor height. A hit marks the voxels along the beam free and
// the end voxel occupied; a miss (nothing within the maximum range) marks the voxels up to the
// maximum range free. Within one scan an occupied voxel wins over a free one (OctoMap's
// insertPointCloud rule), so a beam grazing a wall does not erase it.

#include <memory>
#include <string>

#include "meander/core/pose2.hpp"
#include "meander/core/sensor_data.hpp"
#include "meander/occupancy/grid_2d.hpp"

namespace meander::occupancy {

struct OccupancyMapOptions {
  double resolution = 0.05;    // [m] voxel side; 0.05 m resolves a 0.7 m door into 14 cells
  double sensor_height = 0.05;  // [m] height of the range beams (the 0.1 m body's middle, §5.1)
  double max_range = 1.0;       // [m] a miss is free space up to here (§5.3: about 1 m)
  double prob_hit = 0.7;        // OctoMap's sensor model (its defaults)
  double prob_miss = 0.4;
  double clamp_min = 0.12;      // OctoMap's clamping thresholds (its defaults)
  double clamp_max = 0.97;
  double occupied_threshold = 0.5;  // probability above which a voxel counts as occupied

  template <class V>
  void Visit(V& v) {
    v("resolution", resolution, 0.01, 0.5, "octree voxel side [m] (0.05)");
    v("sensor_height", sensor_height, 0.0, 1.0, "height of the horizontal range beams [m] (0.05, §5.1 body 0.1 m)");
    v("max_range", max_range, 0.1, 20.0, "a miss is free space up to this range [m] (§5.3: about 1 m)");
    v("prob_hit", prob_hit, 0.51, 0.99, "hit probability of the sensor model (OctoMap default 0.7)");
    v("prob_miss", prob_miss, 0.01, 0.49, "miss probability of the sensor model (OctoMap default 0.4)");
    v("clamp_min", clamp_min, 0.001, 0.49, "lower clamping probability (OctoMap default 0.12)");
    v("clamp_max", clamp_max, 0.51, 0.999, "upper clamping probability (OctoMap default 0.97)");
    v("occupied_threshold", occupied_threshold, 0.01, 0.99, "probability above which a voxel is occupied (0.5)");
  }
};

// The 2-D view: which cells of a horizontal band count as free, occupied or unknown.
struct ProjectionOptions {
  double resolution = 0.05;  // [m] 2-D cell side
  double z_min = 0.0;        // [m] band of heights considered (the robot's body, §5.1)
  double z_max = 0.10;
  double margin = 0.5;       // [m] added around the octree's extent (unknown border)
};

struct OccupancyMapStats {
  size_t leaves = 0, occupied_leaves = 0, free_leaves = 0;
  size_t scans = 0, beams = 0;
};

class OccupancyMap {
 public:
  explicit OccupancyMap(const OccupancyMapOptions& options = {});
  ~OccupancyMap();
  OccupancyMap(const OccupancyMap&) = delete;
  OccupancyMap& operator=(const OccupancyMap&) = delete;
  OccupancyMap(OccupancyMap&&) noexcept;
  OccupancyMap& operator=(OccupancyMap&&) noexcept;

  const OccupancyMapOptions& options() const { return options_; }
  // An independent copy (the octree and its counts): a state to go back to, when what was
  // inserted since must be inserted again at other poses (the edge pass's loop closure).
  OccupancyMap Clone() const;

  // Integrates one scan taken at the estimated pose (readings are in the robot frame, ranges from
  // the robot centre).
  void InsertScan(const Pose2& estimated_pose, const RangeScan& scan);
  // The robot's body has been here, so the disk is free (it sensed no bumper): marks the voxels of
  // the band [0, sensor_height] whose centres lie within radius of the position as free for sure.
  void MarkTraversed(const Eigen::Vector2d& estimated_position, double radius);
  // The bumper fired: something the range beams missed (a table leg) touches the body here. Marks
  // the voxel of the band at this point as occupied for sure, so that the planner avoids it.
  void MarkContact(const Eigen::Vector2d& estimated_point);

  OccupancyGrid2D Project(const ProjectionOptions& options) const;
  // The same, on a given grid (for comparing with another map cell by cell).
  OccupancyGrid2D ProjectOnto(const GridGeometry& geometry, double z_min, double z_max) const;

  // Probability of the voxel at a point, or a negative value when unknown.
  double Probability(double x, double y, double z) const;

  OccupancyMapStats Stats() const;
  // OctoMap's compact binary format (.bt), written atomically.
  void SaveBinary(const std::string& path) const;
  std::string EncodeBinary() const;

 private:
  struct Impl;
  OccupancyMapOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace meander::occupancy
