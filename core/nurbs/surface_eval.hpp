// Evaluation of a rational B-spline surface: point, first partial derivatives
// (quotient rule on the homogeneous surface) and unit normal. Parameters
// outside the domain are clamped to it. The surface must be valid (see
// validate_surface in surface_check.hpp); one whose sizes do not fit together
// is refused with InputError. Pure functions; any thread.
#pragma once

#include "core/geometry/vec.hpp"
#include "core/nurbs/surface.hpp"
#include "core/nurbs/surface_point.hpp"

namespace lamina {

SurfacePoint evaluate(const NurbsSurface& surface, double u, double v);
Vec3 evaluate_point(const NurbsSurface& surface, double u, double v);

// normalise(Su × Sv). Where Su × Sv vanishes (a pole row of coincident control
// points, a cone apex, a collapsed edge), the normal of a nearby regular point
// towards the inside of the domain is returned instead; never NaN. Does not
// apply a face's `reversed` flag: that is the caller's.
Vec3 unit_normal(const NurbsSurface& surface, double u, double v);

}  // namespace lamina
