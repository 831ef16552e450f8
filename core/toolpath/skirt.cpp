// Skirt and brim loops by outward offsetting of the first layer's outline
// (see skirt.hpp). Only outer boundaries are used: a skirt never goes into a
// hole of the part.
#include "core/toolpath/skirt.hpp"

#include <algorithm>
#include <cmath>

namespace lamina::toolpath {

namespace {

struct AdhesionShape {
    int loops;
    double first_offset_mm;  // centre line of the innermost loop, from the outline
};

AdhesionShape shape_of(const ToolpathSettings& s) {
    const double w = s.line_width_mm;
    if (s.brim_width_mm > 0) {
        return {std::max(1, static_cast<int>(std::ceil(s.brim_width_mm / w - 1e-9))), w / 2};
    }
    return {s.skirt_loops, s.skirt_distance_mm + w / 2};
}

}  // namespace

double adhesion_margin_mm(const ToolpathSettings& s) {
    AdhesionShape shape = shape_of(s);
    if (shape.loops <= 0) return 0;
    return shape.first_offset_mm + (shape.loops - 1) * s.line_width_mm + s.line_width_mm / 2;
}

std::vector<ExtrusionPath> adhesion_loops(const Regions& first_layer, const ToolpathSettings& s) {
    std::vector<ExtrusionPath> loops;
    AdhesionShape shape = shape_of(s);
    if (first_layer.empty() || shape.loops <= 0) return loops;
    Regions outline;
    for (const Region& region : unite_regions(first_layer)) outline.push_back({region.outer, {}, false});
    for (int j = shape.loops - 1; j >= 0; --j) {
        for (const Region& ring : offset_regions(outline, shape.first_offset_mm + j * s.line_width_mm)) {
            loops.push_back({PathRole::skirt, ring.outer, true});
        }
    }
    return loops;
}

}  // namespace lamina::toolpath
