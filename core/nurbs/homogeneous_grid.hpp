// Private to core/nurbs: a grid of homogeneous control points and Boehm knot
// insertion on it along either parameter direction (The NURBS Book A5.1
// applied to every row or column; A5.3). Knot insertion and Bezier
// decomposition share it so that repeated insertions never leave homogeneous
// coordinates (no rounding from projecting in between).
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/vec.hpp"
#include "core/nurbs/surface.hpp"

namespace lamina::detail {

struct HomogeneousGrid {
    int degree_u = 1, degree_v = 1;
    std::vector<double> knots_u, knots_v;
    int rows = 0, cols = 0;
    std::vector<Vec4> points;  // row-major [i * cols + j]

    Vec4& at(int i, int j) { return points[static_cast<std::size_t>(i * cols + j)]; }
    const Vec4& at(int i, int j) const { return points[static_cast<std::size_t>(i * cols + j)]; }
};

HomogeneousGrid to_homogeneous(const NurbsSurface& surface);
NurbsSurface to_surface(const HomogeneousGrid& grid);

// Inserts t `times` times into the u (along_u) or v knot vector. The caller
// guarantees t is inside the open domain and the final multiplicity <= degree.
void insert_knot(HomogeneousGrid& grid, bool along_u, double t, int times);

}  // namespace lamina::detail
