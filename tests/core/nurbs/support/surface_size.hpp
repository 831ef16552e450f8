// Test support: the scale a relative tolerance refers to — the diagonal of
// the box around a surface's or patch's control points.
#pragma once

#include "core/geometry/box.hpp"
#include "core/nurbs/bezier_patch.hpp"
#include "core/nurbs/surface.hpp"

namespace lamina::test {

inline double control_diagonal(const NurbsSurface& surface) {
    Box3 box;
    for (const WeightedPoint& cp : surface.control_points) box.add(cp.point);
    return norm(box.size());
}

inline double control_diagonal(const BezierPatch& patch) {
    Box3 box;
    for (const Vec4& cp : patch.control_points) box.add(cp.project());
    return norm(box.size());
}

}  // namespace lamina::test
