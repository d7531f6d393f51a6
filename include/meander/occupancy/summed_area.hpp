#pragma once
// Summed-area table of a 0/1 indicator over a grid's cells: the count in any rectangle of cells in
// constant time (the planner's once-passed share of a port's square, the exploration goal's test
// for a square of unknown floor). Pure.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "meander/occupancy/grid_2d.hpp"

namespace meander::occupancy {

class SummedArea {
 public:
  // indicator(col, row) for every cell of the grid.
  template <class Indicator>
  SummedArea(const GridGeometry& g, Indicator&& indicator)
      : stride_(size_t(g.width) + 1), sum_(stride_ * (size_t(g.height) + 1), 0) {
    for (int r = 0; r < g.height; ++r) {
      int32_t row = 0;
      for (int c = 0; c < g.width; ++c) {
        row += indicator(c, r) ? 1 : 0;
        sum_[size_t(r + 1) * stride_ + size_t(c + 1)] = sum_[size_t(r) * stride_ + size_t(c + 1)] + row;
      }
    }
  }
  // Cells with the indicator set among columns [c0, c1) and rows [r0, r1), all within the grid.
  int32_t Count(int c0, int r0, int c1, int r1) const {
    return At(c1, r1) - At(c0, r1) - At(c1, r0) + At(c0, r0);
  }

 private:
  int32_t At(int c, int r) const { return sum_[size_t(r) * stride_ + size_t(c)]; }
  size_t stride_;
  std::vector<int32_t> sum_;
};

}  // namespace meander::occupancy
