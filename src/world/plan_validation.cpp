#include "meander/world/plan_validation.hpp"

#include <cmath>
#include <sstream>

#include "meander/core/error.hpp"
#include "meander/world/floor_plan_builder.hpp"

namespace meander::world {

void RequireFreeSpace(const FloorPlan& plan, const std::string& file, const std::string& field) {
  if (CountFreeCells(plan) == 0)
    throw InputError(file, field,
                     "no free space: every cell is occupied or unknown (check negate, occupied_thresh, "
                     "free_thresh, or --free-above)");
}

void ValidateDock(const FloorPlan& plan, const Pose2& dock, const std::string& file,
                  const PlanValidationOptions& options) {
  const GridGeometry& g = plan.grid;
  std::ostringstream where;
  where << "[" << dock.x << ", " << dock.y << ", " << dock.theta << "]";
  int col = 0, row = 0;
  if (!g.CellOf(dock.x, dock.y, &col, &row)) {
    std::ostringstream s;
    s << "dock " << where.str() << " is off the map (x in [" << g.origin_x << ", " << g.x_max() << "), y in ["
      << g.origin_y << ", " << g.y_max() << "))";
    throw InputError(file, "dock", s.str());
  }
  const double r = options.dock_clearance;
  const int reach = static_cast<int>(std::ceil(r / g.resolution)) + 1;
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const int c = col + dc, rr = row + dr;
      const Eigen::Vector2d centre = g.CellCenter(c, rr);
      // A cell counts when its nearest point is inside the robot's disk.
      const double nx = std::clamp(dock.x, centre.x() - 0.5 * g.resolution, centre.x() + 0.5 * g.resolution);
      const double ny = std::clamp(dock.y, centre.y() - 0.5 * g.resolution, centre.y() + 0.5 * g.resolution);
      if (std::hypot(nx - dock.x, ny - dock.y) >= r) continue;
      const bool blocked = !g.Contains(c, rr) || plan.BlocksBelow(g.Index(c, rr), options.robot_height);
      if (blocked) {
        std::ostringstream s;
        s << "dock " << where.str() << " is inside an obstacle: the robot (radius " << r
          << " m) would overlap the " << (g.Contains(c, rr) ? "obstacle" : "map border") << " at ("
          << centre.x() << ", " << centre.y() << "); move it onto free floor at least " << r
          << " m from walls and furniture";
        throw InputError(file, "dock", s.str());
      }
    }
  }
}

}  // namespace meander::world
