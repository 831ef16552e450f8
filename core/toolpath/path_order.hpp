// Ordering of extrusion paths to keep travel short: greedy nearest neighbour
// from the nozzle's position. A loop may start at any of its vertices, an
// open line at either end.
#pragma once

#include <vector>

#include "core/toolpath/toolpath.hpp"

namespace lamina::toolpath {

// Reorders (and rotates or reverses) `paths`; `position` is updated to where
// the nozzle ends up.
std::vector<ExtrusionPath> order_nearest(std::vector<ExtrusionPath> paths, Vec2& position);

}  // namespace lamina::toolpath
