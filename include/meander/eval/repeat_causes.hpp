#pragma once
// What made each repeated cell repeated (world side, true poses). The repeated coverage of a run
// (DESIGN.md §5) is one number; a user comparing strategies needs to know which motions it comes
// from: the transits running over floor already cleaned, the sweeps going over it again, two
// parts overlapping at their border, a part overlapping the edge pass's band along the walls, or
// one part repeating itself (its lane ends). This attributes every repeated cell to one cause and
// draws them (repeats.png).
//
// Each owner of the path (every part on its own, the edge pass with its island passes, the sweeps,
// the transits) is swept alone, its stretches not joined across other motions. A repeated cell is
// then given to the first of these that holds:
//   transit       the other owners' passes over it add up to fewer than two: only the transits
//                 make it repeated (with the port off on the way it would not be);
//   sweeps        a sweep passes it;
//   parts         two or more parts pass it;
//   part_and_edge one part and the edge pass pass it;
//   within_part   one part passes it twice or more (lane-end turns and switches, retraces);
//   edge_pass     only the edge pass (and its island passes) pass it twice or more.

#include <array>
#include <cstdint>
#include <vector>

#include "meander/eval/coverage.hpp"
#include "meander/eval/coverage_drawing.hpp"
#include "meander/io/canvas.hpp"
#include "meander/occupancy/port_coverage.hpp"
#include "meander/world/floor_plan.hpp"

namespace meander::eval {

enum class RepeatCause : uint8_t { kNone, kTransit, kSweeps, kParts, kPartAndEdge, kWithinPart, kEdgePass };
constexpr size_t kRepeatCauses = 7;  // including kNone
const char* ToString(RepeatCause cause);

struct RepeatBreakdown {
  std::vector<uint8_t> cause;            // per cell of the floor's grid (RepeatCause), kNone where not repeated
  std::array<double, kRepeatCauses> m2{};  // [m^2] repeated cleanable floor by cause (index kNone: 0)
  double repeated_m2 = 0.0;              // their sum: the repeated share of the cleaned floor
};

// `cleaned` is the run's whole coverage (the passes the repeated coverage counts); `path` its
// true path by motion. Only cleanable cells are attributed.
RepeatBreakdown AttributeRepeats(const CleanableFloor& floor, const occupancy::PortCoverage& cleaned,
                                 const std::vector<PathStretch>& path, double port_width);

// repeats.png: the plan, the floor cleaned once pale green, each repeated cell in its cause's
// colour, and a legend with each cause's area and share of the cleaned floor.
io::Canvas DrawRepeatCauses(const world::FloorPlan& plan, const CleanableFloor& floor,
                            const RepeatBreakdown& breakdown, const occupancy::PortCoverage& cleaned,
                            double cleaned_m2, const CoverageDrawOptions& options = {});

}  // namespace meander::eval
