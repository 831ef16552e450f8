// What a layer's slicing looked like inside: the named cells of its sparse
// grid and a few counts. Filled by slice_layer() only when the caller asks
// (the SVG pictures with --svg-cells, tests, benchmarks). Plain values.
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/slice/cell_state.hpp"

namespace lamina {

// Cell (ix, iy) covers origin + [ix, ix+1)·cell_size × [iy, iy+1)·cell_size.
struct CellView {
    int ix, iy;
    CellState state;
};

struct SliceDiagnostics {
    double cell_size = 0;
    Vec2 origin;
    std::vector<CellView> cells;
    std::size_t sample_count = 0;
    std::size_t active_patch_count = 0;
};

}  // namespace lamina
