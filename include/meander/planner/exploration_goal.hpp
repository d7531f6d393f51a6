#pragma once
// Where to drive when nothing the robot knows is worth a part (ApartmentCleaner): to the nearest
// reachable edge of its known-free floor, where the 8 beams of 1 m may open up floor it has not
// seen. Pure function of the belief map.
//
// An edge of the known floor opens up new floor only where the body could pass into what lies
// beyond: an unknown cell that a wall's or a piece of furniture's seen cells hem in (the beams
// sample a wall only where they end, so the occupied cells of a wall have unknown gaps, and
// furniture has an unseen inside) opens up nothing. Measured without that test (perfect
// localisation, 10 seeds): 26, 37 and 86 m of exploration drives a run in the studio,
// apartment_a and the family apartment, from goal to goal along walls and furniture, and 88 m in
// an empty 6.5 m x 11 m room whose walls were all seen. The test is an option (min_opening),
// off by default: those drives sweep floor beside walls and furniture that nothing else cleans.
// With it, every cell on the way to the unknown one must pass it too (a beam's end rounded into
// the cell behind a wall marks the wall's cell free, a passage one cell wide), and with
// min_unknown_width the unknown floor must be somewhere wide (not a line of unseen cells in front
// of a wall). Both together, HouseExpo 3a97… (empty rooms, perfect localisation, seed 1): 99 m
// of exploration drives -> 11 m, repeated coverage 68.2 -> 55.5 %, coverage 99.2 -> 99.3 %; but
// with min-warping the family apartment lost 2.3 points over seeds 1-5 (docs/RESULTS.md, session
// 28), so both stay off.

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "meander/occupancy/grid_2d.hpp"

namespace meander::planner {

struct ExplorationGoalOptions {
  // Unknown floor this near (along one of 8 rays, nothing seen occupied before it) makes a
  // known-free cell a goal; goals this near an earlier goal or the robot are skipped [m].
  double reach = 0.5;
  // Above 0, the first unknown cell on such a ray counts only where no cells seen occupied lie
  // on both sides of it closer together than this, along any of 4 lines through it [m]. With the
  // body's diameter, 0.33, the body could pass into what lies beyond. 0: every unknown cell
  // counts (the default, see cleaner.exploration_opening for why).
  double min_opening = 0.0;
  // Above 0, that unknown cell counts only where the unknown floor it belongs to (4-connected,
  // through cells that pass the opening test) is somewhere at least this wide: a square of this
  // side all unknown [m]. The beams leave unknown lines a cell or two wide in front of walls
  // they met at a grazing angle, and unknown specks among furniture; a room behind a door, or
  // floor beyond a gap the body could pass, is wider. 0: any size counts.
  double min_unknown_width = 0.0;
  // Goals are looked for on a lattice of this spacing [m].
  double spacing = 0.15;
};

// The goal of least transit cost: a known-free lattice cell where the body fits (`fits`), not
// within reach of `from` or of any of `earlier` goals, with an opening to unknown floor within
// reach; `cost_to` is the transit cost (+infinity: unreachable). Nothing when there is none.
std::optional<Eigen::Vector2d> ChooseExplorationGoal(const occupancy::OccupancyGrid2D& belief,
                                                     const Eigen::Vector2d& from,
                                                     const std::vector<Eigen::Vector2d>& earlier,
                                                     const std::function<bool(const Eigen::Vector2d&)>& fits,
                                                     const std::function<double(const Eigen::Vector2d&)>& cost_to,
                                                     const ExplorationGoalOptions& options);

}  // namespace meander::planner
