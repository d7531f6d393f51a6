#pragma once
// HouseExpo plans (JSON; /work/shared/data/README.md): `verts` is one closed polygon of free space
// in metres, interior walls are thin slits in it. Rasterised at options.vector_resolution with a
// wall band of options.houseexpo_wall_thickness around the floor; outside stays unknown.
// Keys allowed: verts (required), id, room_category, room_num, bbox.

#include <string>

#include "meander/world/floor_plan.hpp"
#include "meander/world/floor_plan_loader.hpp"

namespace meander::world {

FloorPlan ImportHouseExpo(const std::string& json_path, const PlanImportOptions& options = {});

}  // namespace meander::world
