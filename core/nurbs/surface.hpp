// A rational B-spline (NURBS) surface: degrees, clamped knot vectors and a
// grid of weighted control points. This is the value type every face of a
// model carries; evaluation, knot insertion and Bezier decomposition live in
// their own files (surface_eval, knot_insertion, bezier_decomposition).
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/vec.hpp"

namespace lamina {

// A control point as models store it: a Euclidean point and its weight (> 0),
// not pre-multiplied. homogeneous() gives (w·x, w·y, w·z, w) for the kernel.
struct WeightedPoint {
    Vec3 point;
    double weight = 1;

    constexpr Vec4 homogeneous() const { return Vec4::from_point(point, weight); }
    friend constexpr bool operator==(const WeightedPoint&, const WeightedPoint&) = default;
};

struct NurbsSurface {
    int degree_u = 1;
    int degree_v = 1;
    std::vector<double> knots_u;  // clamped, non-decreasing; size rows + degree_u + 1
    std::vector<double> knots_v;  // clamped, non-decreasing; size cols + degree_v + 1
    int rows = 0;                 // control points along u
    int cols = 0;                 // control points along v
    std::vector<WeightedPoint> control_points;  // row-major [i * cols + j], i along u

    const WeightedPoint& cp(int i, int j) const {
        return control_points[static_cast<std::size_t>(i * cols + j)];
    }
    WeightedPoint& cp(int i, int j) { return control_points[static_cast<std::size_t>(i * cols + j)]; }
    double u_min() const { return knots_u[static_cast<std::size_t>(degree_u)]; }
    double u_max() const { return knots_u[static_cast<std::size_t>(rows)]; }
    double v_min() const { return knots_v[static_cast<std::size_t>(degree_v)]; }
    double v_max() const { return knots_v[static_cast<std::size_t>(cols)]; }
};

}  // namespace lamina
