// The PLANAR and INTERIOR_BOUNDARY cells of the diagnostics (seed: "now find
// planar areas"): for each planar region, the cells along its outer ring are
// BOUNDARY, those along its holes INTERIOR_BOUNDARY, and the cells inside
// PLANAR. Only computed when diagnostics are asked for (it costs the planar
// area / τ²; capped), since the regions themselves come from the in-plane
// patches' outlines.
#pragma once

#include <vector>

#include "core/slice/layer.hpp"
#include "core/slice/slice_diagnostics.hpp"

namespace lamina {

void add_planar_cells(const std::vector<Region>& regions, double cell_size,
                      SliceDiagnostics& diagnostics);

}  // namespace lamina
