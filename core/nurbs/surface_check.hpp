// Validation of a whole NURBS surface before the kernel works on it: degrees,
// both knot vectors, the control-point count and every control point (finite
// coordinates, positive finite weight). The evaluators assume a valid
// surface; importers call this once per face. Pure function; any thread.
#pragma once

#include <string>

#include "core/nurbs/surface.hpp"

namespace lamina {

// Throws InputError whose message starts with `what` (e.g. "body 'b' face 2")
// and names the field: "body 'b' face 2 knots_v[4]: ...",
// "body 'b' face 2 control_points[3][1].weight: must be positive, got 0".
void validate_surface(const NurbsSurface& surface, const std::string& what);

// The O(1) structural checks every kernel entry point makes so that it never
// reads outside its arrays: degrees within 1..kMaxDegree, more control points
// than the degree, and knot and control-point counts that fit the grid.
// Throws InputError (without naming a field: validate_surface does that).
void check_surface_shape(const NurbsSurface& surface);

}  // namespace lamina
