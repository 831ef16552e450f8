// Whether a face parameter (u, v) is kept by the face's trim loops
// (FORMATS.md: the first loop outer, the rest holes; empty = whole domain).
// Used by the sampler to drop samples and crossings outside the trim.
#pragma once

#include <vector>

#include "core/geometry/vec.hpp"
#include "core/model/model.hpp"

namespace lamina {

// Even-odd point-in-polygon of p against one closed loop.
bool point_in_loop(const TrimLoop& loop, Vec2 p);

// True when the trim is empty, or p is inside the outer loop and outside every hole.
bool inside_trim(const std::vector<TrimLoop>& trim, Vec2 p);

}  // namespace lamina
