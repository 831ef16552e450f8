// Straight-line fill of an area: parallel lines at a given spacing and angle,
// clipped to the area (holes excluded). Used at full density for solid skins
// and at a lower density for sparse infill. The lines lie on a grid fixed to
// the model's coordinates, so successive layers line up.
#pragma once

#include <vector>

#include "core/toolpath/region_ops.hpp"
#include "core/toolpath/toolpath.hpp"

namespace lamina::toolpath {

std::vector<ExtrusionPath> fill_lines(const Regions& area, double spacing_mm, double angle_deg,
                                      PathRole role);

}  // namespace lamina::toolpath
