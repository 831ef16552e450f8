// First-layer adhesion lines: a skirt (loops at a distance around everything
// on the first layer, to prime the nozzle) or a brim (loops attached to the
// part's outline, to hold it down).
#pragma once

#include <vector>

#include "core/toolpath/region_ops.hpp"
#include "core/toolpath/toolpath.hpp"
#include "core/toolpath/toolpath_settings.hpp"

namespace lamina::toolpath {

// Loops ordered from the outermost inwards; empty when the first layer has no area.
std::vector<ExtrusionPath> adhesion_loops(const Regions& first_layer, const ToolpathSettings& s);

// How far the adhesion lines reach beyond the part's outline (for the fit check).
double adhesion_margin_mm(const ToolpathSettings& s);

}  // namespace lamina::toolpath
