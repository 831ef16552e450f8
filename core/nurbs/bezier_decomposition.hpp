// Decomposition of a NURBS surface into rational Bezier patches, one per
// non-empty knot span rectangle, by knot insertion to full multiplicity
// (ALGORITHM.md step 1). Homogeneous coordinates throughout; weights stay
// positive. Pure function; any thread.
#pragma once

#include <vector>

#include "core/nurbs/bezier_patch.hpp"
#include "core/nurbs/surface.hpp"

namespace lamina {

// Patches in row-major order of the spans: index = span_u * (spans in v) + span_v.
// Each patch's domain is its knot span rectangle [u_k, u_k+1] × [v_l, v_l+1].
std::vector<BezierPatch> decompose_to_bezier(const NurbsSurface& surface);

}  // namespace lamina
