// The volume a body's trimmed faces bound, by the divergence theorem:
// V = ⅓ Σ ∬ S(u,v) · (Su × Sv) du dv over each face's trimmed domain, signed
// by the face's orientation. It is what the slicer sees (the same trims, the
// same normals), so comparing it with the CAD kernel's own volume catches a
// face trimmed on the wrong side or turned inside out. Pure computation.
#pragma once

#include "core/model/model.hpp"

namespace lamina {

// Midpoint quadrature on a grid of `cells_per_face` × `cells_per_face` per
// face (four Gauss points per cell); points outside the trim loops count for
// nothing. Accurate to a fraction of a percent for ordinary solids.
double trimmed_body_volume(const Body& body, int cells_per_face = 48);

}  // namespace lamina
