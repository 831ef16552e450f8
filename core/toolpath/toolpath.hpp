// What the toolpath stage hands the G-code writer for one layer: extrusion
// paths in print order, each a polyline (or closed loop) at the layer's line
// width, tagged with its role so speeds and viewer comments can differ.
// Coordinates are the model's own (the G-code writer applies the placement).
#pragma once

#include <vector>

#include "core/geometry/vec.hpp"

namespace lamina::toolpath {

enum class PathRole { skirt, outer_wall, inner_wall, skin, infill };

const char* to_string(PathRole role);

struct ExtrusionPath {
    PathRole role = PathRole::infill;
    std::vector<Vec2> points;
    bool closed = false;  // a loop: printed from points[0] round and back to points[0]
};

struct LayerToolpath {
    int index = 0;  // 0 = the first layer on the bed
    std::vector<ExtrusionPath> paths;
};

// Length of the printed path, including the closing segment of a loop.
double path_length(const ExtrusionPath& path);

}  // namespace lamina::toolpath
