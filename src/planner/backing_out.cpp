#include "meander/planner/backing_out.hpp"

#include <cmath>

namespace meander::planner {

bool BackingOutCanHelp(const std::vector<Eigen::Vector2d>& worthwhile_starts, const TransitCostMap& costs,
                       const Eigen::Vector2d& dock) {
  if (worthwhile_starts.empty()) return false;
  if (!std::isfinite(costs.CostTo(dock))) return true;
  for (const Eigen::Vector2d& s : worthwhile_starts)
    if (std::isfinite(costs.CostTo(s))) return true;
  return false;
}

}  // namespace meander::planner
