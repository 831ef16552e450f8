// Knot insertion into a NURBS surface (Boehm's algorithm, The NURBS Book A5.3)
// on homogeneous control points: the surface's shape and parametrisation are
// unchanged, only its representation gains knots. Pure functions; any thread.
#pragma once

#include "core/nurbs/surface.hpp"

namespace lamina {

// Inserts u into knots_u `times` times (whole rows of control points gain
// `times` new rows). The multiplicity after insertion may not exceed degree_u;
// times <= 0 returns the surface unchanged. Throws InputError if u lies outside
// the open domain interval or the multiplicity would exceed the degree.
NurbsSurface insert_knot_u(const NurbsSurface& surface, double u, int times);
NurbsSurface insert_knot_v(const NurbsSurface& surface, double v, int times);

}  // namespace lamina
