// Exact test shapes for the toolpath tests: rectangles and circles as
// regions (counter-clockwise outer rings, clockwise holes).
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <numbers>

#include "core/slice/layer.hpp"

namespace lamina::testing {

inline Ring rectangle_ring(Vec2 min, Vec2 max, bool clockwise = false) {
    Ring r{{min.x, min.y}, {max.x, min.y}, {max.x, max.y}, {min.x, max.y}};
    if (clockwise) return {r[0], r[3], r[2], r[1]};
    return r;
}

inline Region rectangle(Vec2 min, Vec2 max) { return {rectangle_ring(min, max), {}, false}; }

inline Ring circle_ring(Vec2 c, double r, int n = 720, bool clockwise = false) {
    Ring ring;
    for (int i = 0; i < n; ++i) {
        double a = 2 * std::numbers::pi * i / n * (clockwise ? -1 : 1);
        ring.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
    return ring;
}

inline Region disc(Vec2 c, double r) { return {circle_ring(c, r), {}, false}; }

// Distance from p to the boundary of the axis-aligned rectangle [min, max].
inline double distance_to_rectangle_boundary(Vec2 p, Vec2 min, Vec2 max) {
    double dx = std::max(min.x - p.x, p.x - max.x), dy = std::max(min.y - p.y, p.y - max.y);
    if (dx <= 0 && dy <= 0) return -std::max(dx, dy);
    return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
}

// The bounding box of a ring as {min, max}.
inline std::pair<Vec2, Vec2> ring_bounds(const Ring& ring) {
    Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
    for (Vec2 p : ring) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
    }
    return {lo, hi};
}

}  // namespace lamina::testing
