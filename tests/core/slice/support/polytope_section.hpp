// The exact section of a convex polytope in any orientation (a box turned so
// that an edge or a vertex is lowest): the plane meets the edges in points
// whose convex hull is the section — a polygon, or a segment (an edge in the
// plane: a line touch), or one point (a vertex: a point touch). Faces in the
// plane (planar layers) are outside its scope: it throws on them.
#pragma once

#include <array>
#include <vector>

#include "core/geometry/vec.hpp"
#include "tests/core/slice/support/exact_sections.hpp"

namespace lamina::testing {

struct ConvexPolytope {
    std::vector<Vec3> vertices;
    std::vector<std::array<std::size_t, 2>> edges;
};

// The box [min, max]'s corners and twelve edges.
ConvexPolytope box_polytope(Vec3 min, Vec3 max);

ExactSection polytope_section(const ConvexPolytope& polytope, double z);

}  // namespace lamina::testing
