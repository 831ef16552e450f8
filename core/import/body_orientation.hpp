// Bodies turned inside out: every face's normal pointing into the material
// instead of out of it (a `reversed` flag written the wrong way round by an
// exporter, say). The slicer orients contours and touch sides by the normals,
// so such a body would report a torus resting on the bed as material below
// the bed, and where it overlaps a correct body the two would cancel under
// the non-zero rule. A closed body's bounded volume (trimmed_volume.hpp) is
// negative exactly when it is inside out; an open body's is meaningless (it
// changes when the body moves), so it is left alone. Pure computation.
#pragma once

#include <string>
#include <vector>

#include "core/model/model.hpp"

namespace lamina {

// Turns every face of each closed body whose bounded volume is negative, and
// says so in one warning per body turned (naming it and its volume). Costs
// four volume integrals per body (a few ms for the example solids).
std::vector<std::string> turn_inverted_bodies_outward(Model& model);

}  // namespace lamina
