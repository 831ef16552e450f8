// Mesh repair before slicing: drop degenerate and exactly duplicated facets,
// make the winding consistent across shared edges (a flood over the edge
// graph, one component at a time), and turn each component outward by the
// sign of its volume. Edges are matched by vertex identity after snapping
// to a 1e-6 mm grid, so tiny gaps do not split the graph.
#pragma once

#include <cstddef>
#include <vector>

#include "core/import/stl_reader.hpp"

namespace lamina {

struct MeshRepair {
    std::size_t degenerate_dropped = 0;
    std::size_t duplicates_dropped = 0;
    std::size_t flipped = 0;
    std::size_t open_edges = 0;
    std::size_t non_manifold_edges = 0;
};

MeshRepair repair_mesh(std::vector<Triangle>& triangles);

}  // namespace lamina
