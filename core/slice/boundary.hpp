// Boundary cells of one component (ALGORITHM.md step 9). For a touch the
// seed's flood fill is used: the ring of cells around the component (its
// halo) is flooded from a cell certainly outside (the lowest-indexed one),
// and the component's cells next to the flooded outside become BOUNDARY, the
// rest REPAIRED_EXTERIOR; flooded halo cells become EXTERIOR. The flood is
// confined to the halo, so it costs the component's size, not its area.
// For a crossing, the boundary is where the exact intersection points are:
// cells holding a crossing become BOUNDARY, the other STRONG cells
// REPAIRED_EXTERIOR.
#pragma once

#include <vector>

#include "core/slice/cell_grid.hpp"
#include "core/slice/separation.hpp"

namespace lamina {

// Returns the BOUNDARY cells (indices into grid.cells()); may add EMPTY halo
// cells to the grid (as EXTERIOR).
std::vector<int> mark_touch_boundary(CellGrid& grid, const CellComponent& component);
// Names the cells of every component with a crossing (those that
// separate_crossing_free_components labels in_crossing_component).
void mark_crossing_boundaries(CellGrid& grid);

}  // namespace lamina
