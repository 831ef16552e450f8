// A rational Bezier patch: one knot span of a NURBS surface after
// decomposition, or a piece of one after subdivision. It remembers the
// parameter rectangle it covers in its face's (u, v) domain, so a point found
// on the patch at local (s, t) in [0,1]² maps back to the face.
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/vec.hpp"

namespace lamina {

struct ParamRect {
    double u0 = 0, u1 = 1, v0 = 0, v1 = 1;
    double u_at(double s) const { return u0 + (u1 - u0) * s; }
    double v_at(double t) const { return v0 + (v1 - v0) * t; }
};

struct BezierPatch {
    int degree_u = 1;
    int degree_v = 1;
    std::vector<Vec4> control_points;  // homogeneous, row-major [i * (degree_v + 1) + j]
    ParamRect domain;                  // the part of the face's (u, v) domain it covers

    int rows() const { return degree_u + 1; }
    int cols() const { return degree_v + 1; }
    const Vec4& cp(int i, int j) const { return control_points[static_cast<std::size_t>(i * cols() + j)]; }
    Vec4& cp(int i, int j) { return control_points[static_cast<std::size_t>(i * cols() + j)]; }
};

}  // namespace lamina
