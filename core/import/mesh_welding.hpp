// Closing small gaps in a triangle mesh: STL files store every triangle's
// corners separately, so a mesh whose neighbouring triangles disagree by a
// few micrometres (float rounding, a careless exporter, unwelded seams) has
// no shared edges there, and the winding check cannot cross them. Welding
// gathers the corner copies that lie within the weld distance of a seed
// corner and moves them all onto the position most copies agree on, so the
// gap closes where the rest of the mesh already is. Pure computation.
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/triangle.hpp"

namespace lamina {

struct WeldResult {
    std::size_t corners_moved = 0;  // triangle corners moved by more than 1e-6 mm
    std::size_t vertex_count = 0;   // distinct vertices after welding
};

// Every corner within `weld_distance_mm` of a cluster's seed (the first
// corner, in input order, not yet in a cluster) joins that cluster, so no
// corner moves by more than twice the weld distance; clusters never chain.
// The cluster's position is the one shared by the most corners (the seed's
// on a tie). weld_distance_mm ≤ 0 only merges exactly equal corners.
WeldResult weld_vertices(std::vector<Triangle>& triangles, double weld_distance_mm);

}  // namespace lamina
