// Mesh repair before slicing: weld corners closer than the weld distance
// (mesh_welding.hpp), drop degenerate and duplicated facets, drop open sheets
// that hang off a closed surface at a non-manifold edge (fins: they bound no
// volume and would branch the closed surface's contour), make the winding
// consistent across shared edges (a flood over the edge graph, one component
// at a time), and turn each component outward by the sign of its volume.
// Edges are matched by vertex identity after welding (and snapping to a
// 1e-6 mm grid), so gaps narrower than the weld distance do not split the graph.
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/triangle.hpp"

namespace lamina {

struct MeshRepair {
    std::size_t corners_welded = 0;  // corners moved to close a gap
    std::size_t degenerate_dropped = 0;
    std::size_t duplicates_dropped = 0;
    std::size_t hanging_dropped = 0;  // facets of sheets hanging off a closed surface
    std::size_t flipped = 0;
    std::size_t open_edges = 0;          // after dropping hanging sheets
    std::size_t non_manifold_edges = 0;  // before dropping them
};

MeshRepair repair_mesh(std::vector<Triangle>& triangles, double weld_distance_mm);

}  // namespace lamina
