// Surfaces of revolution of a rational profile (The NURBS Book A8.1 with the
// 9-point quadratic circle, weights 1 and √2/2) and the flat disk built from
// one. Used by the solid builders (builders.hpp re-exports this header).
// Pure functions; any thread. Bad input throws InputError naming the field.
#pragma once

#include <vector>

#include "core/geometry/vec.hpp"
#include "core/nurbs/surface.hpp"

namespace lamina {

// A rational B-spline curve in the half-plane containing the axis: point.x is
// the distance from the axis (>= 0), point.z the position along it; point.y
// is ignored. knots.size() == points.size() + degree + 1, clamped.
struct RationalProfile {
    int degree = 1;
    std::vector<double> knots;
    std::vector<WeightedPoint> points;
};

// The full revolution of `profile` about the axis through axis_origin along
// axis_direction (need not be unit). u in [0,1] goes once round the axis,
// counter-clockwise seen from the axis' tip (degree 2, 9 control points,
// knots 0,0,0,¼,¼,½,½,¾,¾,1,1,1), v follows the profile's own knots. The
// seam (u = 0) lies in the half-plane of revolution_seam_direction(axis_direction).
// Su × Sv points to the right of the profile's direction of travel in the
// (radius, height) plane: a profile running up the axis at positive radius
// faces away from the axis, one running outwards from the axis faces down it.
NurbsSurface make_revolution(const RationalProfile& profile, Vec3 axis_origin, Vec3 axis_direction);

// The unit vector perpendicular to `axis_direction` where every revolution
// about it starts: the world axis least aligned with it (x before y before z
// on ties), made perpendicular. The same for an axis and its opposite.
Vec3 revolution_seam_direction(Vec3 axis_direction);

// A flat disk of `radius` centred at `center` in the plane perpendicular to
// `normal`, its Su × Sv pointing along `normal` (degree 2 × 1, u round the rim,
// v from the centre outwards; the centre row is degenerate).
NurbsSurface make_disk(Vec3 center, Vec3 normal, double radius);

}  // namespace lamina
