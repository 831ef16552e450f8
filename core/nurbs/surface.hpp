// A rational B-spline (NURBS) surface: degrees, clamped knot vectors and a
// grid of homogeneous control points. This is the value type every face of a
// model carries; evaluation, knot insertion and Bezier decomposition live in
// their own files (surface_eval, knot_insertion, bezier_decomposition).
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/vec.hpp"

namespace lamina {

struct NurbsSurface {
    int degree_u = 1;
    int degree_v = 1;
    std::vector<double> knots_u;  // clamped, non-decreasing; size rows + degree_u + 1
    std::vector<double> knots_v;  // clamped, non-decreasing; size cols + degree_v + 1
    int rows = 0;                 // control points along u
    int cols = 0;                 // control points along v
    std::vector<Vec4> control_points;  // homogeneous (w·x, w·y, w·z, w), row-major [i * cols + j]

    const Vec4& cp(int i, int j) const { return control_points[static_cast<std::size_t>(i * cols + j)]; }
    Vec4& cp(int i, int j) { return control_points[static_cast<std::size_t>(i * cols + j)]; }
    double u_min() const { return knots_u[static_cast<std::size_t>(degree_u)]; }
    double u_max() const { return knots_u[static_cast<std::size_t>(rows)]; }
    double v_min() const { return knots_v[static_cast<std::size_t>(degree_v)]; }
    double v_max() const { return knots_v[static_cast<std::size_t>(cols)]; }
};

}  // namespace lamina
