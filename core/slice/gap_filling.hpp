// Gap filling (ALGORITHM.md step 7): where a WEAK_ABOVE cell and a
// WEAK_BELOW cell touch (8-neighbours), the colour changes there, so the
// surface passes between them; both become STRONG. Each intersection curve
// is then covered by a band of STRONG cells at most about two cells wide.
#pragma once

#include "core/slice/cell_grid.hpp"
#include "core/slice/cell_neighbours.hpp"

namespace lamina {

// Returns the number of cells that became STRONG. `neighbours`: built from
// the grid as it is now (the other form builds it); gap filling changes
// states only, so the table still serves separation afterwards.
int fill_gaps(CellGrid& grid, const CellNeighbours& neighbours);
int fill_gaps(CellGrid& grid);

}  // namespace lamina
