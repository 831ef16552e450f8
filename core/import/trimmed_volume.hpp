// The volume a body's trimmed faces bound, by the divergence theorem:
// V = ⅓ Σ ∬ S(u,v) · (Su × Sv) du dv over each face's trimmed domain, signed
// by the face's orientation. It is what the slicer sees (the same trims, the
// same normals), so comparing it with the CAD kernel's own volume catches a
// face trimmed on the wrong side or turned inside out. Pure computation.
#pragma once

#include "core/model/model.hpp"

namespace lamina {

// Each face's double integral is turned by Green's theorem into an integral
// along its trim loops (∬ g du dv = ∮ G dv with G(u, v) = ∫ g du), so the trim
// boundary is followed exactly, never rasterised: Gauss-Legendre with
// `gauss_points` nodes per knot span across u and per trim segment along the
// loop. Accurate to ~1e-6 relative for ordinary solids.
double trimmed_body_volume(const Body& body, int gauss_points = 6);

}  // namespace lamina
