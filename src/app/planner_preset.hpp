#pragma once
// `meander clean --planner`: which whole-apartment planner runs. adjoining: the paper's §10.1
// parts, one greedy choice after another (the defaults). planned: part 0 and the edge pass map
// the apartment, then the whole uncleaned floor is planned as rooms, cells and a tour on the
// robot's belief and driven cell by cell (issue 36; configs/planned.yaml holds the same settings).
// The preset goes first: --config and --set override it.

#include <string>
#include <vector>

namespace meander::app {

inline const std::vector<std::string>& PlannedPreset() {
  static const std::vector<std::string> preset = {
      "cleaner.edge_pass_first=true",   "cleaner.edge_loop_closure=true", "cleaner.edge_wall_axes=true",
      "cleaner.edge_axes_tolerance=0.6", "cleaner.edge_k_odo=0.0005",      "cleaner.edge_nodes=true",
      "cleaner.cell_tour=true",         "cleaner.first_part_lanes=6",     "cleaner.max_explorations=0",
      "cleaner.cell_clearance_cells=1.0",
  };
  return preset;
}

}  // namespace meander::app
