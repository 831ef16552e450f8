// Solid skins: the part of a layer's infill area that lies within k layers of
// an upward- or downward-facing surface. Computed from a window of the
// regions of the k layers below and the k layers above; a layer missing from
// the window (beyond the model) counts as empty, so the first and last k
// layers of every part are solid.
#pragma once

#include <vector>

#include "core/toolpath/region_ops.hpp"

namespace lamina::toolpath {

struct SkinWindow {
    std::vector<const Regions*> below;  // below[0] = the layer just below, up to k entries
    std::vector<const Regions*> above;  // above[0] = the layer just above, up to k entries
};

// The solid part of `inner_area` for a layer: where any of the `bottom_layers`
// layers below or any of the `top_layers` layers above has no material.
Regions solid_skin_area(const Regions& inner_area, const SkinWindow& window, int bottom_layers,
                        int top_layers);

}  // namespace lamina::toolpath
