// Evaluation of a rational Bezier patch at local parameters (s, t) in [0,1]²
// (de Casteljau-free: Bernstein polynomials on the homogeneous net, then the
// quotient rule). Derivatives are with respect to s and t, not the face's u, v.
// Pure functions; any thread.
#pragma once

#include "core/geometry/vec.hpp"
#include "core/nurbs/bezier_patch.hpp"
#include "core/nurbs/surface_point.hpp"

namespace lamina {

SurfacePoint evaluate(const BezierPatch& patch, double s, double t);
Vec3 evaluate_point(const BezierPatch& patch, double s, double t);

// normalise(Ss × St); at a degenerate point (pole, apex) the normal of a nearby
// regular point towards the inside of [0,1]²; never NaN. Since the patch's
// domain maps to the face's (u, v) with positive scale, this is also the
// direction of the face's Su × Sv there.
Vec3 unit_normal(const BezierPatch& patch, double s, double t);

}  // namespace lamina
