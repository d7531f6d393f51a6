#pragma once
// Rooms of the robot's own belief map, for a planner that finishes one room before it leaves it
// (issue 5: "plans with several rooms connected by doors are covered room by room").
//
// A room is a basin of the known-free floor's clearance (the distance to the nearest cell that is
// not known free): the floor is flooded from its most open cells down, and where two basins meet,
// the passage between them is a door when its clearance is small against the more open of the
// two basins' peaks. A door 0.8 m wide has clearance 0.4 m; the middle of a 3 m room, 1.5 m. A
// door-width rule alone does not work: HouseExpo 3a97... has doors wider than 1.1 m between rooms
// 3-4 m across (docs/RESULTS.md, session 28), while furniture narrows passages inside a room to
// less. Basins smaller than min_room_area at the moment they meet another are nooks of it (a
// corner between a wardrobe and a wall), and join it.
//
// Robot side: it reads only the belief grid. Pure function.

#include <Eigen/Core>
#include <vector>

#include "meander/occupancy/grid_2d.hpp"

namespace meander::planner {

struct RoomSegmentationOptions {
  // Two basins meeting at a passage of clearance s stay apart when s < saddle_ratio x the larger
  // of their peak clearances (a door 0.8 m wide between a 3 m room and a 1.2 m hall: 0.4 against
  // 1.5).
  double saddle_ratio = 0.6;
  // [m^2] a basin smaller than this, counted over its cells more open than the passage where it
  // meets another, joins that one.
  double min_room_area = 1.0;

  template <class V>
  void Visit(V& v) {
    v("saddle_ratio", saddle_ratio, 0.0, 1.0, "a passage is a door when its clearance is below this share of the larger room's peak clearance (0.6)");
    v("min_room_area", min_room_area, 0.0, 1000.0, "smaller basins join the room they meet [m^2] (1)");
  }
};

struct RoomMap {
  occupancy::GridGeometry geometry;
  std::vector<int> label;  // per cell: room 0, 1, ... for known-free cells, -1 for the rest
  int rooms = 0;

  // The room of the cell containing p; -1 outside the grid or off the known-free floor.
  int RoomAt(const Eigen::Vector2d& p) const {
    int c = 0, r = 0;
    geometry.CellOf(p.x(), p.y(), &c, &r);
    return geometry.Contains(c, r) ? label[geometry.Index(c, r)] : -1;
  }
};

// Rooms are numbered in the order of their most open cell (the most open room is 0); equal
// clearances in cell order, so that the same grid gives the same rooms.
RoomMap SegmentRooms(const occupancy::OccupancyGrid2D& belief, const RoomSegmentationOptions& options = {});

}  // namespace meander::planner
