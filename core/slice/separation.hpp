// Separation (ALGORITHM.md step 8): the STRONG cells fall into connected
// components under the 3 × 3 mask (8-neighbours); each component also
// examines the WEAK cells around it, which tells a crossing from a touch
// (touch_classification.hpp). Cost: the number of STRONG cells.
#pragma once

#include <vector>

#include "core/slice/cell_grid.hpp"
#include "core/slice/cell_neighbours.hpp"
#include "core/slice/touch_classification.hpp"

namespace lamina {

struct CellComponent {
    std::vector<int> cells;  // indices into grid.cells()
    bool weak_above_nearby = false;
    bool weak_below_nearby = false;
    bool has_crossing = false;  // a cell holds an exact crossing of a real contour
    bool in_plane = false;      // a cell holds a sample of a patch lying in the plane
    bool off_above = false;     // a cell holds a sample strictly above the plane
    bool off_below = false;     // a cell holds a sample strictly below the plane
    ContactKind kind = ContactKind::perpendicular;
};

// Labels cell.component and returns the components in order of discovery.
// `neighbours`: built from the grid as it is now (the other form builds it).
std::vector<CellComponent> separate_components(CellGrid& grid, const CellNeighbours& neighbours);
std::vector<CellComponent> separate_components(CellGrid& grid);

// The label (Cell::component) separate_crossing_free_components gives every
// cell of a component that holds a crossing.
constexpr int in_crossing_component = -2;

// What the slicer needs of separation: the contours come from the exact
// crossings, so a component holding a crossing only needs its cells named.
// Returns the components that hold no crossing, each as separate_components
// gives it (its cells in the same order, the same flags and kind; ids
// number these only), and labels every cell of the others
// in_crossing_component without following them through their crossing
// cells: the search starts from cells without a crossing only and stops
// where it meets one. Cost: the STRONG cells without a crossing.
std::vector<CellComponent> separate_crossing_free_components(CellGrid& grid,
                                                             const CellNeighbours& neighbours);

}  // namespace lamina
