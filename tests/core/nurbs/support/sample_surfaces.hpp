// Test support: general NURBS surfaces that exercise what the exact builders
// do not (non-uniform knots, repeated interior knots, uneven weights, higher
// degrees), made deterministically from a seed.
#pragma once

#include "core/nurbs/surface.hpp"
#include "tests/core/nurbs/support/random.hpp"

namespace lamina::test {

// A clamped surface on [0,1]² with rows × cols control points in the unit
// cube, weights in [0.3, 3], random strictly increasing interior knots, one
// of them doubled when there is room (so spans of different widths and a
// reduced-continuity knot both occur).
NurbsSurface random_surface(SeededRandom& random, int degree_u, int degree_v, int rows, int cols);

}  // namespace lamina::test
