// The signed area of a closed polygon in the plane (a ring of the slicer, a
// toolpath outline, a trim loop in a face's parameters): positive when it
// runs counter-clockwise. Summed about the ring's first point rather than
// the origin: with coordinates ~100 mm from the origin the plain shoelace
// sum's products are ~1e4 mm² and its rounding ~1e-12 mm², which gave a
// speck of a hole with no area an area of 2⁻⁴⁰ mm² and, by 2·area /
// perimeter, a width far above the sliver width (AS1 at τ = 0.005).
#pragma once

#include <cstddef>
#include <vector>

#include "core/geometry/vec.hpp"

namespace lamina {

inline double signed_area(const std::vector<Vec2>& ring) {
    if (ring.empty()) return 0;
    const Vec2 origin = ring.front();
    double twice = 0;
    for (std::size_t i = 1, n = ring.size(); i + 1 < n; ++i) twice += cross(ring[i] - origin, ring[i + 1] - origin);
    return twice / 2;
}

}  // namespace lamina
