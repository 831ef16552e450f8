// Ordering of BOUNDARY cells into a walk (ALGORITHM.md step 10): from a
// start cell, step to an unvisited 8-neighbour in the set (edge neighbours
// first). A walk that ends next to its start is closed. A walk that dead-ends
// is an open contour (line or curve touch, open body): the walk resumes from
// the start in the opposite direction and the two halves are joined.
#pragma once

#include <vector>

#include "core/slice/cell_grid.hpp"

namespace lamina {

struct OrderedCells {
    std::vector<int> cells;  // indices into grid.cells(), in walking order
    bool closed = false;
};

OrderedCells order_cells(const CellGrid& grid, const std::vector<int>& boundary);

}  // namespace lamina
