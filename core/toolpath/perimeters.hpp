// Walls (perimeters) of one island: N closed loops at the line width, the
// outer one inset by half a line width, holes walled too. A wall is only
// laid where a full line fits without overlapping its neighbours: parts of
// the region narrower than a line are dropped, never printed twice.
#pragma once

#include <vector>

#include "core/toolpath/region_ops.hpp"
#include "core/toolpath/toolpath.hpp"

namespace lamina::toolpath {

struct WallSet {
    std::vector<ExtrusionPath> walls;  // outer wall loops first, then inward
    Regions inner_area;                // what is left inside the innermost wall, for infill
};

WallSet generate_walls(const Regions& island, int wall_count, double line_width_mm);

}  // namespace lamina::toolpath
