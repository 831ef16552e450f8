// Skin areas from the layer window (see skin.hpp): the area covered by all k
// neighbours on one side is the intersection of their regions; whatever of
// the infill area is not covered is within k layers of a surface.
#include "core/toolpath/skin.hpp"

namespace lamina::toolpath {

namespace {

// The area where all of the first `count` layers in `side` have material.
Regions covered_by_all(const std::vector<const Regions*>& side, int count) {
    if (count <= 0) return {};
    if (static_cast<int>(side.size()) < count) return {};  // a layer beyond the model: empty
    Regions covered = *side[0];
    for (int j = 1; j < count && !covered.empty(); ++j) {
        covered = intersect_regions(covered, *side[static_cast<std::size_t>(j)]);
    }
    return covered;
}

Regions uncovered(const Regions& inner_area, const std::vector<const Regions*>& side, int count) {
    if (count <= 0) return {};
    Regions covered = covered_by_all(side, count);
    if (covered.empty()) return inner_area;
    return subtract_regions(inner_area, covered);
}

}  // namespace

Regions solid_skin_area(const Regions& inner_area, const SkinWindow& window, int bottom_layers,
                        int top_layers) {
    if (inner_area.empty()) return {};
    Regions bottom = uncovered(inner_area, window.below, bottom_layers);
    Regions top = uncovered(inner_area, window.above, top_layers);
    if (bottom.empty()) return top;
    if (top.empty()) return bottom;
    Regions both = bottom;
    both.insert(both.end(), top.begin(), top.end());
    return unite_regions(both);
}

}  // namespace lamina::toolpath
