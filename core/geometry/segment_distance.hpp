// The distance from a point to a segment in the plane (squared, so that
// comparisons need no square root): the nearest point is the projection onto
// the segment's line, clamped to its ends; a segment of zero length is its
// end point.
#pragma once

#include <algorithm>

#include "core/geometry/vec.hpp"

namespace lamina {

inline double segment_distance_squared(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double length2 = dot(ab, ab);
    const double t = length2 > 0 ? std::clamp(dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    const Vec2 d = p - (a + ab * t);
    return dot(d, d);
}

}  // namespace lamina
