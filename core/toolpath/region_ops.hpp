// Boolean and offset operations on sets of regions (polygons with holes), done
// with Clipper in integer coordinates (10 nm units). Every result is a fresh
// set of regions: outer rings counter-clockwise, holes clockwise, the
// non-zero union of the input. Pure functions; any thread may call them.
#pragma once

#include <vector>

#include "core/geometry/ring_area.hpp"
#include "core/slice/layer.hpp"

namespace lamina::toolpath {

using Regions = std::vector<Region>;

// Grow (delta > 0) or shrink (delta < 0) every region by |delta| millimetres,
// with mitred corners. Parts narrower than 2·|delta| vanish when shrinking.
Regions offset_regions(const Regions& regions, double delta_mm);

// Shrink by `width`, then grow back by `width`: what a disc of radius `width`
// can reach inside the regions (parts narrower than 2·width are dropped).
Regions open_regions(const Regions& regions, double width_mm);

Regions unite_regions(const Regions& regions);
Regions intersect_regions(const Regions& a, const Regions& b);
Regions subtract_regions(const Regions& a, const Regions& b);

// Total area in mm² (holes subtracted).
double regions_area(const Regions& regions);

}  // namespace lamina::toolpath
