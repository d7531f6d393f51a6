#include "meander/world/grid_ray_caster.hpp"

namespace meander::world {

RayHit CastRayAtHeight(const FloorPlan& plan, const Eigen::Vector2d& origin, double angle, double max_range,
                       double z) {
  return CastRay(plan.grid, origin, angle, max_range, [&](size_t cell) { return plan.BlocksAtHeight(cell, z); });
}

RayHit CastRayBelow(const FloorPlan& plan, const Eigen::Vector2d& origin, double angle, double max_range,
                    double z) {
  return CastRay(plan.grid, origin, angle, max_range, [&](size_t cell) { return plan.BlocksBelow(cell, z); });
}

}  // namespace meander::world
